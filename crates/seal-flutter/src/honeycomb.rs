//! The `[honeycomb]` section of a case: open cells in the land over the
//! cavities, a capacitance on each (docs/theory.md §15).
//!
//! ```toml
//! [honeycomb]
//! cell_depth = 3.0e-3          # m, every cavity, or [d1, ..., d(N-1)] (0: smooth land there)
//! open_fraction = 0.88         # in (0, 1]; or cell_size and foil_thickness (m): (1 - t/D)^2
//! cell_process = "isentropic"  # or "isothermal"
//! # land_speed = -150.0        # m/s relative to the vibrating part; by default from [swirl]
//! ```
//!
//! The land's speed relative to the vibrating part follows from `[swirl]`'s
//! rotor speed and which part carries the fins and which vibrates: the land
//! is on the part without the fins, so it moves relative to the vibrating
//! part only where the fins' part vibrates (−Ω_rot R̄_k on a vibrating rotor,
//! +Ω_rot R̄_k on a vibrating stator). Without `[swirl]` the seal is at rest
//! in the vibrating part's frame (U_land = 0). A given swirl, or interlocking
//! fins, leave it unknown: modes at ND ≠ 0 are then refused
//! (`validity::check`) until `land_speed` is given.

use crate::case::schema::{HoneycombSection, SwirlSection, Vibrating};
use crate::error::{UserError, param_message};
use seal_flow::swirl::FinsOn;
use seal_linear::{Honeycomb, LinearError, MultiGeometry};

/// k d = |ω_land| d/a_c above this warns: the cells are no longer short
/// against the wavelength, and the lumped capacitance is off by about
/// (kd)²/3 (3 % at 0.3; a quarter-wave cell resonates at kd = π/2).
pub const CELL_WAVE_WARN: f64 = 0.3;

/// The land speed U_land,k (m/s per cavity, relative to the vibrating part)
/// that `[swirl]` implies, or `None` where it cannot be known.
fn land_speed_of(swirl: Option<&SwirlSection>, radii: &[f64]) -> Option<Vec<f64>> {
    let Some(sw) = swirl else { return Some(vec![0.0; radii.len()]) };
    let (rotor, fins, vibrating) = (sw.rotor_speed?, sw.fins_on?, sw.vibrating?);
    // The land is on the part without the fins (interlocking: on both).
    let speed = match (fins, vibrating) {
        (FinsOn::Interlocking, _) => return None,
        (FinsOn::Rotor, Vibrating::Rotor) => -rotor,
        (FinsOn::Stator, Vibrating::Stator) => rotor,
        (FinsOn::Rotor, Vibrating::Stator) | (FinsOn::Stator, Vibrating::Rotor) => 0.0,
    };
    Some(radii.iter().map(|r| speed * r + 0.0).collect())
}

/// The one-line error of the cells that the library refused with `e`,
/// naming the `[honeycomb]` field; the one place the file's load and a
/// typed edit of the cells make it.
pub(crate) fn cells_error(e: LinearError, source: &str) -> UserError {
    match e.param() {
        Some(p) => UserError::new(format!("{source}: [honeycomb] {}", param_message(p.name, p)))
            .about(format!("[honeycomb] {}", p.name)),
        None => UserError::new(format!("{source}: [honeycomb] {e}")),
    }
}

/// `geometry` with the cells of `section`, the land speed from
/// `section.land_speed` or, by default, from `swirl` (the machine's
/// `[swirl]`, as the case file gave it before any edit: a sweep's swirl
/// changes the gas, not the rotor).
///
/// # Errors
/// One line naming `[honeycomb]` and the field.
pub fn with_cells(
    section: Option<&HoneycombSection>,
    swirl: Option<&SwirlSection>,
    geometry: MultiGeometry,
    source: &str,
) -> Result<MultiGeometry, UserError> {
    let Some(h) = section else { return Ok(geometry) };
    let nc = geometry.cavities();
    let err = |msg: String| UserError::new(format!("{source}: [honeycomb] {msg}"));
    let count = |name: &str, n: usize| {
        err(format!("{name} has {n} values: the seal has {nc} cavities (give one value, or one per cavity)"))
    };
    let depths = h.cell_depth.0.to_vec(nc).ok_or_else(|| count("cell_depth", h.cell_depth.0.len()))?;
    let library = |e: LinearError| cells_error(e, source);
    let open = match (h.open_fraction, h.cell_size, h.foil_thickness) {
        (Some(phi), None, None) => phi,
        (None, Some(d), Some(t)) => Honeycomb::open_fraction_of(d, t).map_err(library)?,
        (None, None, None) => {
            return Err(err(
                "open_fraction is missing: give it (in (0, 1]), or cell_size and foil_thickness (m)".into()
            ));
        }
        (None, Some(_), None) | (None, None, Some(_)) => {
            return Err(err("cell_size and foil_thickness go together: give both (m), or open_fraction".into()));
        }
        (Some(_), _, _) => {
            return Err(err(
                "give open_fraction, or cell_size and foil_thickness (from which it is computed), not both".into(),
            ));
        }
    };
    let radii: Vec<f64> = (0..nc).map(|c| geometry.mean_radius(c)).collect();
    let land_speed = match &h.land_speed {
        Some(u) => Some(u.0.to_vec(nc).ok_or_else(|| count("land_speed", u.0.len()))?),
        None => land_speed_of(swirl, &radii),
    };
    let cells = Honeycomb::new(depths, open, h.cell_process.unwrap_or_default(), land_speed).map_err(library)?;
    geometry.with_honeycomb(cells).map_err(library)
}

/// The warnings of what §15 leaves out, for a seal over cells: the swirl
/// estimate's smooth-wall shear (`estimated`), and the leakage of effective
/// gaps from the drawing's smooth-land correlations (`drawn`).
pub fn warnings(geometry: &MultiGeometry, estimated: bool, drawn: bool) -> Vec<String> {
    let mut w = Vec::new();
    if geometry.honeycomb().is_none() {
        return w;
    }
    if estimated {
        w.push(
            "[swirl] estimated over honeycomb cells with the smooth-wall shear of docs/theory.md §9: a honeycomb land drags the gas harder, so the estimated swirl is uncertain (give the swirl measured or from CFD as [swirl] cavity or cavities)"
                .into(),
        );
    }
    if drawn {
        w.push(
            "[honeycomb] the effective gaps from the drawing are those of a smooth land: open cells under a fin tip change the leakage (Zimmermann-Wolff: from +97 % at clearance/cell size 0.05 to -12 % at 0.4), which is not modelled (docs/theory.md §15): calibrate C_d or give [discharge] model = \"constant\""
                .into(),
        );
    }
    w
}
