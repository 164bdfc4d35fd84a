//! The cavity equations, written once (docs/theory.md §3, §7–§10): the
//! nonzero coefficients of one cavity's mass, energy (barotropy) and
//! circumferential-momentum rows, for every barotropy and option.
//!
//! Every solve reads this one table: the paper's single-cavity 3×3
//! ([`crate::SystemParams::assemble`], the two-fin fast path and the closed
//! forms' cross-check), the N-fin blocks of the pivoting path and the dense
//! LU, the structured elimination, its residual and the summary solve
//! (`labyrinth.rs`). A new term of the cavity equations is one edit in
//! [`Coeffs::of`].
//!
//! With P⁻, Rh⁻, V⁻ the unknowns of the cavity upstream and P⁺ the pressure
//! of the cavity downstream, the rows are
//!
//! ```text
//! mass:      d00 P + d01 Rh + i d02 V + l00 P⁻ + l01 Rh⁻ + up P⁺ = b0
//! energy:    d10 P + d11 Rh           + l10 P⁻ + l11 Rh⁻          = 0
//! momentum:  σ P   + d22 V   + i t V⁻                             = 0
//! ```
//!
//! with, for Ω the cavity's discharge group, d its Doppler ratio ω_f/ω and
//! γΩ_f = (γΩ) d, ½ the exit-temperature term (0 without it) and x the
//! through-flow exchange (0 or 1):
//! d00 = m − ½ + i c (m = g_k + 1 + g_{k+1}, h′ for the paper's cavity;
//! c = Ω (ω_land/ω)(γ/n) φ the honeycomb cells' storage, docs/theory.md §15,
//! 0 for a smooth land),
//! d01 = ½ + iγΩ_f, d02 = Ωσ, l00 = ½ − (1 + g_k), l01 = −½,
//! (d10, d11) = (1 + iΩ_f, −(1 + iγΩ_f)) (HO), (1, −γ) (CV), (1, −1)
//! (isothermal), (l10, l11) = (−1, 1) for HO (the inflow carries the
//! upstream cavity's temperature perturbation P⁻ − Rh⁻, docs/theory.md §8)
//! and 0 otherwise, d22 = d − i x/(γΩ), t = ρ x/(γΩ) with ρ = R̄_{k−1}/R̄_k
//! (the jet brings the upstream cavity's angular momentum, docs/theory.md
//! §14; ρ = 1 at one radius), up = −g_{k+1} (0 for the last cavity),
//! b0 = F_a − iγΩ_f F_v. The lower block (l··, t) multiplies the upstream
//! cavity's unknowns, which are zero above the first cavity.

use faer::c64;
use serde::Serialize;

/// The barotropic relation that closes the system (row 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, serde::Deserialize)]
pub enum Barotropy {
    /// The cavity's integral energy equation (Eq. 13):
    /// (1 + iΩ) P − (1 + iγΩ) Rh = 0.
    #[serde(rename = "ho")]
    HigherOrder,
    /// Isentropic perturbations (the Corral–Vega model): P − γ Rh = 0.
    #[serde(rename = "cv")]
    Isentropic,
    /// Isothermal perturbations (Ehrich): P − Rh = 0.
    #[serde(rename = "isothermal")]
    Isothermal,
}

impl Barotropy {
    /// Every barotropy.
    pub const ALL: [Barotropy; 3] = [Barotropy::HigherOrder, Barotropy::Isentropic, Barotropy::Isothermal];

    /// The short name used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            Barotropy::HigherOrder => "ho",
            Barotropy::Isentropic => "cv",
            Barotropy::Isothermal => "isothermal",
        }
    }

    /// The barotropy of a closed-form model: HO, CV (isentropic) or
    /// isothermal; `None` for Eq. 29 as printed, which is a formula, not a
    /// barotropy.
    ///
    /// # Examples
    /// ```
    /// use seal_analytic::Model;
    /// use seal_linear::Barotropy;
    /// assert_eq!(Barotropy::of_model(Model::Isentropic), Some(Barotropy::Isentropic));
    /// assert_eq!(Barotropy::of_model(Model::Published), None);
    /// ```
    pub fn of_model(model: seal_analytic::Model) -> Option<Barotropy> {
        match model {
            seal_analytic::Model::HigherOrder => Some(Barotropy::HigherOrder),
            seal_analytic::Model::Isentropic => Some(Barotropy::Isentropic),
            seal_analytic::Model::Isothermal => Some(Barotropy::Isothermal),
            seal_analytic::Model::Published => None,
        }
    }
}

/// Physics options beyond the paper; both off by default, so the default
/// reproduces the paper (docs/theory.md §3, §7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, serde::Deserialize)]
pub struct Options {
    /// The exit flow scales as p_c/√T_c and T̃ = p̃ − ρ̃ perturbs: row 1
    /// becomes [h′ − 1/2, iγΩ + 1/2, iΩσ] (the paper's hypothesis 1 drops it).
    pub exit_temperature: bool,
    /// The inlet jet brings no circumferential momentum while the exit takes
    /// the cavity's: row 3 becomes [σ, 0, 1 − i/(γΩ)] (docs/theory.md §7).
    pub throughflow_momentum: bool,
}

/// Ω = ω ρ V/(γ ṁ) (Eq. 14): the reduced frequency of a cavity of
/// density `rho` (kg/m³) and volume per unit circumferential length `area`
/// (m², s L for a straight seal) at angular frequency `w` (rad/s), with the
/// leakage `m_dot` per unit circumferential length (kg/(s·m)). The one
/// place Ω is formed, for the closed form and the labyrinth rows alike.
#[inline]
pub(crate) fn omega(w: f64, rho: f64, area: f64, gamma: f64, m_dot: f64) -> f64 {
    w * rho * area / (gamma * m_dot)
}

/// |Re z| + |Im z|: within √2 of |z|, without a square root.
#[inline]
pub(crate) fn abs1(z: c64) -> f64 {
    z.re.abs() + z.im.abs()
}

/// One cavity's inputs to its rows.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Cavity {
    /// γ.
    pub gamma: f64,
    /// Ω of the cavity (> 0), in the frame of the vibrating part.
    pub omega: f64,
    /// ω_f/ω (§9); 1 without swirl.
    pub doppler: f64,
    /// σ = ND a_c/(ω R̄), signed.
    pub sigma: f64,
    /// g_k of the fin upstream: the coefficient −(1 + g_k) of P⁻ (read only
    /// where `upstream`).
    pub g_in: f64,
    /// The mass row's P coefficient without the exit-temperature term:
    /// g_k + 1 + g_{k+1}, which is h′ (Eq. 17) for the paper's cavity.
    pub mass: f64,
    /// The coefficient of P⁺: −g_{k+1}, or 0 for the last cavity.
    pub up: f64,
    /// The net gap forcing F_a = ã_k − ã_{k+1} per unit amplitude.
    pub gap_forcing: c64,
    /// The volume forcing F_v per unit amplitude.
    pub volume_forcing: c64,
    /// The honeycomb cells' storage Ω (ω_land/ω)(γ/n) φ: the coefficient of
    /// i P in the mass row (docs/theory.md §15); 0 for a smooth land.
    pub cells: f64,
    /// Whether a cavity lies upstream (its L block is nonzero).
    pub upstream: bool,
    /// R̄_{k−1}/R̄_k: the through-flow's swirl perturbation enters with the
    /// upstream cavity's angular momentum (docs/theory.md §14); exactly 1
    /// at one radius.
    pub inflow: f64,
}

/// One cavity's rows by their nonzeros (see the module documentation).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Coeffs {
    pub d00: c64,
    pub d01: c64,
    pub d02: f64,
    pub d10: c64,
    pub d11: c64,
    pub d22: c64,
    pub l00: f64,
    pub l01: f64,
    pub l10: f64,
    pub l11: f64,
    /// The coefficient of i V⁻ in the momentum row (the exchange's inflow).
    pub t: f64,
    pub up: f64,
    pub sigma: f64,
    pub b0: c64,
}

/// i s z for a real s: a swap and two products, not a complex product.
#[inline(always)]
pub(crate) fn i_times(s: f64, z: c64) -> c64 {
    c64::new(-s * z.im, s * z.re)
}

impl Coeffs {
    /// The rows of `cav` under `barotropy` and `options`, and the ∞-norms
    /// (|z| as |Re z| + |Im z|) of its three rows of A (the L block counted
    /// where a cavity lies upstream).
    #[inline(always)]
    pub(crate) fn of(cav: &Cavity, barotropy: Barotropy, options: Options) -> (Coeffs, [f64; 3]) {
        let g = cav.gamma;
        // Exit temperature (§7): the exit flow's −T̃/2 = −(P − Rh)/2 moves
        // to the left side of the fin's flow balance.
        let half = if options.exit_temperature { 0.5 } else { 0.0 };
        // Through-flow momentum exchange (§7): −(St/(γΩ)) ṽ in the
        // Ω-divided momentum row (Eq. 21), regular at ω_f = 0 (§9).
        let exchange = if options.throughflow_momentum { 1.0 } else { 0.0 };
        let (o, df, sigma) = (cav.omega, cav.doppler, cav.sigma);
        // Ω in the time-derivative terms is the gas frame's Ω_f = Ω ω_f/ω
        // (§9); exactly Ω without swirl (d = 1).
        let gof = g * o * df;
        // Mass (Eq. 18): the lower block l00 = ½ − (1 + g_k), l01 = −½.
        let (l00, l01) = (half - (1.0 + cav.g_in), -half);
        let x = exchange / (g * o);
        // The jet keeps its angular momentum through the fin (§14): the
        // upstream swirl arrives scaled by R̄_{k−1}/R̄_k.
        let t = x * cav.inflow;
        // Honeycomb cells (§15): their storage i Ω (ω_land/ω)(γ/n) φ P.
        let d00 = c64::new(cav.mass - half, cav.cells);
        let d01 = c64::new(half, gof);
        let d02 = o * sigma; // imaginary: the coefficient is i Ω σ
        // Energy (Eq. 13) or its isentropic / isothermal limits.
        // HO (§8): the through-flow brings the upstream cavity's
        // temperature perturbation, −(P⁻ − Rh⁻) on the left.
        let (d10, d11, l10, l11): (c64, c64, f64, f64) = match barotropy {
            Barotropy::HigherOrder => (c64::new(1.0, o * df), c64::new(-1.0, -gof), -1.0, 1.0),
            Barotropy::Isentropic => (c64::new(1.0, 0.0), c64::new(-g, 0.0), 0.0, 0.0),
            Barotropy::Isothermal => (c64::new(1.0, 0.0), c64::new(-1.0, 0.0), 0.0, 0.0),
        };
        // Momentum (Eq. 21) divided by Ω.
        let d22 = c64::new(df, -x);
        let b0 = cav.gap_forcing - i_times(gof, cav.volume_forcing);
        let upstream = if cav.upstream { 1.0 } else { 0.0 };
        let up = cav.up;
        let row_sums = [
            abs1(d00) + abs1(d01) + d02.abs() + upstream * (l00.abs() + l01.abs()) + up.abs(),
            abs1(d10) + abs1(d11) + upstream * (l10.abs() + l11.abs()),
            sigma.abs() + abs1(d22) + upstream * t.abs(),
        ];
        (Coeffs { d00, d01, d02, d10, d11, d22, l00, l01, l10, l11, t, up, sigma, b0 }, row_sums)
    }
}

#[cfg(test)]
mod tests {
    use crate::{Barotropy, Options, SystemParams};
    use faer::c64;

    /// The paper's 3×3 from the table against the rows written out by hand
    /// (docs/theory.md §3, §7, §9) at Ω = 2, σ = 0.5, γ = 1.4, h′ = 2.5,
    /// F_a = 1, F_v = 0.3, ω_f/ω = 0.8 with both options:
    /// γΩ_f = 2.24, Ω_f = 1.6, t = 1/(γΩ) = 1/2.8.
    #[test]
    fn the_paper_cavity_from_the_table_is_the_system_written_out() {
        let both = Options { exit_temperature: true, throughflow_momentum: true };
        let p = SystemParams::from_forcing(2.0, 0.5, 1.0, 0.3, 2.5, 1.4, Barotropy::HigherOrder, both)
            .unwrap()
            .with_doppler(0.8)
            .unwrap();
        let (a, b) = p.assemble();
        let c = c64::new;
        let expected = [
            [c(2.0, 0.0), c(0.5, 2.24), c(0.0, 1.0)],
            [c(1.0, 1.6), c(-1.0, -2.24), c(0.0, 0.0)],
            [c(0.5, 0.0), c(0.0, 0.0), c(0.8, -1.0 / 2.8)],
        ];
        for (r, row) in expected.iter().enumerate() {
            for (k, e) in row.iter().enumerate() {
                assert!((a[r][k] - e).norm() < 1e-15, "A[{r}][{k}] = {} against {e}", a[r][k]);
            }
        }
        let rhs = [c(1.0, -0.672), c(0.0, 0.0), c(0.0, 0.0)];
        for (r, e) in rhs.iter().enumerate() {
            assert!((b[r] - e).norm() < 1e-15, "b[{r}] = {} against {e}", b[r]);
        }
        // Without the options and swirl, the CV row 2 and the paper's rows.
        let p = SystemParams::from_forcing(2.0, 0.5, 1.0, 0.3, 2.5, 1.4, Barotropy::Isentropic, Options::default())
            .unwrap();
        let (a, b) = p.assemble();
        let expected = [
            [c(2.5, 0.0), c(0.0, 2.8), c(0.0, 1.0)],
            [c(1.0, 0.0), c(-1.4, 0.0), c(0.0, 0.0)],
            [c(0.5, 0.0), c(0.0, 0.0), c(1.0, 0.0)],
        ];
        assert_eq!(a, expected);
        assert!((b[0] - c(1.0, -0.84)).norm() < 1e-15);
    }
}
