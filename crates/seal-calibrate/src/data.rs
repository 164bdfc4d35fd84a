//! Measured operating points and their checks.

use crate::CalibrationError;

/// One measured operating point (SI units): what a rig or a steady CFD run
/// gives. `None` is a measurement not made.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// Supply total pressure, Pa.
    pub p0: f64,
    /// Supply total temperature, K.
    pub t0: f64,
    /// Exit static pressure, Pa.
    pub pe: f64,
    /// Total leakage, kg/s.
    pub m_dot: Option<f64>,
    /// Cavity pressures p_1 … p_{N−1}, Pa (cavity 1 behind fin 1).
    pub pressures: Vec<Option<f64>>,
    /// Standard deviation of the leakage, kg/s.
    pub sd_m_dot: Option<f64>,
    /// Standard deviations of the cavity pressures, Pa (empty: none).
    pub sd_pressures: Vec<Option<f64>>,
    /// The clearance set's clearances c_1 … c_N, m, when the data give them.
    pub clearances: Option<Vec<f64>>,
    /// The clearance set's label.
    pub set: Option<String>,
}

impl Point {
    /// A point with every measurement and no standard deviations.
    pub fn complete(p0: f64, t0: f64, pe: f64, m_dot: f64, pressures: Vec<f64>) -> Self {
        Point {
            p0,
            t0,
            pe,
            m_dot: Some(m_dot),
            pressures: pressures.into_iter().map(Some).collect(),
            sd_m_dot: None,
            sd_pressures: Vec::new(),
            clearances: None,
            set: None,
        }
    }

    /// How many measurements the point holds.
    pub fn measurements(&self) -> usize {
        usize::from(self.m_dot.is_some()) + self.pressures.iter().flatten().count()
    }

    /// The standard deviation of cavity pressure `k` (0-based), if given.
    pub fn sd_pressure(&self, k: usize) -> Option<f64> {
        self.sd_pressures.get(k).copied().flatten()
    }
}

/// Whether the data give standard deviations (row 1 decides; the others
/// must follow it, [`check_points`]).
pub(crate) fn weighted(points: &[Point]) -> bool {
    points.first().is_some_and(|p| p.sd_m_dot.is_some() || p.sd_pressures.iter().any(Option::is_some))
}

/// Checks `points` for a seal of `fins` fins: finite positive values, an
/// exit below the supply, a leakage above 0, N − 1 cavity pressures each
/// between the exit and the supply and falling along the flow
/// (p0 > p1 > … > pe over those given), positive standard deviations given for every
/// measurement or for none, clearances one per fin, and at least
/// `parameters` measurements in all.
///
/// # Errors
/// [`CalibrationError::Data`] naming the row and column, or
/// [`CalibrationError::TooFewData`].
pub fn check_points(points: &[Point], fins: usize, parameters: usize) -> Result<(), CalibrationError> {
    let bad = |row: usize, column: &str, why: String| CalibrationError::Data { row, column: column.to_owned(), why };
    let positive = |row: usize, column: &str, v: f64, unit: &str| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(bad(row, column, format!("{v} {unit} must be finite and > 0")))
        }
    };
    let weighted = weighted(points);
    for (i, p) in points.iter().enumerate() {
        let row = i + 1;
        positive(row, "p0", p.p0, "Pa")?;
        positive(row, "t0", p.t0, "K")?;
        positive(row, "pe", p.pe, "Pa")?;
        if p.pe >= p.p0 {
            return Err(bad(row, "pe", format!("{} Pa must be below p0 = {} Pa (forward flow)", p.pe, p.p0)));
        }
        if let Some(m) = p.m_dot {
            positive(row, "m_dot", m, "kg/s")?;
        }
        if p.pressures.len() != fins - 1 {
            return Err(bad(
                row,
                "p1",
                format!("{} cavity pressures for a seal of {fins} fins: give p1 ... p{}", p.pressures.len(), fins - 1),
            ));
        }
        // The pressure line falls from p0 to pe through the pressures given.
        let mut upstream = (p.p0, "p0".to_owned());
        for (k, v) in p.pressures.iter().enumerate() {
            let Some(v) = *v else { continue };
            let name = format!("p{}", k + 1);
            positive(row, &name, v, "Pa")?;
            if v >= upstream.0 {
                return Err(bad(
                    row,
                    &name,
                    format!(
                        "{v} Pa is not below {} = {} Pa: the pressure line must fall along the flow (p0 > p1 > ... > pe)",
                        upstream.1, upstream.0
                    ),
                ));
            }
            if v <= p.pe {
                return Err(bad(
                    row,
                    &name,
                    format!("{v} Pa is not above pe = {} Pa: a cavity lies between the supply and the exit", p.pe),
                ));
            }
            upstream = (v, name);
        }
        // Standard deviations: for every measurement or for none.
        let sds = std::iter::once(("sd_m_dot".to_owned(), p.m_dot.is_some(), p.sd_m_dot)).chain(
            p.pressures.iter().enumerate().map(|(k, v)| (format!("sd_p{}", k + 1), v.is_some(), p.sd_pressure(k))),
        );
        for (name, measured, sd) in sds {
            match (measured, sd, weighted) {
                (true, None, true) => {
                    return Err(bad(
                        row,
                        &name,
                        "is missing: give a standard deviation for every measurement, or for none".into(),
                    ));
                }
                (true, Some(_), false) => {
                    return Err(bad(
                        row,
                        &name,
                        "is given here but not in row 1: give standard deviations for every measurement, or for none"
                            .into(),
                    ));
                }
                (_, Some(s), _) if !(s.is_finite() && s > 0.0) => {
                    return Err(bad(row, &name, format!("{s} must be finite and > 0")));
                }
                _ => {}
            }
        }
        if let Some(c) = &p.clearances {
            if c.len() != fins {
                return Err(bad(
                    row,
                    "c1",
                    format!("{} clearances for a seal of {fins} fins: give c1 ... c{fins}", c.len()),
                ));
            }
            for (j, &x) in c.iter().enumerate() {
                positive(row, &format!("c{}", j + 1), x, "m")?;
            }
        }
    }
    let data: usize = points.iter().map(Point::measurements).sum();
    if data < parameters {
        return Err(CalibrationError::TooFewData { data, parameters });
    }
    Ok(())
}
