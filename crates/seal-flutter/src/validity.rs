//! Inputs outside the model's assumptions (docs/theory.md §12): warnings,
//! and the one geometric impossibility that is an error (a gap that closes
//! within the amplitude).

use crate::error::UserError;
use crate::output::five_digits;
use crate::swirl::SWIRL_WARN_MACH;
use seal_flow::param::show;
use seal_linear::Labyrinth;
use seal_linear::{Mode, Shape};

/// ε = F_a Δθ/h′ above this warns: the linearisation needs ε ≪ 1.
pub const EPSILON_WARN: f64 = 0.1;
/// Cavity aspect ratios L/s outside this range warn (the paper's seals have L/s ≈ 1.6).
pub const ASPECT_RANGE: (f64, f64) = (0.25, 8.0);
/// |ẽh′| above this warns: the torsion centre nearly zeroes the gap forcing.
pub const EH_WARN: f64 = 1e6;
/// The largest discharge group Ω = ω ρ V/(γ ṁ) of any cavity accepted for
/// a dimensional result: the condition number of the harmonic system grows
/// like Ω off resonance and like Ω² at the acoustic resonance, so up to
/// 1e5 at least six digits of W survive in every model (the HO and CV
/// columns alike); beyond, the verdict would be rounding.
pub const OMEGA_MAX: f64 = 1e5;
/// The smallest modal amplitude accepted: W ∝ amplitude² stays a normal
/// double far above this (at 1e-300 it printed +0.00000e0 J UNSTABLE).
pub const AMPLITUDE_MIN: f64 = 1e-100;
/// The smallest |St| of a mode with ND ≠ 0, as the closed forms accept it.
pub const ST_MIN: f64 = 1e-150;
/// A swirl step between neighbouring cavities above this Mach number warns.
pub const SWIRL_STEP_WARN_MACH: f64 = 0.1;
/// A steady state held to a relative accuracy worse than this warns
/// ([`seal_flow::MultiFinState::accuracy`]): near π_T = 1, with many fins,
/// double precision holds the leakage and the fins' flows to fewer than
/// eight digits, and W and ζ to no more.
pub const STEADY_ACCURACY_WARN: f64 = 1e-8;

/// Per fin: the gap change amplitude |δH_j| Δq, m.
fn gap_swing(mode: &Mode, positions: &[f64]) -> Vec<f64> {
    match mode.shape() {
        Shape::Torsion { centre } => positions.iter().map(|x| (centre - x).abs() * mode.amplitude()).collect(),
        Shape::General(s) => s.gap_change().iter().map(|z| z.norm() * mode.amplitude()).collect(),
    }
}

/// The highest frequency (Hz) whose largest cavity Ω stays within
/// [`OMEGA_MAX`]: Ω_k = ω ρ_k V_k/(γ ṁ) is linear in ω (Eq. 14).
pub fn frequency_limit(seal: &Labyrinth) -> f64 {
    let per_hz = seal.omegas(2.0 * std::f64::consts::PI).into_iter().fold(0.0, f64::max);
    OMEGA_MAX / per_hz
}

/// Checks every mode of the case `source` and its seal (with its swirl);
/// returns the warnings.
///
/// # Errors
/// A gap that closes within a mode's amplitude, naming the fin and the mode;
/// a frequency whose Ω exceeds [`OMEGA_MAX`], naming the mode and the largest
/// frequency the seal allows.
pub fn check<'a>(
    seal: &Labyrinth,
    modes: impl IntoIterator<Item = &'a Mode>,
    source: &str,
) -> Result<Vec<String>, UserError> {
    use rayon::prelude::*;
    let scan = Scan {
        seal,
        source,
        gaps: seal.gaps(),
        positions: seal.fin_positions(),
        a_c: seal.a_c(),
        h_min: seal.h_primes().iter().copied().fold(f64::INFINITY, f64::min),
        radii: seal.cavity_radii(),
    };
    let modes: Vec<&Mode> = modes.into_iter().collect();
    // A case of many modes (an FE model's, a fine ND list) is checked in
    // chunks on the rayon pool, their findings joined in the modes' order:
    // the same first refusal and the same warnings as one pass.
    let found = if modes.len() < PARALLEL_MODES {
        scan.modes(&modes)?
    } else {
        let per = modes.len().div_ceil(8 * rayon::current_num_threads().max(1));
        let chunks: Vec<Result<Found, UserError>> = modes.par_chunks(per).map(|c| scan.modes(c)).collect();
        let mut all = Found::default();
        for chunk in chunks {
            all.join(chunk?);
        }
        all
    };
    let mut w = geometry_warnings(seal);
    per_kind_warnings(&mut w, &found.large_eps, &found.large_eh);
    deep_cells_warnings(seal, &mut w, &found.deep);
    swirl_warnings(seal, &mut w);
    Ok(w)
}

/// From this many modes on, [`check`] checks them in parallel chunks.
const PARALLEL_MODES: usize = 4096;

/// What [`check`] reads of the seal for every mode.
struct Scan<'a> {
    seal: &'a Labyrinth,
    source: &'a str,
    gaps: &'a [f64],
    positions: Vec<f64>,
    a_c: f64,
    h_min: f64,
    radii: Vec<f64>,
}

/// What the modes' checks found that warns: the modes of a large ε and of
/// a large ẽh′, in the modes' order, and the cells deeper than the
/// wavelength allows (docs/theory.md §15): per cavity, in the order each
/// first warns, the largest k d with the first mode it is reached at.
#[derive(Debug, Default)]
struct Found {
    large_eps: Vec<(i32, f64, f64)>,
    large_eh: Vec<(i32, f64, f64)>,
    deep: Vec<(usize, f64, i32, f64)>,
}

impl Found {
    /// Notes cavity `c`'s k d at a mode (c, k d, ND, Hz).
    fn deeper(&mut self, d: (usize, f64, i32, f64)) {
        match self.deep.iter_mut().find(|x| x.0 == d.0) {
            Some(x) if x.1 < d.1 => *x = d,
            Some(_) => {}
            None => self.deep.push(d),
        }
    }

    /// Appends what the modes after these found: the same as one pass.
    fn join(&mut self, later: Found) {
        self.large_eps.extend(later.large_eps);
        self.large_eh.extend(later.large_eh);
        for d in later.deep {
            self.deeper(d);
        }
    }
}

impl Scan<'_> {
    /// Checks `modes` in order: what they found, or the first refusal.
    fn modes(&self, modes: &[&Mode]) -> Result<Found, UserError> {
        let Scan { seal, source, a_c, .. } = *self;
        let radii = &self.radii;
        let cells = seal.geometry().honeycomb();
        let mut found = Found::default();
        // The mode checked just before (it passed) and its ε: a mode of the
        // same frequency passes the frequency's check, and one of the same
        // shape and amplitude the gaps' and areas' with the same ε, as an
        // ND list of one frequency and one torsion centre is.
        let mut before: Option<(&Mode, f64)> = None;
        for &m in modes {
            // Every refusal below names the mode the same way.
            // `about` is the check that refuses it (a sample is counted by it).
            let refuse = |about: &str, why: String| {
                UserError::new(format!(
                    "{source}: mode ND {} at {} Hz: {about}{why}",
                    m.nodal_diameter(),
                    show(m.frequency())
                ))
                .about(format!("mode: {about}"))
            };
            let same_frequency = before.is_some_and(|(b, _)| b.frequency().to_bits() == m.frequency().to_bits());
            let omega_max = if same_frequency { 0.0 } else { seal.omegas(m.omega()).into_iter().fold(0.0, f64::max) };
            if omega_max.is_nan() || omega_max > OMEGA_MAX {
                return Err(refuse(
                    "frequency out of range",
                    format!(
                        ": it gives Omega = {} (discharge time x omega), above {} where fewer than six digits of W survive; this seal allows frequencies up to {} Hz",
                        five_digits(omega_max),
                        show(OMEGA_MAX),
                        five_digits(frequency_limit(seal))
                    ),
                ));
            }
            if m.amplitude() < AMPLITUDE_MIN {
                return Err(refuse(
                    "amplitude",
                    format!(
                        " = {} is out of range: must be >= {AMPLITUDE_MIN:e} (W grows as the amplitude squared and would underflow to 0 J; the verdict and the damping ratio do not depend on the amplitude)",
                        show(m.amplitude())
                    ),
                ));
            }
            // St (Eq. 15) must leave σ² = 1/St² representable.
            if let Some(st) = seal.strouhal(m)
                && (st.is_nan() || st.abs() < ST_MIN)
            {
                return Err(refuse(
                    "St",
                    format!(
                        " = omega R/(ND a_c) = {} is below {ST_MIN:e}: check [geometry] {} = {} m (and the frequency)",
                        five_digits(st.abs()),
                        if seal.is_stepped() { "tip_radii, whose mean" } else { "radius" },
                        show(seal.radius())
                    ),
                ));
            }
            if let Some(cells) = cells {
                let nd = m.nodal_diameter();
                let Some(speeds) = cells.land_speed().or((nd == 0).then_some(&[][..])) else {
                    return Err(refuse(
                    "over honeycomb cells at ND != 0 the land's speed relative to the vibrating part",
                    " is needed, and [swirl] does not give it (a given swirl, or fins_on = \"interlocking\"): give [honeycomb] land_speed (m/s; 0 when the land is part of the vibrating part), or [swirl] rotor_speed with fins_on and vibrating (docs/theory.md §15)".into(),
                ));
                };
                for (c, &d) in cells.depths().iter().enumerate() {
                    let u = speeds.get(c).copied().unwrap_or(0.0);
                    let kd = (m.omega() - f64::from(nd) * u / radii[c]).abs() * d / a_c;
                    if kd > crate::honeycomb::CELL_WAVE_WARN {
                        found.deeper((c, kd, nd, m.frequency()));
                    }
                }
            }
            let eps = match before {
                Some((b, eps)) if b.same_shape(m) && b.amplitude().to_bits() == m.amplitude().to_bits() => eps,
                _ => self.shape_eps(m, &refuse)?,
            };
            if eps > EPSILON_WARN {
                found.large_eps.push((m.nodal_diameter(), m.frequency(), eps));
            }
            if m.torsion_centre().is_some()
                && let Some(eh) = seal.groups(m).and_then(|g| g.eh).filter(|e| e.abs() > EH_WARN)
            {
                found.large_eh.push((m.nodal_diameter(), m.frequency(), eh.abs()));
            }
            before = Some((m, eps));
        }
        Ok(found)
    }

    /// The gaps' and the cavities' check of mode `m` (`refuse` names it):
    /// no fin closes and no cavity collapses within the amplitude; returns
    /// ε = F_a Δθ/h′ (its largest over the cavities).
    fn shape_eps(&self, m: &Mode, refuse: &impl Fn(&str, String) -> UserError) -> Result<f64, UserError> {
        let Scan { seal, gaps, h_min, .. } = *self;
        let swing = gap_swing(m, &self.positions);
        for (j, (&d, &gap)) in swing.iter().zip(gaps).enumerate() {
            if d >= gap {
                return Err(refuse(
                    &format!("fin {} closes within the amplitude", j + 1),
                    format!(" (gap change {} m >= gap {} m): reduce the amplitude", five_digits(d), five_digits(gap)),
                ));
            }
        }
        if let Shape::General(s) = m.shape() {
            for (k, dz) in s.area_change().iter().enumerate().take(seal.cavities()) {
                let (d, area) = (dz.norm() * m.amplitude(), seal.geometry().cavity_area(k));
                if d >= area {
                    return Err(refuse(
                        &format!("cavity {} collapses within the amplitude", k + 1),
                        format!(
                            " (area change {} m^2/m >= cavity area L s = {} m^2/m): reduce the amplitude or check area_change",
                            five_digits(d),
                            five_digits(area)
                        ),
                    ));
                }
            }
        }
        Ok(swing.windows(2).zip(gaps.windows(2)).map(|(d, g)| d[0] / g[0] + d[1] / g[1]).fold(0.0, f64::max) / h_min)
    }
}

/// The cells deeper than the wavelength allows (docs/theory.md §15): per
/// cavity in `deep` its largest k d, with the ND and frequency (Hz) it is
/// reached at.
fn deep_cells_warnings(seal: &Labyrinth, w: &mut Vec<String>, deep: &[(usize, f64, i32, f64)]) {
    for &(c, kd, nd, f) in deep {
        w.push(format!(
            "cavity {}: honeycomb cells {} m deep are not short against the wavelength (k d = {} > {} at ND {nd}, {} Hz): the lumped capacitance of docs/theory.md §15 is off by about (k d)^2/3",
            c + 1,
            five_digits(seal.geometry().honeycomb().map_or(0.0, |h| h.depths()[c])),
            five_digits(kd),
            crate::honeycomb::CELL_WAVE_WARN,
            show(f)
        ));
    }
}

/// The warnings of the seal itself: the steady state's accuracy, a gap
/// wider than its cavity, a step taller than it, the cavities' aspect.
fn geometry_warnings(seal: &Labyrinth) -> Vec<String> {
    let (gaps, heights, pitch) = (seal.gaps(), seal.heights(), seal.pitch());
    let mut w = Vec::new();
    let state = seal.state();
    let accuracy = state.accuracy();
    if accuracy > STEADY_ACCURACY_WARN {
        w.push(format!(
            "pressure ratio {} over {} fins: the steady state is held only to about {} relative near pi_T = 1 (docs/theory.md §8), and W and the damping to no more digits than that",
            show(state.pi_t),
            state.fins(),
            five_digits(accuracy)
        ));
    }
    for (j, (&gap, &s)) in gaps.iter().zip(heights.iter().chain(heights.last())).enumerate() {
        if gap > s {
            w.push(format!(
                "fin {}: the gap {} m is larger than the cavity height {} m: the fin no longer throttles the flow (docs/theory.md §12)",
                j + 1,
                five_digits(gap),
                five_digits(s)
            ));
        }
    }
    // A step taller than the cavity: the cavity is no longer the s × L
    // box the model lumps (docs/theory.md §14).
    let radii = seal.tip_radii();
    for (k, &s) in heights.iter().enumerate() {
        let step = (radii[k + 1] - radii[k]).abs();
        if step > s {
            w.push(format!(
                "cavity {}: the tip radius steps by {} m, more than the cavity height {} m: the cavity is no longer the s x L section the model lumps (docs/theory.md §14)",
                k + 1,
                five_digits(step),
                five_digits(s)
            ));
        }
    }
    for (k, &s) in heights.iter().enumerate() {
        let ar = pitch / s;
        if !(ASPECT_RANGE.0..=ASPECT_RANGE.1).contains(&ar) {
            w.push(format!(
                "cavity {}: aspect ratio L/s = {} is outside {}..{} (the paper's seals have L/s ~ 1.6; the lumped cavity is less reliable)",
                k + 1,
                five_digits(ar),
                ASPECT_RANGE.0,
                ASPECT_RANGE.1
            ));
        }
    }
    w
}

/// One warning per kind of the modes' ε and ẽh′, naming the modes,
/// rather than one per mode.
fn per_kind_warnings(w: &mut Vec<String>, large_eps: &[(i32, f64, f64)], large_eh: &[(i32, f64, f64)]) {
    let modes = |v: &[(i32, f64, f64)]| -> String {
        let shown: Vec<String> = v.iter().take(6).map(|(nd, f, _)| format!("ND {nd} at {} Hz", show(*f))).collect();
        let more = if v.len() > 6 { format!(" and {} more", v.len() - 6) } else { String::new() };
        format!("{}{more}", shown.join(", "))
    };
    if !large_eps.is_empty() {
        let worst = large_eps.iter().fold(0.0f64, |a, x| a.max(x.2));
        w.push(format!(
            "epsilon = F_a dq/h' up to {worst:.3} exceeds {EPSILON_WARN} ({}): the linear model's W ~ amplitude^2 no longer holds",
            modes(large_eps)
        ));
    }
    if !large_eh.is_empty() {
        let worst = large_eh.iter().fold(0.0f64, |a, x| a.max(x.2));
        w.push(format!(
            "|e h'| up to {worst:.3e} exceeds {} ({}): the torsion centre nearly zeroes the gap forcing F_a",
            show(EH_WARN),
            modes(large_eh)
        ));
    }
}

/// The cavities' swirl against the low-Mach model (docs/theory.md §9).
fn swirl_warnings(seal: &Labyrinth, w: &mut Vec<String>) {
    let a_c = seal.a_c();
    for (k, &u) in seal.swirl().iter().enumerate() {
        if u.abs() > SWIRL_WARN_MACH * a_c {
            w.push(format!(
                "cavity {}: swirl {} m/s exceeds {SWIRL_WARN_MACH} a_c = {} m/s: outside the low-Mach model",
                k + 1,
                five_digits(u),
                five_digits(SWIRL_WARN_MACH * a_c)
            ));
        }
    }
    for (k, pair) in seal.swirl().windows(2).enumerate() {
        let step = (pair[1] - pair[0]).abs() / a_c;
        if step > SWIRL_STEP_WARN_MACH {
            w.push(format!(
                "cavities {} and {}: swirl step {} a_c exceeds {SWIRL_STEP_WARN_MACH}: terms of that order are left out (docs/theory.md §9)",
                k + 1,
                k + 2,
                five_digits(step)
            ));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{Found, five_digits};

    /// The findings of chunks joined in order are those of one pass: the
    /// deep cells' order of first warning, each cavity's largest k d at the
    /// first mode that reaches it (ties keep the earlier), the modes' order.
    #[test]
    fn chunks_joined_in_order_find_what_one_pass_finds() {
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        // (cavity, k d, ND, Hz): five cavities, k d on a coarse grid so
        // that maxima tie.
        let deep: Vec<(usize, f64, i32, f64)> =
            (0..400).map(|i| ((next() % 5) as usize, (next() % 7) as f64, i, 100.0 + i as f64)).collect();
        let eps: Vec<(i32, f64, f64)> = (0..400).map(|i| (i, 1.0, (next() % 9) as f64)).collect();
        let mut one = Found::default();
        for (d, e) in deep.iter().zip(&eps) {
            one.deeper(*d);
            one.large_eps.push(*e);
        }
        for cuts in [vec![0, 400], vec![0, 1, 400], vec![0, 133, 134, 290, 400], vec![0, 100, 200, 300, 400]] {
            let mut all = Found::default();
            for w in cuts.windows(2) {
                let mut chunk = Found::default();
                for i in w[0]..w[1] {
                    chunk.deeper(deep[i]);
                    chunk.large_eps.push(eps[i]);
                }
                all.join(chunk);
            }
            assert_eq!(all.deep, one.deep, "{cuts:?}");
            assert_eq!(all.large_eps, one.large_eps, "{cuts:?}");
        }
        // Each cavity warns once, at its largest k d, first reached.
        for (c, kd, nd, _) in &one.deep {
            let best = deep.iter().filter(|d| d.0 == *c).fold(0.0f64, |m, d| m.max(d.1));
            let first = deep.iter().find(|d| d.0 == *c && d.1 == best).unwrap();
            assert_eq!((*kd, *nd), (best, first.2));
        }
    }

    /// Derived numbers read as an engineer writes them: five significant
    /// digits, plain where that is short, trailing zeros dropped.
    #[test]
    fn derived_numbers_have_five_significant_digits() {
        let cases = [
            (104.16568532871081, "104.17"),
            (0.3, "0.3"),
            (2450.0, "2450"),
            (24123.4, "24123"),
            (-0.0123456, "-0.012346"),
            (9.999_996, "10"),
            (8.5e-5, "8.5000e-5"),
            (1.5e7, "1.5000e7"),
            (0.0, "0"),
            (f64::INFINITY, "inf"),
        ];
        for (x, want) in cases {
            assert_eq!(five_digits(x), want, "{x}");
        }
        assert_eq!(five_digits(f64::NAN), "not-a-number");
    }
}
