//! The N-fin steady state (docs/theory.md §8): the same mass flow through every
//! fin, each cavity's total pressure equal to its static pressure, T0
//! throughout; any fin may choke.

use crate::error::FlowError;
use crate::orifice::Orifice;
use crate::param::check;
use crate::roots::brent;
use crate::steady::{Gas, OperatingPoint, STEADY_RTOL, SteadySeal, representable};
use serde::Serialize;

/// The N-fin steady state, non-dimensional in the sense that every pressure
/// is relative to the supply total pressure P0 (p_0 = 1).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MultiFinState {
    /// Seal total pressure ratio π_T = P0/p_e.
    pub pi_t: f64,
    /// Cavity pressures p_k/P0, k = 1..N−1 (N − 1 values, decreasing).
    pub cavity_pressures: Vec<f64>,
    /// Each fin's pressure ratio p_{j−1}/p_j, j = 1..N (p_0 = P0, p_N = p_e).
    pub fin_ratios: Vec<f64>,
    /// Each fin's log-slope g(p_{j−1}/p_j) (0 when choked), j = 1..N.
    pub g: Vec<f64>,
    /// Whether each fin is choked, j = 1..N.
    pub choked: Vec<bool>,
    /// The non-dimensional leakage ṁ √(R_g T0)/(P0 · 1 m), i.e. the mass flow
    /// per unit circumferential length for gaps in metres, divided by P0/√(R_g T0).
    pub m_dot_scaled: f64,
    /// The effective gaps H_j the state was solved for, j = 1..N (m, or the
    /// common unit they were given in).
    pub gaps: Vec<f64>,
}

impl MultiFinState {
    /// Number of fins N.
    pub fn fins(&self) -> usize {
        self.fin_ratios.len()
    }

    /// h′ of cavity k (1-based, 1..N−1): g_k + 1 + g_{k+1}, the diagonal of
    /// the mass equation (for N = 2 this is the two-fin h′); `None` for a k
    /// outside 1..N−1.
    ///
    /// # Examples
    /// ```
    /// let o = seal_flow::Orifice::new(1.4).unwrap();
    /// let s = seal_flow::multi_fin(&o, 3.0, &[1.0, 1.0, 1.0]).unwrap();
    /// assert!(s.h_prime(1).unwrap() > 1.0 && s.h_prime(2).is_some());
    /// assert_eq!((s.h_prime(0), s.h_prime(3)), (None, None));
    /// ```
    pub fn h_prime(&self, k: usize) -> Option<f64> {
        let before = self.g.get(k.checked_sub(1)?)?;
        let after = self.g.get(k)?;
        Some(before + 1.0 + after)
    }

    /// h′ of every cavity, k = 1..N−1.
    pub fn h_primes(&self) -> Vec<f64> {
        self.g.windows(2).map(|w| w[0] + 1.0 + w[1]).collect()
    }

    /// The largest relative mismatch of the fin mass flows through the gaps
    /// the state was solved for.
    pub fn mass_balance_residual(&self, orifice: &Orifice) -> f64 {
        let ups = std::iter::once(&1.0).chain(&self.cavity_pressures);
        let mut worst = 0.0f64;
        for ((&h, &ratio), &p_up) in self.gaps.iter().zip(&self.fin_ratios).zip(ups) {
            let m = h * p_up * orifice.f_raw(ratio);
            worst = worst.max((m - self.m_dot_scaled).abs() / self.m_dot_scaled);
        }
        worst
    }

    /// The relative accuracy to which double precision holds this state,
    /// whatever the method (docs/theory.md §8): the march holds ln p_0 to
    /// about N ε, which S_0 = d ln p_0/d ln ṁ (from the fins' log-slopes)
    /// turns into 8Nε/S_0 on the leakage, and each fin's flow h p f(π),
    /// with f ∝ √ln π near π = 1, is held to 8Nε/ln π_min. Below 1e-13 for a
    /// seal with a real pressure drop; it grows without bound as π_T → 1
    /// (S_0 and ln π_min → 0), where W and ζ carry no more digits than it.
    ///
    /// # Examples
    /// ```
    /// let o = seal_flow::Orifice::new(1.4).unwrap();
    /// assert!(seal_flow::multi_fin(&o, 2.0, &[1.0; 4]).unwrap().accuracy() < 1e-13);
    /// // A thousand fins sharing a pressure ratio of 1 + 1e-9.
    /// assert!(seal_flow::multi_fin(&o, 1.0 + 1e-9, &[1.0; 1000]).unwrap().accuracy() > 1e-6);
    /// ```
    pub fn accuracy(&self) -> f64 {
        let ln_min = self.fin_ratios.iter().map(|r| r.ln()).fold(f64::INFINITY, f64::min);
        self.leakage_accuracy().max(8.0 * self.fins() as f64 * f64::EPSILON / ln_min)
    }

    /// The part of [`MultiFinState::accuracy`] on the leakage alone:
    /// 8Nε/S_0, with S_0 = d ln p_0/d ln ṁ marched from the exit
    /// (s_N = 0, s_{j−1} = (1 + g_j s_j)/(1 + g_j)).
    pub fn leakage_accuracy(&self) -> f64 {
        let s0 = self.g.iter().rev().fold(0.0, |s, &g| (1.0 + g * s) / (1.0 + g));
        8.0 * self.fins() as f64 * f64::EPSILON / s0
    }
}

/// The upstream pressure of a fin of gap `h` passing scaled flow `m` into
/// downstream pressure `p_dn`: the unique p_up > p_dn with h p_up f(p_up/p_dn) = m.
fn upstream_pressure(orifice: &Orifice, h: f64, m: f64, p_dn: f64) -> Result<f64, FlowError> {
    let choked = m / (h * orifice.f_e());
    if choked >= orifice.pi_star() * p_dn {
        return Ok(choked);
    }
    // h p f(p/p_dn) increases from 0 at p = p_dn to h p_dn π* f_e ≥ m at p = π* p_dn.
    Ok(brent(|p| h * p * orifice.f_raw(p / p_dn) - m, p_dn, orifice.pi_star() * p_dn, STEADY_RTOL)?)
}

/// Marches upstream from p_N = 1/π_T for flow `m`: returns p_0 and fills `p`
/// with p_1..p_{N−1}.
fn march(orifice: &Orifice, gaps: &[f64], m: f64, pe: f64, p: &mut [f64]) -> Result<f64, FlowError> {
    let mut p_dn = pe;
    for j in (0..gaps.len()).rev() {
        let p_up = upstream_pressure(orifice, gaps[j], m, p_dn)?;
        if j > 0 {
            p[j - 1] = p_up;
        }
        p_dn = p_up;
    }
    Ok(p_dn)
}

/// The upstream pressure of a fin by Newton's method on τ = ln(p_up/p_dn),
/// with d ln p_up/d ln m: (p_up, s_up) for the fin of gap `h` passing
/// scaled flow `m` into `p_dn`, whose own d ln p_dn/d ln m is `s_dn`.
/// `tau` holds the last τ of this fin (a warm start) and receives the new
/// one. `None` where the iteration does not settle (the caller then takes
/// Brent's method).
///
/// Unchoked, τ solves ψ(τ) = τ + ln f = ln(m/(h p_dn)) with
/// ψ′ = 1 + g (g the fin's log-slope, `Orifice::g_raw`); ψ is increasing
/// with ψ → −∞ as τ → 0, so the root is bracketed by (0, ln π*) and a
/// Newton step that leaves the bracket is replaced by bisection. From
/// h p_up f(π) = m: d ln m = (1 + g) d ln p_up − g d ln p_dn, so
/// s_up = (1 + g s_dn)/(1 + g) (s_up = 1 when choked, g = 0).
#[inline]
fn upstream_newton(orifice: &Orifice, h: f64, m: f64, p_dn: f64, s_dn: f64, tau: &mut f64) -> Option<(f64, f64)> {
    let choked = m / (h * orifice.f_e());
    if choked >= orifice.pi_star() * p_dn {
        *tau = orifice.ln_pi_star;
        return Some((choked, 1.0));
    }
    let target = (m / (h * p_dn)).ln();
    let (mut lo, mut hi) = (0.0, orifice.ln_pi_star);
    let mut t = if *tau > lo && *tau < hi { *tau } else { 0.5 * hi };
    for _ in 0..100 {
        let (psi, g) = orifice.psi_and_g(t);
        let r = psi - target;
        if !(r.is_finite() && g.is_finite()) {
            return None;
        }
        if r < 0.0 {
            lo = t;
        } else {
            hi = t;
        }
        let newton = t - r / (1.0 + g);
        let inside = newton > lo && newton < hi;
        let next = if inside { newton } else { 0.5 * (lo + hi) };
        // A Newton step below 1e-8 of τ leaves an error of order (1e-8)²
        // (quadratic convergence, |ψ″/2ψ′| τ ≤ 1/2 here): take it as the root.
        let done = (inside && (next - t).abs() <= 1e-8 * t)
            || (next - t).abs() <= 2.0 * f64::EPSILON * t
            || hi - lo <= 2.0 * f64::EPSILON * hi;
        t = next;
        if done {
            *tau = t;
            let g = orifice.g_ln(t);
            return Some((p_dn * t.exp(), (1.0 + g * s_dn) / (1.0 + g)));
        }
    }
    None
}

/// The scaled flow by Newton's method on ln m (docs/theory.md §8): each
/// march upstream from p_e gives ln p_0 and its slope d ln p_0/d ln m, and
/// the flow is moved until p_0 = 1 (P0), inside the bracket (0, `m_hi`)
/// that Brent's method would take, bisecting where a step leaves it.
/// `None` where it does not settle; otherwise `p` holds p_1..p_{N−1} at
/// the flow returned.
fn flow_newton(orifice: &Orifice, gaps: &[f64], pe: f64, m_hi: f64, p: &mut [f64]) -> Option<f64> {
    let n = gaps.len();
    // A first guess of every fin's τ, an equal share of ln π_T, and the
    // flow the last fin passes at it (exact for equal gaps in the
    // incompressible limit).
    let tau0 = (-pe.ln() / n as f64).min(orifice.ln_pi_star);
    let mut tau = vec![tau0; n];
    let (mut lo, mut hi) = (0.0, m_hi);
    let guess = gaps[n - 1] * pe * tau0.exp() * orifice.f_ln(tau0);
    let mut m = if guess > 0.0 && guess < m_hi { guess } else { 0.5 * m_hi };
    // One march upstream from p_e at flow m: p_0 and d ln p_0/d ln m, with
    // p_1..p_{N−1} in `p`.
    let mut march = |m: f64, p: &mut [f64]| -> Option<(f64, f64)> {
        let (mut p_dn, mut s) = (pe, 0.0);
        for j in (0..n).rev() {
            let (p_up, s_up) = upstream_newton(orifice, gaps[j], m, p_dn, s, &mut tau[j])?;
            if j > 0 {
                p[j - 1] = p_up;
            }
            (p_dn, s) = (p_up, s_up);
        }
        Some((p_dn, s))
    };
    for _ in 0..100 {
        let (p0, s) = march(m, p)?;
        let r = p0.ln();
        if !r.is_finite() || s.is_nan() || s <= 0.0 {
            return None;
        }
        if r < 0.0 {
            lo = m;
        } else {
            hi = m;
        }
        if r == 0.0 {
            return Some(m);
        }
        let step = -r / s;
        let newton = m * step.exp();
        let inside = newton > lo && newton < hi;
        let next = if inside { newton } else { 0.5 * (lo + hi) };
        // As for each fin: a Newton step below 1e-8 in ln m is the root to
        // rounding; the pressures are marched once more at it.
        if (inside && step.abs() <= 1e-8) || (next - m).abs() <= 2.0 * f64::EPSILON * m {
            march(next, p)?;
            return Some(next);
        }
        m = next;
    }
    None
}

/// Solves the N-fin steady state for π_T = P0/p_e and effective gaps
/// `gaps` = [H_1, …, H_N] (m, or any common unit: only their ratios set the
/// pressures). Shooting on the mass flow: for a trial ṁ the pressures are
/// marched upstream from p_e (each fin's upstream pressure is unique, choked
/// or not), and ṁ is found so that the march ends at P0: by Newton's method
/// on ln ṁ with the march's own slope d ln p_0/d ln ṁ (each fin by Newton's
/// method on ln π, warm-started), safeguarded by the bracket, and by Brent's
/// method where that does not settle.
///
/// # Errors
/// [`FlowError::Param`] naming `pi_t` (finite, > 1), `gaps` (at least 2
/// fins, each finite and > 0).
///
/// # Examples
/// ```
/// // docs/theory.md §8: P0 = 3e5 Pa, p_e = 1e5 Pa, four equal gaps.
/// let o = seal_flow::Orifice::new(1.4).unwrap();
/// let s = seal_flow::multi_fin(&o, 3.0, &[1.0, 1.0, 1.0, 1.0]).unwrap();
/// assert!((s.cavity_pressures[0] * 3e5 - 268910.1).abs() < 0.1);
/// assert!(!s.choked[3]);
/// ```
pub fn multi_fin(orifice: &Orifice, pi_t: f64, gaps: &[f64]) -> Result<MultiFinState, FlowError> {
    let pi_t = check::greater_than("pi_t", pi_t, 1.0, "finite and > 1 (forward flow)")?;
    if gaps.len() < 2 {
        return Err(
            crate::ParamError { name: "gaps", value: gaps.len() as f64, range: "a list of at least 2 fins" }.into()
        );
    }
    for &h in gaps {
        check::positive("gaps", h)?;
    }
    let (lo, hi) = gaps.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &h| (a.min(h), b.max(h)));
    check::area_ratio("gaps (largest/smallest)", hi / lo)?;
    let pe = 1.0 / pi_t;
    let mut p = vec![0.0; gaps.len() - 1];
    // p_0(m) increases from p_e at m = 0; at m = H_1 f_e (P0 = 1) the first
    // fin alone needs p_0 ≥ 1, so the root is bracketed.
    let m_hi = gaps[0] * orifice.f_e();
    // Newton's method on the flow first (a handful of marches, each fin by
    // Newton warm-started from the last march); Brent's method where it
    // does not settle.
    let m = match flow_newton(orifice, gaps, pe, m_hi, &mut p) {
        // The pressures of its last march are in p.
        Some(m) => m,
        None => {
            let mut failure = None;
            let m = brent(
                |m| match march(orifice, gaps, m, pe, &mut p) {
                    Ok(p0) => p0 - 1.0,
                    Err(e) => {
                        failure = Some(e);
                        f64::NAN
                    }
                },
                0.0,
                m_hi,
                STEADY_RTOL,
            );
            if let Some(e) = failure {
                return Err(e);
            }
            let m = m?;
            march(orifice, gaps, m, pe, &mut p)?;
            m
        }
    };
    let mut fin_ratios = Vec::with_capacity(gaps.len());
    let mut up = 1.0;
    for k in 0..gaps.len() {
        let dn = if k < p.len() { p[k] } else { pe };
        fin_ratios.push(up / dn);
        up = dn;
    }
    let g: Vec<f64> = fin_ratios.iter().map(|&r| orifice.g_raw(r)).collect();
    if g.iter().any(|x| !x.is_finite()) {
        return Err(crate::roots::RootError::NotFinite { x: m }.into());
    }
    let choked = fin_ratios.iter().map(|&r| orifice.is_choked(r)).collect();
    Ok(MultiFinState { pi_t, cavity_pressures: p, fin_ratios, g, choked, m_dot_scaled: m, gaps: gaps.to_vec() })
}

/// The dimensional steady state of a labyrinth of N ≥ 2 fins
/// (docs/theory.md §1, §8, §14): the per-cavity pressures, densities and
/// h′, the speed of sound and the leakage, from P0, T0, p_e and the fins'
/// gaps. One type for every fin count: [`SteadyLabyrinth::solve`] marches
/// N fins ([`multi_fin`]); [`SteadyLabyrinth::from_two_fin`] takes the
/// two-fin closed form ([`crate::steady_seal`]) as it is, so a two-fin seal
/// keeps the paper's numbers to the last bit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SteadyLabyrinth {
    /// The non-dimensional state: pressures relative to P0, each fin's
    /// ratio, log-slope g and choking.
    pub state: MultiFinState,
    /// h′ of every cavity, k = 1..N−1 (Eq. 17: g_k + 1 + g_{k+1}).
    pub h_primes: Vec<f64>,
    /// Cavity pressures p_k, Pa.
    pub cavity_pressures: Vec<f64>,
    /// Cavity densities ρ_k = p_k/(R_g T0), kg/m³.
    pub cavity_densities: Vec<f64>,
    /// Speed of sound √(γ R_g T0), the same in every cavity, m/s.
    pub a_c: f64,
    /// Leakage per unit circumferential length at the reference radius, kg/(s·m).
    pub m_dot_per_length: f64,
    /// Total leakage 2πR ṁ′, kg/s.
    pub m_dot: f64,
}

impl SteadyLabyrinth {
    /// Solves the steady state of fins with gaps `gaps` (m; H_j R_j/R for a
    /// stepped seal, so that one total flow passes every fin's 2πR_j H_j,
    /// docs/theory.md §14) at reference radius `radius` (m).
    ///
    /// # Errors
    /// The errors of [`multi_fin`]; [`FlowError::Param`] naming `radius`
    /// when it is not finite and > 0; [`FlowError::Overflow`] naming the
    /// first derived quantity that is not representable.
    ///
    /// # Examples
    /// ```
    /// use seal_flow::{Gas, OperatingPoint, SteadyLabyrinth};
    /// // docs/theory.md §8: four equal gaps, P0 = 3e5 Pa, p_e = 1e5 Pa.
    /// let (gas, op) = (Gas::new(1.4, 287.05).unwrap(), OperatingPoint::new(3e5, 300.0, 1e5).unwrap());
    /// let s = SteadyLabyrinth::solve(&gas, &op, &[1e-4; 4], 0.1).unwrap();
    /// assert!((s.cavity_pressures[0] - 268910.1).abs() < 0.1);
    /// assert_eq!(s.h_primes.len(), 3);
    /// ```
    pub fn solve(gas: &Gas, op: &OperatingPoint, gaps: &[f64], radius: f64) -> Result<Self, FlowError> {
        let radius = check::positive("radius", radius)?;
        let state = multi_fin(gas.orifice(), op.pi_t(), gaps)?;
        let rt0 = gas.r_gas() * op.t0;
        let cavity_pressures: Vec<f64> = state.cavity_pressures.iter().map(|p| p * op.p0).collect();
        let cavity_densities: Vec<f64> = cavity_pressures.iter().map(|p| p / rt0).collect();
        let m_dot_per_length = state.m_dot_scaled * op.p0 / rt0.sqrt();
        let m_dot = 2.0 * std::f64::consts::PI * radius * m_dot_per_length;
        let a_c = gas.sound_speed(op.t0);
        // The first cavity pressure or density that is not finite and positive, if any.
        let worst = |v: &[f64]| v.iter().copied().find(|x| !(x.is_finite() && *x > 0.0)).unwrap_or(1.0);
        representable(&[
            ("p_c", worst(&cavity_pressures), "Pa"),
            ("rho_c", worst(&cavity_densities), "kg/m^3"),
            ("a_c", a_c, "m/s"),
            ("m_dot_per_length", m_dot_per_length, "kg/(s m)"),
            ("m_dot", m_dot, "kg/s"),
        ])?;
        let h_primes = state.h_primes();
        Ok(Self { state, h_primes, cavity_pressures, cavity_densities, a_c, m_dot_per_length, m_dot })
    }

    /// The two-fin closed form `s` ([`crate::steady_seal`] of gaps `gaps`
    /// for `gas` at `op`) in the labyrinth's terms, every number as that solve gave
    /// it (h′, p_c, ρ_c, a_c and the leakage are copied, not recomputed).
    ///
    /// # Examples
    /// ```
    /// use seal_flow::{Gas, OperatingPoint, SteadyLabyrinth, steady_seal};
    /// let (gas, op) = (Gas::new(1.4, 287.0).unwrap(), OperatingPoint::new(2e5, 300.0, 1e5).unwrap());
    /// let two = steady_seal(&gas, &op, 1e-4, 1e-4, 0.12).unwrap();
    /// let s = SteadyLabyrinth::from_two_fin(&two, &gas, &op, [1e-4, 1e-4]);
    /// assert_eq!((s.h_primes[0], s.cavity_pressures[0]), (two.state.h_prime, two.p_c));
    /// // The N-fin march of the same seal agrees to rounding.
    /// let n = SteadyLabyrinth::solve(&gas, &op, &[1e-4, 1e-4], 0.12).unwrap();
    /// assert!((n.cavity_pressures[0] / s.cavity_pressures[0] - 1.0).abs() < 1e-13);
    /// ```
    pub fn from_two_fin(s: &SteadySeal, gas: &Gas, op: &OperatingPoint, gaps: [f64; 2]) -> Self {
        let t = &s.state;
        let state = MultiFinState {
            pi_t: t.pi_t,
            cavity_pressures: vec![s.p_c / op.p0],
            fin_ratios: vec![t.pi_s, t.pi_c],
            g: vec![t.g_inlet, t.g_exit],
            choked: vec![t.inlet_choked, t.exit_choked],
            // ṁ √(R_g T0)/P0 = H_1 f(π_s) (docs/theory.md §1).
            m_dot_scaled: gaps[0] * gas.orifice().f_raw(t.pi_s),
            gaps: gaps.to_vec(),
        };
        Self {
            state,
            h_primes: vec![t.h_prime],
            cavity_pressures: vec![s.p_c],
            cavity_densities: vec![s.rho_c],
            a_c: s.a_c,
            m_dot_per_length: s.m_dot_per_length,
            m_dot: s.m_dot,
        }
    }

    /// The number of fins N.
    pub fn fins(&self) -> usize {
        self.state.fins()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The flow by Brent's method, the march as it was solved before
    /// Newton's method: the reference the Newton flow is checked against.
    fn brent_flow(orifice: &Orifice, gaps: &[f64], pe: f64) -> f64 {
        let mut p = vec![0.0; gaps.len() - 1];
        brent(|m| march(orifice, gaps, m, pe, &mut p).unwrap() - 1.0, 0.0, gaps[0] * orifice.f_e(), STEADY_RTOL)
            .unwrap()
    }

    #[test]
    fn newton_settles_and_equals_brent_over_the_range() {
        let mut worst = 0.0f64;
        for gamma in [1.4, 1.3, 1.01, 1.67] {
            let o = Orifice::new(gamma).unwrap();
            for pi_t in [1.0 + 1e-9, 1.0 + 1e-4, 1.05, 1.5, 2.0, 3.0, 8.0, 40.0, 500.0] {
                for n in [2usize, 3, 4, 10, 57, 1000] {
                    for spread in [0.0, 0.3, 0.9] {
                        // Unequal gaps, the smallest anywhere (choking moves with it).
                        let gaps: Vec<f64> =
                            (0..n).map(|j| 1e-4 * (1.0 + spread * ((j * 7 % 5) as f64 - 2.0) / 2.0)).collect();
                        let pe = 1.0 / pi_t;
                        let mut p = vec![0.0; n - 1];
                        let m = flow_newton(&o, &gaps, pe, gaps[0] * o.f_e(), &mut p).unwrap_or_else(|| {
                            panic!("no Newton flow: gamma {gamma} pi_t {pi_t} n {n} spread {spread}")
                        });
                        let b = brent_flow(&o, &gaps, pe);
                        let d = (m - b).abs() / b;
                        let st = multi_fin(&o, pi_t, &gaps).unwrap();
                        // The flow's condition number: the march holds ln p_0 to
                        // about N ε, and S_0 = d ln p_0/d ln m turns that into
                        // the flow's (small near π_T = 1, where m ∝ √Δp).
                        let tol = st.leakage_accuracy();
                        assert!(tol <= st.accuracy());
                        worst = worst.max(d / tol);
                        assert!(
                            d <= tol,
                            "gamma {gamma} pi_t {pi_t} n {n} spread {spread}: {m} vs {b} ({d:e}, tol {tol:e})"
                        );
                        // Each fin's flow h p f(π) is held only to N ε/ln π
                        // (f ∝ √ln π for π near 1): the mass balance to that.
                        let res = st.mass_balance_residual(&o);
                        let tol_res = st.accuracy();
                        assert!(
                            res <= tol_res,
                            "pi_t {pi_t} n {n} spread {spread}: mass balance {res:e} ({tol_res:e})"
                        );
                    }
                }
            }
        }
        eprintln!("largest difference from Brent's flow, in units of the tolerance: {worst:e}");
    }
}
