//! The study sections' checks, made when the case is loaded: `[sweep]`
//! (list lengths, speeds, the Campbell table) and `[uncertainty]` (each
//! distribution, and each input with somewhere to go in the case). A bad
//! entry is a load error naming it, whether or not the command evaluates
//! the section; `sweep::evaluate` and `uncertainty::monte_carlo` use the
//! same checks.

use super::{Case, CaseFile, Dist, Edit, SweepSection, UncertaintySection};
use crate::error::UserError;

/// Checks the `[sweep]` of `file` (named `source`) without evaluating it:
/// what `sweep::evaluate` refuses, found when the case is loaded.
///
/// # Errors
/// One line naming `[sweep]` and the field: lists of the wrong length, a
/// Campbell table missing an ND, speeds not increasing.
pub(crate) fn check_sweep(file: &CaseFile, sweep: &SweepSection, source: &str) -> Result<(), UserError> {
    let err = |m: String| UserError::new(format!("{source}: [sweep] {m}"));
    let n = sweep.speed.len();
    if n < 2 {
        return Err(err("speed needs at least 2 points".into()));
    }
    if sweep.speed.iter().any(|s| !s.is_finite()) || sweep.speed.windows(2).any(|w| w[1] <= w[0]) {
        return Err(err("speed must be finite and strictly increasing".into()));
    }
    let lists = [
        ("p0", &sweep.p0),
        ("pe", &sweep.pe),
        ("t0", &sweep.t0),
        ("clearance_factor", &sweep.clearance_factor),
        ("swirl", &sweep.swirl),
    ];
    for (name, list) in &lists {
        if let Some(v) = list
            && v.len() != n
        {
            return Err(err(format!("{name} has {} values but speed has {n}: give one per point", v.len())));
        }
    }
    for (name, list) in &lists {
        if let Some(i) = list.as_ref().and_then(|v| v.iter().position(|x| !x.is_finite())) {
            return Err(err(format!("{name}[{}] is not a finite number", i + 1)));
        }
    }
    if let Some(i) = sweep.clearance_factor.as_ref().and_then(|v| v.iter().position(|&x| x <= 0.0)) {
        return Err(err(format!(
            "clearance_factor[{}] = {} is out of range: must be > 0 (it multiplies every gap)",
            i + 1,
            seal_flow::param::show(sweep.clearance_factor.as_ref().map_or(0.0, |v| v[i]))
        )));
    }
    if let Some(c) = &sweep.campbell {
        let base = file
            .mode
            .as_ref()
            .ok_or_else(|| err("campbell needs a [mode] section (torsion centre, amplitude)".into()))?;
        for line in c {
            if line.frequency.len() != n {
                return Err(err(format!(
                    "campbell ND {} has {} frequencies but speed has {n}: give one per point",
                    line.nd,
                    line.frequency.len()
                )));
            }
        }
        for nd in &base.nodal_diameters {
            if !c.iter().any(|l| l.nd == *nd) {
                return Err(err(format!("campbell has no line for ND {nd} of [mode] nodal_diameters")));
            }
        }
        for (i, line) in c.iter().enumerate() {
            if !base.nodal_diameters.contains(&line.nd) {
                return Err(err(format!(
                    "campbell entry {} is ND {}, which is not in [mode] nodal_diameters: add it there or remove the line",
                    i + 1,
                    line.nd
                )));
            }
            if c[..i].iter().any(|l| l.nd == line.nd) {
                return Err(err(format!("campbell has two lines for ND {}: give one per ND", line.nd)));
            }
        }
    }
    Ok(())
}

/// One uncertain input, resolved when the section is read: where a
/// sampled value goes in the case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    /// Multiplies every gap (or clearance).
    GapFactor,
    /// Multiplies the gap of fin j (0-based; written 1-based).
    GapFactorOf(usize),
    /// Supply total pressure, Pa.
    P0,
    /// Exit static pressure, Pa.
    Pe,
    /// Supply total temperature, K.
    T0,
    /// A uniform cavity swirl, m/s.
    Swirl,
    /// The frequency of every mode, Hz.
    Frequency,
    /// The torsion centre of every rigid rotation, m.
    TorsionCentre,
    /// The centre's radius r_c of every rotation, m.
    TorsionCentreRadius,
    /// Multiplies every honeycomb cell depth.
    CellDepthFactor,
    /// The honeycomb's open-area fraction.
    OpenFraction,
}

impl Input {
    /// The name as written in `[uncertainty]` (`gap_factors[j]` 1-based).
    pub fn name(self) -> String {
        match self {
            Input::GapFactor => "gap_factor".into(),
            Input::GapFactorOf(j) => format!("gap_factors[{}]", j + 1),
            Input::P0 => "p0".into(),
            Input::Pe => "pe".into(),
            Input::T0 => "t0".into(),
            Input::Swirl => "swirl".into(),
            Input::Frequency => "frequency".into(),
            Input::TorsionCentre => "torsion_centre".into(),
            Input::TorsionCentreRadius => "torsion_centre_radius".into(),
            Input::CellDepthFactor => "cell_depth_factor".into(),
            Input::OpenFraction => "open_fraction".into(),
        }
    }
}

impl Input {
    /// The unit of the input's values ("-" for a factor or fraction).
    pub fn unit(self) -> &'static str {
        match self {
            Input::P0 | Input::Pe => "Pa",
            Input::T0 => "K",
            Input::Swirl => "m/s",
            Input::Frequency => "Hz",
            Input::TorsionCentre | Input::TorsionCentreRadius => "m",
            Input::GapFactor | Input::GapFactorOf(_) | Input::CellDepthFactor | Input::OpenFraction => "-",
        }
    }
}

impl UncertaintySection {
    /// The inputs given, in the one fixed order the samples are drawn in.
    pub(crate) fn entries(&self) -> Vec<(Input, Dist)> {
        let all = [
            (Input::GapFactor, self.gap_factor),
            (Input::P0, self.p0),
            (Input::Pe, self.pe),
            (Input::T0, self.t0),
            (Input::Swirl, self.swirl),
            (Input::Frequency, self.frequency),
            (Input::TorsionCentre, self.torsion_centre),
            (Input::TorsionCentreRadius, self.torsion_centre_radius),
            (Input::CellDepthFactor, self.cell_depth_factor),
            (Input::OpenFraction, self.open_fraction),
        ];
        let mut out: Vec<(Input, Dist)> = all.into_iter().filter_map(|(n, d)| d.map(|d| (n, d))).collect();
        if let Some(v) = &self.gap_factors {
            out.extend(v.iter().enumerate().map(|(j, d)| (Input::GapFactorOf(j), *d)));
        }
        out
    }
}

impl Input {
    /// The edit of the case that sets this input to `x`.
    pub(crate) fn edit(self, x: f64) -> Edit {
        match self {
            Input::GapFactorOf(j) => Edit::GapFactorOf(j, x),
            Input::GapFactor => Edit::GapFactor(x),
            Input::P0 => Edit::P0(x),
            Input::Pe => Edit::Pe(x),
            Input::T0 => Edit::T0(x),
            Input::Swirl => Edit::UniformSwirl(x),
            Input::Frequency => Edit::Frequency(x),
            Input::TorsionCentre => Edit::TorsionCentre(x),
            Input::TorsionCentreRadius => Edit::TorsionCentreRadius(x),
            Input::CellDepthFactor => Edit::CellDepthFactor(x),
            Input::OpenFraction => Edit::OpenFraction(x),
        }
    }
}

/// Checks the `[uncertainty]` of `file` (named `source`), whose validated
/// case is `case`, without sampling it: what `uncertainty::monte_carlo` refuses, found
/// when the case is loaded.
///
/// # Errors
/// One line naming `[uncertainty]` and the entry.
pub(crate) fn check_uncertainty(
    file: &CaseFile,
    section: &UncertaintySection,
    source: &str,
    case: &Case,
) -> Result<(), UserError> {
    let entries = checked_entries(file, section, source)?;
    let inputs: Vec<Input> = entries.iter().map(|(n, _)| *n).collect();
    centre_radius_acts(file, case, &inputs, source)
}

/// A sampled centre's radius needs a stepped seal with rotating modes
/// (elsewhere it does not change W), checked on the validated `case`.
pub(crate) fn centre_radius_acts(
    file: &CaseFile,
    case: &Case,
    inputs: &[Input],
    source: &str,
) -> Result<(), UserError> {
    let err = |m: String| UserError::new(format!("{source}: [uncertainty] {m}"));
    let nominal_case = case;
    if inputs.contains(&Input::TorsionCentreRadius) {
        let stepped = nominal_case.seal().geometry().rotation_needs_centre_radius();
        let rotations = file.mode.is_some()
            || file.modes.as_ref().is_some_and(|list| {
                list.iter().any(|e| e.torsion_centre.is_some() || e.motion.is_some_and(|m| m.rotation != 0.0))
            });
        if !(stepped && rotations) {
            return Err(err(
                "torsion_centre_radius needs a stepped seal ([geometry] tip_radii that differ, or a land normal that is not radial) with rotating modes ([mode], or [[modes]] with torsion_centre or a motion's rotation): elsewhere the centre's radius does not change W".into(),
            ));
        }
    }
    Ok(())
}

/// The entries of `section` in their fixed order, each checked, and each
/// with somewhere to go in `file`'s case (the torsion centre's radius is
/// checked on the validated case).
///
/// # Errors
/// No entry, an invalid distribution, or an input the case cannot take.
pub(crate) fn checked_entries(
    file: &CaseFile,
    section: &UncertaintySection,
    source: &str,
) -> Result<Vec<(Input, Dist)>, UserError> {
    let err = |m: String| UserError::new(format!("{source}: [uncertainty] {m}"));
    let entries = section.entries();
    if entries.is_empty() {
        return Err(err(
            "has no entry: give at least one of gap_factor, p0, pe, t0, swirl, frequency, torsion_centre, torsion_centre_radius, cell_depth_factor, open_fraction".into()
        ));
    }
    for (input, d) in &entries {
        d.check(&input.name()).map_err(err)?;
    }
    if let Some(v) = &section.gap_factors {
        let fins = file.geometry.fins();
        if v.len() != fins {
            return Err(err(format!(
                "gap_factors has {} entries but the seal has {fins} fins: give one per fin",
                v.len()
            )));
        }
    }
    // An input must have somewhere to go: a sampled frequency replaces the
    // one frequency of [mode] (or of [[modes]] entries that share one); a
    // torsion centre needs rigid-rotation modes. Otherwise refuse, rather
    // than give every mode one frequency or ignore the input.
    let inputs: Vec<Input> = entries.iter().map(|(n, _)| *n).collect();
    // The honeycomb's inputs need cells to act on.
    if let Some(i) = inputs.iter().find(|i| matches!(i, Input::CellDepthFactor | Input::OpenFraction))
        && file.honeycomb.is_none()
    {
        return Err(err(format!("{} needs a [honeycomb] section: the case has a smooth land", i.name())));
    }
    if inputs.contains(&Input::Frequency) {
        let distinct = |v: &[f64]| v.iter().any(|&f| f != v[0]);
        let ok = match (&file.mode, &file.modes) {
            (Some(_), _) => true,
            (None, Some(list)) => !distinct(&list.iter().map(|e| e.frequency).collect::<Vec<_>>()),
            _ => false,
        };
        if !ok {
            return Err(err(
                "frequency needs one frequency to sample: a [mode] section, or [[modes]] entries that share one (this case's modes have several, or come from [fe])".into(),
            ));
        }
    }
    if inputs.contains(&Input::TorsionCentre) {
        let ok = file.mode.is_some()
            || file.modes.as_ref().is_some_and(|list| list.iter().any(|e| e.torsion_centre.is_some()));
        if !ok {
            return Err(err(
                "torsion_centre needs rigid-rotation modes ([mode], or [[modes]] with torsion_centre): this case's modes are general shapes".into(),
            ));
        }
    }
    Ok(entries)
}

/// The z of the 5 % and 95 % quantiles of the standard normal.
const Z95: f64 = 1.6448536269514722;

impl Dist {
    pub(crate) fn check(&self, field: &str) -> Result<(), String> {
        let ok = |x: f64| x.is_finite();
        match *self {
            Dist::Normal { mean, sd } if ok(mean) && ok(sd) && sd > 0.0 => Ok(()),
            Dist::Normal { .. } => Err(format!("{field}: a normal needs a finite mean and sd > 0")),
            Dist::Uniform { low, high } if ok(low) && ok(high) && low < high => Ok(()),
            Dist::Uniform { .. } => Err(format!("{field}: a uniform needs finite low < high")),
            Dist::Lognormal { median, sigma } if ok(median) && median > 0.0 && ok(sigma) && sigma > 0.0 => Ok(()),
            Dist::Lognormal { .. } => Err(format!("{field}: a lognormal needs median > 0 and sigma > 0")),
        }?;
        // The sensitivity runs the case at the 5 % and 95 % quantiles: both
        // must be numbers (sd = 1.2e308 puts them at ±inf).
        let (lo, hi) = self.p5_p95();
        if !(lo.is_finite() && hi.is_finite() && self.nominal().is_finite()) {
            return Err(format!(
                "{field}: its 5 % and 95 % quantiles ({} .. {}) overflow double precision: narrow the distribution",
                seal_flow::param::show(lo),
                seal_flow::param::show(hi)
            ));
        }
        Ok(())
    }

    /// The nominal value: the mean, the midpoint or the median.
    pub fn nominal(&self) -> f64 {
        match *self {
            Dist::Normal { mean, .. } => mean,
            Dist::Uniform { low, high } => 0.5 * low + 0.5 * high,
            Dist::Lognormal { median, .. } => median,
        }
    }

    /// The standard deviation of the input: sd; (high − low)/√12; and
    /// median·e^(σ²/2)·√(e^(σ²) − 1) for the lognormal.
    pub fn sd(&self) -> f64 {
        match *self {
            Dist::Normal { sd, .. } => sd,
            // Halves first: high − low overflows for ±1e308.
            Dist::Uniform { low, high } => (0.5 * high - 0.5 * low) / 3f64.sqrt(),
            Dist::Lognormal { median, sigma } => median * (0.5 * sigma * sigma).exp() * (sigma * sigma).exp_m1().sqrt(),
        }
    }

    /// The 5 % and 95 % quantiles (the ends of a tornado bar).
    pub fn p5_p95(&self) -> (f64, f64) {
        match *self {
            Dist::Normal { mean, sd } => (mean - Z95 * sd, mean + Z95 * sd),
            // Weighted sums: high − low overflows for ±1e308.
            Dist::Uniform { low, high } => (0.95 * low + 0.05 * high, 0.05 * low + 0.95 * high),
            Dist::Lognormal { median, sigma } => (median * (-Z95 * sigma).exp(), median * (Z95 * sigma).exp()),
        }
    }
}
