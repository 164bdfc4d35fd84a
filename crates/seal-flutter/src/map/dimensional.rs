//! The dimensional map over a case (`map --case`): the torsion centre r/L
//! or a uniform swirl against the frequency or the ND, streamed to CSV.

use super::csv::text_len;
use super::{FloatText, MAX_FLOAT_TEXT, fmt_f64, linspace, logspace, stream_rows};
use crate::case::Case;
use crate::error::UserError;
use seal_flow::param::show;
use seal_linear::{Barotropy, Labyrinth, Mode, MultiWorkspace, Options};
use std::io::Write;

/// The second axis of a dimensional map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DimAxis {
    /// Frequency, Hz, log-spaced over the range with `n` points.
    Frequency(f64, f64),
    /// Nodal diameters from the first to the last, every integer (signed;
    /// empty when the last is below the first).
    NodalDiameter(i32, i32),
}

/// The first (row) axis of a dimensional map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RowAxis {
    /// The torsion centre r/L, linearly spaced: every point is a rigid
    /// rotation about r.
    TorsionCentre(f64, f64),
    /// A uniform cavity swirl U (m/s, relative to the vibrating part),
    /// linearly spaced (docs/theory.md §9): the case's own mode shape.
    Swirl(f64, f64),
}

/// A dimensional map over a case: torsion centre r/L or swirl × frequency
/// or × ND.
#[derive(Debug, Clone)]
pub struct DimMap {
    /// The seal (two or N fins).
    pub seal: Labyrinth,
    /// The case's first mode (frequency, ND, shape, amplitude, inertia).
    pub base: Mode,
    /// Every mode of the case: on an ND axis each ND takes its own entry
    /// (frequency and shape, docs/theory.md §10) when the case has one, and
    /// `base` at that ND otherwise.
    pub modes: Vec<Mode>,
    /// Barotropy and options.
    pub barotropy: Barotropy,
    /// Options.
    pub options: Options,
    /// The row axis, linearly spaced with `n` points.
    pub rows: RowAxis,
    /// The second axis.
    pub axis: DimAxis,
    /// Points on the row axis (and on a frequency axis).
    pub n: usize,
    /// The fins from the drawing, when the case gives clearances: a
    /// torsion-centre row's rotation then moves the clearances and the
    /// effective gaps follow (docs/theory.md §13).
    pub drawing: Option<Vec<seal_flow::discharge::FinDischarge>>,
    /// A stepped seal's rotations: the radius r_c of their centre (m); a
    /// torsion-centre row then rotates about (r/L · L, r_c) by the chord
    /// rule (docs/theory.md §14).
    pub centre_radius: Option<f64>,
}

impl DimMap {
    /// The map of `case` over `rows` × `axis` with `n` points per axis, the
    /// case's checks applied to the axes (docs/theory.md §9, §12): a
    /// torsion-centre row needs rigid rotations (a case of general shapes
    /// is mapped over swirl instead), |U| stays below the low-Mach limit
    /// [`crate::swirl::SWIRL_MAX_MACH`] a_c, and frequencies keep every
    /// cavity's Ω within [`crate::validity::OMEGA_MAX`]. A frequency axis
    /// maps one ND: `nd` (the case's own mode of that ND, or its first mode
    /// moved to it), or the case's only one.
    ///
    /// # Errors
    /// A one-line [`UserError`] naming the flag (`--r-range`,
    /// `--swirl-range`, `--frequency-range`, `--nd`) and its valid range.
    pub fn of_case(case: &Case, rows: RowAxis, axis: DimAxis, nd: Option<i32>, n: usize) -> Result<Self, UserError> {
        match rows {
            RowAxis::TorsionCentre(..) => {
                // From the drawing every mode reads as a general shape, but a
                // rotation about each row's centre is rebuilt from the fins.
                if !case.rotations() && case.rotation_radius().is_none() {
                    return Err(UserError::new(format!(
                        "--r-range maps rigid rotations about a torsion centre, but {} has general mode shapes: map them over --swirl-range A:B (m/s) instead",
                        case.source()
                    )));
                }
            }
            RowAxis::Swirl(x, y) => {
                let limit = crate::swirl::SWIRL_MAX_MACH * case.seal().a_c();
                if x.abs().max(y.abs()) >= limit {
                    return Err(UserError::new(format!(
                        "--swirl-range = {}:{} is out of range: |U| must stay below {} a_c = {} m/s",
                        show(x),
                        show(y),
                        crate::swirl::SWIRL_MAX_MACH,
                        crate::output::five_digits(limit)
                    )));
                }
            }
        }
        if let DimAxis::Frequency(c, d) = axis {
            let limit = crate::validity::frequency_limit(case.seal());
            if c <= 0.0 || d > limit || limit.is_nan() {
                return Err(UserError::new(format!(
                    "--frequency-range = {}:{} is out of range: frequencies must be > 0 Hz and at most {} Hz for {} (Omega <= {}, as for run)",
                    show(c),
                    show(d),
                    crate::output::five_digits(limit),
                    case.source(),
                    show(crate::validity::OMEGA_MAX)
                )));
            }
        }
        let base = match (axis, nd) {
            (DimAxis::Frequency(..), Some(nd)) => case
                .modes()
                .iter()
                .find(|m| m.mode().nodal_diameter() == nd)
                .map(|m| m.mode().clone())
                .or_else(|| case.modes().first().map(|m| m.mode().with_nodal_diameter(nd))),
            (DimAxis::Frequency(..), None) => {
                let mut nds: Vec<i32> = case.modes().iter().map(|m| m.mode().nodal_diameter()).collect();
                nds.sort_unstable();
                nds.dedup();
                if nds.len() > 1 {
                    return Err(UserError::new(format!(
                        "--frequency-range maps one nodal diameter: give --nd N ({} has NDs {})",
                        case.source(),
                        nds.iter().map(i32::to_string).collect::<Vec<_>>().join(", ")
                    )));
                }
                case.modes().first().map(|m| m.mode().clone())
            }
            _ => case.modes().first().map(|m| m.mode().clone()),
        }
        .ok_or_else(|| UserError::new("the case has no mode"))?;
        // Over honeycomb cells a wave at ND != 0 needs the land's speed
        // (docs/theory.md §15), which a case may leave unknown.
        let travelling = match axis {
            DimAxis::NodalDiameter(x, y) => x != 0 || y != 0,
            DimAxis::Frequency(..) => base.nodal_diameter() != 0,
        };
        if travelling && case.seal().geometry().honeycomb().is_some_and(|h| h.land_speed().is_none()) {
            return Err(UserError::new(format!(
                "{}: [honeycomb] land_speed is not known (a given [swirl], or interlocking fins) and the map reaches ND != 0, where the cells see their land's frequency: give land_speed (m/s relative to the vibrating part), or map ND 0 only",
                case.source()
            )));
        }
        Ok(DimMap {
            seal: case.seal().clone(),
            base,
            modes: case.solver_modes(),
            barotropy: case.barotropy(),
            options: case.options(),
            rows,
            axis,
            n,
            centre_radius: case.rotation_radius(),
            drawing: case.drawing().map(|d| d.fins.clone()),
        })
    }

    /// The number of rows the map writes.
    pub fn row_count(&self) -> f64 {
        let cols = match self.axis {
            DimAxis::Frequency(..) => self.n as f64,
            DimAxis::NodalDiameter(x, y) => f64::from(y) - f64::from(x) + 1.0,
        };
        self.n as f64 * cols
    }
}

impl DimMap {
    /// An upper bound on the CSV's size in bytes: the row axis's texts
    /// exactly, every other number at the longest float text (an ND at its
    /// longest, `-100000`) and the longest flags.
    pub fn size_bound(&self) -> f64 {
        let (lo, hi) = match self.rows {
            RowAxis::TorsionCentre(a, b) | RowAxis::Swirl(a, b) => (a, b),
        };
        let m = self.axis_len() as f64;
        let per_point = (3 * MAX_FLOAT_TEXT + "-100000".len() + ",,,,,false,unstable\n".len()) as f64;
        "swirl_m_s,frequency_hz,nd,work_per_cycle_j,w_tilde,stable,verdict\n".len() as f64
            + m * text_len(self.n, |i| linspace(lo, hi, self.n, i))
            + self.n as f64 * m * per_point
    }

    pub(super) fn axis_len(&self) -> usize {
        match self.axis {
            DimAxis::Frequency(..) => self.n,
            DimAxis::NodalDiameter(a, b) => usize::try_from(i64::from(b) - i64::from(a) + 1).unwrap_or(0),
        }
    }

    /// Streams the map as CSV, row-axis-major:
    /// `r_over_l,frequency_hz,nd,work_per_cycle_j,w_tilde,stable,verdict`
    /// over the torsion centre,
    /// `swirl_m_s,frequency_hz,nd,work_per_cycle_j,w_tilde,stable,verdict`
    /// over the swirl (`w_tilde` is empty where it is not defined: N ≥ 3
    /// fins or a general shape). A point whose solve fails stops the map
    /// with an error naming the point: no row has empty result cells.
    ///
    /// # Errors
    /// The writer's I/O error, or [`std::io::ErrorKind::InvalidData`]
    /// naming the first point that cannot be solved.
    pub fn write_csv<W: Write>(&self, out: W, progress: bool) -> std::io::Result<()> {
        let m = self.axis_len();
        let pitch = self.seal.pitch();
        // Fin positions once, for rebuilding a drawn rotation per cell.
        let positions = self.seal.fin_positions();
        // A stepped seal's centre radius and geometry, for its rotations.
        let stepped = self.centre_radius.map(|rc| (rc, self.seal.geometry()));
        let (header, (lo, hi)) = match self.rows {
            RowAxis::TorsionCentre(a, b) => {
                ("r_over_l,frequency_hz,nd,work_per_cycle_j,w_tilde,stable,verdict\n", (a, b))
            }
            RowAxis::Swirl(a, b) => ("swirl_m_s,frequency_hz,nd,work_per_cycle_j,w_tilde,stable,verdict\n", (a, b)),
        };
        stream_rows(out, header, self.n, m, progress, |i, buf| {
            let x = linspace(lo, hi, self.n, i);
            let x_text = fmt_f64(x);
            let mut r = FloatText::new();
            let mut ws = MultiWorkspace::new();
            // The seal with this row's swirl, or the case's own.
            let seal = match self.rows {
                RowAxis::TorsionCentre(..) => Ok(self.seal.clone()),
                RowAxis::Swirl(..) => self.seal.clone().with_uniform_swirl(x),
            };
            for j in 0..m {
                let (own, f, nd) = match self.axis {
                    DimAxis::Frequency(a, b) => (&self.base, logspace(a, b, m, j), self.base.nodal_diameter()),
                    DimAxis::NodalDiameter(a, _) => {
                        let nd = i32::try_from(i64::from(a) + j as i64).unwrap_or(i32::MAX);
                        let own = self.modes.iter().find(|m| m.nodal_diameter() == nd).unwrap_or(&self.base);
                        (own, own.frequency(), nd)
                    }
                };
                let mode = own
                    .with_frequency(f)
                    .and_then(|m| match (self.rows, &self.drawing, stepped) {
                        // A stepped seal's rotation about (r/L · L, r_c) by the chord rule.
                        (RowAxis::TorsionCentre(..), _, Some((rc, geo))) => {
                            let shape = geo.rigid_shape(&seal_linear::Motion::rotation_about(x * pitch, rc))?;
                            let m = Mode::general(
                                m.frequency(),
                                m.nodal_diameter(),
                                shape,
                                m.amplitude(),
                                m.modal_inertia(),
                            )?;
                            match &self.drawing {
                                None => Ok(m),
                                Some(fins) => crate::case::drawn_mode(&m, fins, &positions, pitch),
                            }
                        }
                        (RowAxis::TorsionCentre(..), None, None) => m.with_torsion_centre(x * pitch),
                        (RowAxis::TorsionCentre(..), Some(fins), None) => {
                            crate::case::drawn_mode(&m.with_torsion_centre(x * pitch)?, fins, &positions, pitch)
                        }
                        (RowAxis::Swirl(..), _, _) => Ok(m),
                    })
                    .map(|m| m.with_nodal_diameter(nd));
                buf.push_bytes(x_text.as_bytes());
                buf.push_bytes(b",");
                r.push(buf, f);
                buf.push_bytes(b",");
                buf.push_bytes(nd.to_string().as_bytes());
                let result = mode.and_then(|mode| {
                    seal.as_ref()
                        .map_err(Clone::clone)?
                        .evaluate_in(&mut ws, &mode, self.barotropy, self.options)
                        .map(|x| (x.work_per_cycle, x.w_tilde, x.stable, x.verdict))
                });
                match result {
                    Ok((work, w_tilde, stable, verdict)) => {
                        buf.push_bytes(b",");
                        r.push(buf, work);
                        buf.push_bytes(b",");
                        if let Some(w) = w_tilde {
                            r.push(buf, w);
                        }
                        buf.push_bytes(if stable { b",true," } else { b",false," });
                        buf.push_bytes(verdict.name().as_bytes());
                        buf.push_bytes(b"\n");
                    }
                    Err(e) => {
                        let what = match self.rows {
                            RowAxis::TorsionCentre(..) => format!("r/L = {}", seal_flow::param::show(x)),
                            RowAxis::Swirl(..) => format!("swirl {} m/s", seal_flow::param::show(x)),
                        };
                        return Err(format!(
                            "the point {what}, {} Hz, ND {nd} cannot be solved: {}",
                            seal_flow::param::show(f),
                            crate::error::flag_err(e)
                        ));
                    }
                }
            }
            Ok(())
        })
    }
}
