//! # seal-paper: the paper, reproduced
//!
//! Not part of the product (`publish = false`): this crate holds what
//! reproduces the higher-order seal flutter paper (docs/theory.md,
//! reference \[1\]) rather than what an engineer's case needs:
//!
//! - [`paper_seal`]: the paper's validation seal (its Fig. 10), the default
//!   case of the command line;
//! - [`reference::generate`]: the tables and figures that `cargo xtask
//!   tables` writes into `tables/` and `figures/` (the paper's Figs. 2–5, 8,
//!   9, the Eq. 29 deviation map and the N-fin extension);
//! - [`claims`]: every number the paper and docs/theory.md §6 quote, with the
//!   computed value and a verdict ([`claims_report`] renders them for the
//!   seal-compare snapshot).
//!
//! xtask and seal-compare use it; the product crate `seal-flutter` does not.

pub mod reference;

use seal_analytic as an;
use seal_analytic::Model;
use std::fmt::Write as _;

/// One claim of docs/theory.md §6.
#[derive(Debug, Clone, PartialEq)]
pub struct Claim {
    /// What is claimed.
    pub what: &'static str,
    /// The paper's (or docs/theory.md's) value, as quoted.
    pub quoted: f64,
    /// The computed value.
    pub computed: f64,
    /// The allowed relative difference, from the quoted precision.
    pub rtol: f64,
}

impl Claim {
    /// Whether the computed value matches the quoted one.
    pub fn holds(&self) -> bool {
        (self.computed - self.quoted).abs() <= self.rtol * self.quoted.abs()
    }
}

/// Every numerical claim of docs/theory.md §6 (and the quoted examples of §1, §4, §5).
pub fn claims() -> Vec<Claim> {
    let g = 1.4;
    let air = seal_flow::Orifice::new(g).expect("valid");
    let h2 = seal_flow::two_fin(&air, 2.0, 1.0).expect("valid").h_prime;
    let hmin = seal_flow::two_fin(&air, 3.0, 1.0).expect("valid").h_prime;
    let st = |m, o, e, h| an::st_critical_fixed_omega(m, o, e, h, g).expect("valid").first().copied().unwrap_or(0.0);
    let ho9 = an::st_critical_fixed_omega(Model::HigherOrder, 10.0, -0.9, 2.5, g).expect("valid");
    vec![
        Claim { what: "h'(pi_T = 2), A2/A1 = 1 (theory §1; paper 2.87)", quoted: 2.87191, computed: h2, rtol: 5e-6 },
        Claim { what: "h'_min, choked exit (theory §1; paper ~2.6)", quoted: 2.55295, computed: hmin, rtol: 5e-6 },
        Claim {
            what: "Omega^(100) - 1 vs (g-1)/(g^2 Omega^2)",
            quoted: 0.4 / (1.96 * 1e4),
            computed: an::omega_hat(100.0, g) - 1.0,
            rtol: 1e-4,
        },
        Claim {
            what: "alpha(Omega -> inf), choked: (g-1)/(g h'_min) ~ 0.11",
            quoted: 0.11,
            computed: an::alpha(1e9, hmin, g),
            rtol: 0.02,
        },
        Claim {
            what: "eh'_eff/eh' as Omega -> 0: 1/gamma",
            quoted: 1.0 / g,
            computed: an::Auxiliaries::new(1e-9, 2.5, g).eh_eff_ratio,
            rtol: 1e-9,
        },
        Claim {
            what: "eh'_eff/eh' as Omega -> inf, choked: ~1.1",
            quoted: 1.1,
            computed: an::Auxiliaries::new(1e9, hmin, g).eh_eff_ratio,
            rtol: 0.015,
        },
        Claim {
            what: "ND 0 critical eh', Omega -> 0: -gamma",
            quoted: -1.4,
            computed: an::eh_critical_zero_nd(Model::HigherOrder, 1e-9, 2.5, g).expect("valid"),
            rtol: 1e-9,
        },
        Claim {
            what: "ND 0 critical eh', Omega -> inf, h' = 2.5: -0.897",
            quoted: -0.897,
            computed: an::eh_critical_zero_nd(Model::HigherOrder, 1e9, 2.5, g).expect("valid"),
            rtol: 5e-4,
        },
        Claim {
            what: "ND 0 critical eh', Omega -> inf, h' = 2.553: -0.899",
            quoted: -0.899,
            computed: an::eh_critical_zero_nd(Model::HigherOrder, 1e9, 2.553, g).expect("valid"),
            rtol: 5e-4,
        },
        Claim {
            what: "Fig. 9: St_c at eh' = -0.75, HO: 2.449",
            quoted: 2.449,
            computed: st(Model::HigherOrder, 10.0, -0.75, 2.5),
            rtol: 2e-4,
        },
        Claim {
            what: "Fig. 9: St_c at eh' = -0.75, CV: 2.000",
            quoted: 2.0,
            computed: st(Model::Isentropic, 10.0, -0.75, 2.5),
            rtol: 1e-12,
        },
        Claim {
            what: "Fig. 9: eh' = -0.9, HO critical St count: 0 (stable at all St)",
            quoted: 0.0,
            computed: ho9.len() as f64,
            rtol: 0.0,
        },
        Claim {
            what: "Fig. 9: St_c at eh' = -0.9, CV: 3.16",
            quoted: 3.16,
            computed: st(Model::Isentropic, 10.0, -0.9, 2.5),
            rtol: 2e-3,
        },
        Claim {
            what: "Fig. 10: eh' at r/L = 0.5 (L/s 1.58, H/s 0.02): 0.040",
            quoted: 0.040,
            computed: g * h2 * 0.5 * 0.02,
            rtol: 0.013,
        },
        Claim {
            what: "4: exact p^_c at Omega 0.1, St 1, eh' -0.2, h' 2.5",
            quoted: -0.00764,
            computed: an::p_hat_c_exact(0.1, 1.0, -0.2, 2.5, g),
            rtol: 1e-3,
        },
        Claim {
            what: "4: Eq. 29 printed p^_c at the same point",
            quoted: 0.00798,
            computed: an::p_hat_c_eq29(0.1, 1.0, -0.2, 2.5, g),
            rtol: 1e-3,
        },
        Claim {
            what: "5: implicit St_c roots, eh' -1.2, h' 2.5, k 0.01",
            quoted: 2.0,
            computed: an::st_critical_fixed_k(Model::HigherOrder, 0.01, -1.2, 2.5, g).expect("valid").len() as f64,
            rtol: 0.0,
        },
    ]
}

/// The §6 claims as a text table.
pub fn claims_report() -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "{:<66} {:>13} {:>13}  verdict",
        "claim (docs/theory.md section 6 and quoted examples)", "quoted", "computed"
    );
    for c in claims() {
        let _ = writeln!(
            o,
            "{:<66} {:>+13.5e} {:>+13.5e}  {}",
            c.what,
            c.quoted,
            c.computed,
            if c.holds() { "holds" } else { "FAILS" }
        );
    }
    o
}

/// The paper's validation seal (Fig. 10), as in `examples/paper-fig10.toml`:
/// π_T = 2 (P0 = 2e5 Pa, p_e = 1e5 Pa, T0 = 300 K), R = 0.12 m,
/// L = 7.9 mm, s = 5 mm, H = 0.1 mm, f = 2450 Hz (Ω ≈ 22), r = L/2.
pub mod paper_seal {
    /// Supply total pressure, Pa.
    pub const P0: f64 = 2.0e5;
    /// Supply total temperature, K.
    pub const T0: f64 = 300.0;
    /// Exit static pressure, Pa.
    pub const PE: f64 = 1.0e5;
    /// Seal radius, m.
    pub const RADIUS: f64 = 0.12;
    /// Fin pitch, m.
    pub const PITCH: f64 = 7.9e-3;
    /// Cavity height, m.
    pub const HEIGHT: f64 = 5.0e-3;
    /// Effective gap, m.
    pub const GAP: f64 = 1.0e-4;
    /// Frequency, Hz.
    pub const FREQUENCY: f64 = 2450.0;
    /// Torsion centre, m (+ toward the low-pressure side).
    pub const TORSION_CENTRE: f64 = 3.95e-3;
    /// Rotation amplitude, rad.
    pub const AMPLITUDE: f64 = 1.0e-3;
    /// γ.
    pub const GAMMA: f64 = 1.4;
    /// R_g, J/(kg·K).
    pub const R_GAS: f64 = 287.05;

    /// The paper seal with equal gaps, its steady state solved.
    ///
    /// # Panics
    /// Never: every constant above is in range.
    pub fn seal() -> seal_linear::Labyrinth {
        let gas = seal_flow::Gas::new(GAMMA, R_GAS).expect("valid");
        let op = seal_flow::OperatingPoint::new(P0, T0, PE).expect("valid");
        let geo = seal_linear::MultiGeometry::new(RADIUS, PITCH, vec![HEIGHT], vec![GAP, GAP]).expect("valid");
        seal_linear::Labyrinth::new(gas, op, geo).expect("valid")
    }
}
