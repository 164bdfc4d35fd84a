//! The `[swirl]` section of a case: a given cavity swirl, or one estimated
//! from the machine (docs/theory.md §9).

use crate::case::schema::SwirlSection;
pub use crate::case::schema::Vibrating;
use crate::error::UserError;
use seal_flow::swirl::{FinsOn, SwirlInputs, estimate_swirl};
use seal_flow::{FlowError, param::show};
use seal_linear::Labyrinth;

/// Swirl at or above this multiple of a_c is refused (far outside the
/// low-Mach model); above [`SWIRL_WARN_MACH`] a_c it is warned about.
pub const SWIRL_MAX_MACH: f64 = 10.0;
/// Swirl Mach number above which a warning is given.
pub const SWIRL_WARN_MACH: f64 = 0.3;

/// (swirl relative to the vibrating part per cavity, the estimated swirl in
/// the stationary frame when estimated).
///
/// # Errors
/// One line naming `[swirl]` and the field.
pub fn of_case(
    section: Option<&SwirlSection>,
    seal: &Labyrinth,
    clearances: Option<&[f64]>,
    source: &str,
) -> Result<(Vec<f64>, Option<Vec<f64>>), UserError> {
    let (nc, a_c) = (seal.cavities(), seal.a_c());
    let err = |msg: String| UserError::new(format!("{source}: [swirl] {msg}"));
    let Some(sw) = section else { return Ok((vec![0.0; nc], None)) };
    let check_u = |name: &str, u: f64| -> Result<f64, UserError> {
        if u.is_finite() && u.abs() < SWIRL_MAX_MACH * a_c {
            Ok(u)
        } else {
            Err(err(format!(
                "{name} = {} m/s is out of range: must be finite with |U| < {SWIRL_MAX_MACH} a_c = {} m/s",
                show(u),
                crate::output::five_digits(SWIRL_MAX_MACH * a_c)
            ))
            .about(format!("[swirl] {name}")))
        }
    };
    // The estimate's inputs; viscosity is its only optional one.
    let estimate_given =
        sw.rotor_speed.is_some() || sw.inlet_ratio.is_some() || sw.fins_on.is_some() || sw.vibrating.is_some();
    let estimated = estimate_given || sw.viscosity.is_some();
    match (sw.cavity, &sw.cavities, estimated) {
        (Some(u), None, false) => Ok((vec![check_u("cavity", u)?; nc], None)),
        (None, Some(v), false) => {
            if v.len() != nc {
                return Err(err(format!("cavities has {} values: the seal has {nc} cavities", v.len())));
            }
            let out = v.iter().map(|&u| check_u("cavities", u)).collect::<Result<Vec<_>, _>>()?;
            Ok((out, None))
        }
        (None, None, true) => {
            let need = |name: &str| {
                err(format!(
                    "{name} is missing: an estimated swirl needs rotor_speed, inlet_ratio, fins_on and vibrating"
                ))
            };
            let rotor_speed = sw.rotor_speed.ok_or_else(|| need("rotor_speed"))?;
            let inlet_ratio = sw.inlet_ratio.ok_or_else(|| need("inlet_ratio"))?;
            let fins_on = sw.fins_on.ok_or_else(|| need("fins_on"))?;
            let vibrating = sw.vibrating.ok_or_else(|| need("vibrating"))?;
            let stationary =
                estimate(seal, clearances, rotor_speed, inlet_ratio, fins_on, sw.viscosity).map_err(|e| {
                    match e.param() {
                        Some(_) => UserError::from_library(&e, |name| format!("[swirl] {name}"))
                            .prefixed(&format!("{source}: ")),
                        None => err(format!("the swirl estimate failed: {e}")),
                    }
                })?;
            // Relative to a vibrating rotor: minus its surface speed at each
            // cavity's mean radius (docs/theory.md §14; R for a straight seal).
            let radii = seal.cavity_radii();
            let relative: Vec<f64> = stationary
                .iter()
                .zip(&radii)
                .map(|(u, r)| match vibrating {
                    Vibrating::Rotor => u - rotor_speed * r,
                    Vibrating::Stator => *u,
                })
                .collect();
            for &u in &relative {
                check_u("estimated swirl", u)?;
            }
            Ok((relative, Some(stationary)))
        }
        (None, None, false) => {
            Err(err("is empty: give cavity, cavities, or rotor_speed with inlet_ratio, fins_on and vibrating".into()))
        }
        // A viscosity alone beside a given swirl would do nothing.
        (Some(_), None, true) | (None, Some(_), true) if !estimate_given => {
            Err(err("viscosity is for an estimated swirl (rotor_speed, inlet_ratio, fins_on, vibrating): with cavity or cavities given it does nothing, so leave it out".into()))
        }
        _ => Err(err(
            "give one of cavity, cavities, or an estimate (rotor_speed, inlet_ratio, fins_on, vibrating), not several"
                .into(),
        )),
    }
}

fn estimate(
    seal: &Labyrinth,
    clearances: Option<&[f64]>,
    rotor_speed: f64,
    inlet_ratio: f64,
    fins_on: FinsOn,
    viscosity: Option<f64>,
) -> Result<Vec<f64>, FlowError> {
    // The two-fin seal is the one-cavity labyrinth. D_h uses the geometric
    // clearance when the drawing gives it (as ROSS does), else the gap.
    let (gaps, heights, pressures) = (seal.gaps(), seal.heights(), seal.cavity_pressures());
    let gaps = clearances.unwrap_or(gaps);
    let cavity_radii = seal.cavity_radii();
    estimate_swirl(&SwirlInputs {
        m_dot_per_length: seal.m_dot_per_length(),
        radius: seal.radius(),
        pitch: seal.pitch(),
        gaps,
        heights,
        cavity_pressures: pressures,
        temperature: seal.operating().t0,
        r_gas: seal.gas().r_gas(),
        rotor_speed,
        inlet_ratio,
        fins_on,
        viscosity,
        cavity_radii: seal.is_stepped().then_some(&cavity_radii[..]),
    })
}
