//! The 3×3 complex harmonic system in pressure, density and circumferential
//! velocity (docs/theory.md §3): its validated parameters and its assembly
//! from the one table of the cavity equations (`cavity`, with the
//! barotropies and options). The solvers are in `solve`.

use crate::cavity::{Barotropy, Cavity, Coeffs, Options};
use crate::error::LinearError;
use faer::c64;
use seal_flow::param::check;
use serde::Serialize;

/// Validated inputs of the harmonic system, per unit rotation amplitude Δθ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SystemParams {
    /// Ω (Eq. 14), > 0, in the frame of the vibrating part.
    omega: f64,
    /// σ = 1/St = ND a_c/(ωR), signed like ND (0 for ND = 0).
    sigma: f64,
    /// γ, > 1.
    gamma: f64,
    /// h′ (Eq. 17), ≥ 1.
    h_prime: f64,
    /// Gap forcing per radian F_a = (r + L/2)/H1 − (r − L/2)/H2.
    f_a: f64,
    /// Volume forcing per radian F_v = r/s.
    f_v: f64,
    /// Row 2.
    barotropy: Barotropy,
    /// Rows 1 and 3 options.
    options: Options,
    /// The Doppler ratio ω_f/ω = 1 − σ M_s of a cavity swirling at the swirl
    /// Mach number M_s = U/a_c relative to the vibrating part (docs/theory.md
    /// §9); 1 without swirl. Any finite sign: 0 freezes the wave in the gas.
    doppler: f64,
    /// The honeycomb cells' storage ratio (ω_land/ω)(γ/n) φ (docs/theory.md
    /// §15): the mass row's diagonal gains i Ω times it; 0 for a smooth land.
    #[serde(skip_serializing_if = "is_zero")]
    cells: f64,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

/// Read access to the validated fields.
impl SystemParams {
    /// Ω (Eq. 14), > 0, in the frame of the vibrating part.
    #[inline]
    pub fn omega(&self) -> f64 {
        self.omega
    }

    /// σ = 1/St = ND a_c/(ωR), signed like ND (0 for ND = 0).
    #[inline]
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// γ, > 1.
    #[inline]
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// h′ (Eq. 17), ≥ 1.
    #[inline]
    pub fn h_prime(&self) -> f64 {
        self.h_prime
    }

    /// Gap forcing per radian F_a = (r + L/2)/H1 − (r − L/2)/H2.
    #[inline]
    pub fn f_a(&self) -> f64 {
        self.f_a
    }

    /// Volume forcing per radian F_v = r/s.
    #[inline]
    pub fn f_v(&self) -> f64 {
        self.f_v
    }

    /// Row 2.
    #[inline]
    pub fn barotropy(&self) -> Barotropy {
        self.barotropy
    }

    /// Rows 1 and 3 options.
    #[inline]
    pub fn options(&self) -> Options {
        self.options
    }

    /// The Doppler ratio ω_f/ω = 1 − σ M_s of a cavity swirling at the swirl
    /// Mach number M_s = U/a_c relative to the vibrating part (docs/theory.md
    /// §9); 1 without swirl. Any finite sign: 0 freezes the wave in the gas.
    #[inline]
    pub fn doppler(&self) -> f64 {
        self.doppler
    }

    /// The honeycomb cells' storage ratio (ω_land/ω)(γ/n) φ (docs/theory.md
    /// §15); 0 for a smooth land.
    #[inline]
    pub fn cells(&self) -> f64 {
        self.cells
    }
}

impl SystemParams {
    /// Validates the inputs, in the closed forms' order: Ω, σ, the forcing
    /// (F_a, F_v), h′, γ.
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `omega` (finite, > 0), `sigma` (finite),
    /// `f_a` or `f_v` (finite), `h_prime` (finite, ≥ 1) or `gamma` (1 + 1e-6 to 10).
    #[allow(clippy::too_many_arguments)]
    pub fn from_forcing(
        omega: f64,
        sigma: f64,
        f_a: f64,
        f_v: f64,
        h_prime: f64,
        gamma: f64,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<Self, LinearError> {
        Ok(Self {
            omega: check::positive("omega", omega)?,
            sigma: check::finite("sigma", sigma)?,
            gamma: check::gamma(gamma)?,
            h_prime: check::at_least("h_prime", h_prime, 1.0, "finite and >= 1")?,
            f_a: check::finite("f_a", f_a)?,
            f_v: check::finite("f_v", f_v)?,
            barotropy,
            options,
            doppler: 1.0,
            cells: 0.0,
        })
    }

    /// The system of the closed forms' validated parameters (F_a = 1, F_v =
    /// ẽh′/(γh′)): the direct solve of the same point `seal_analytic::evaluate`
    /// gives in closed form.
    ///
    /// # Examples
    /// ```
    /// use seal_linear::{Barotropy, Options, SystemParams, solve_faer};
    /// let p = seal_analytic::Params::new(10.0, 2.0, -0.75, 2.5, 1.4).unwrap();
    /// let sp = SystemParams::from_params(&p, Barotropy::HigherOrder, Options::default());
    /// let closed = seal_analytic::evaluate(seal_analytic::Model::HigherOrder, &p).unwrap();
    /// let p_hat = solve_faer(&sp).unwrap().p_hat(&sp).unwrap();
    /// // P̂_c = Im P̂ (Eq. 29), P̂_s = Re P̂.
    /// assert!((p_hat.im - closed.p_hat_c).abs() < 1e-13);
    /// assert!((p_hat.re - closed.p_hat_s.unwrap()).abs() < 1e-13);
    /// ```
    pub fn from_params(p: &seal_analytic::Params, barotropy: Barotropy, options: Options) -> Self {
        let (g, h) = (p.gamma(), p.h_prime());
        Self {
            omega: p.omega(),
            sigma: p.sigma(),
            gamma: g,
            h_prime: h,
            f_a: 1.0,
            f_v: p.eh() / (g * h),
            barotropy,
            options,
            doppler: 1.0,
            cells: 0.0,
        }
    }

    /// The same system with the cavity gas swirling at the swirl Mach number
    /// `swirl_mach` = U/a_c relative to the vibrating part (docs/theory.md §9):
    /// ω_f/ω = 1 − σ M_s, with σ signed like the nodal diameter.
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `swirl_mach` when it is not finite or
    /// the Doppler ratio overflows.
    pub fn with_swirl_mach(self, swirl_mach: f64) -> Result<Self, LinearError> {
        let m = check::finite("swirl_mach", swirl_mach)?;
        self.with_doppler(1.0 - self.sigma * m)
    }

    /// The same system at the Doppler ratio `doppler` = ω_f/ω (docs/theory.md §9).
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `doppler` when it is not finite.
    pub fn with_doppler(mut self, doppler: f64) -> Result<Self, LinearError> {
        self.doppler = check::finite("doppler", doppler)?;
        Ok(self)
    }

    /// The same system with honeycomb cells over the cavity (docs/theory.md
    /// §15): `cells` = (ω_land/ω)(γ/n) φ, the cells' volume ratio φ stored
    /// at the polytropic index n and seen at the land's frequency ω_land.
    /// The mass row's diagonal becomes h′ + i Ω `cells`; in the closed forms
    /// of seal-analytic this is d → d + `cells`
    /// (`seal_analytic::p_hat_with_cells`).
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `cells` when it is not finite.
    pub fn with_cells(mut self, cells: f64) -> Result<Self, LinearError> {
        self.cells = check::finite("cells", cells)?;
        Ok(self)
    }

    /// The system built from the hat parameters: F_a = 1 and F_v = ẽh′/(γh′),
    /// so that ε = 1/h′ and P̂ = h′ P.
    ///
    /// # Errors
    /// As [`SystemParams::from_forcing`], naming `eh` when ẽh′ is not finite.
    pub fn from_hat(
        omega: f64,
        sigma: f64,
        eh: f64,
        h_prime: f64,
        gamma: f64,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<Self, LinearError> {
        let eh = check::finite("eh", eh)?;
        let h = check::at_least("h_prime", h_prime, 1.0, "finite and >= 1")?;
        let g = check::gamma(gamma)?;
        Self::from_forcing(omega, sigma, 1.0, eh / (g * h), h, g, barotropy, options)
    }

    /// ẽh′ = γ h′ F_v/F_a; `None` when F_a = 0 (the hat form is singular).
    pub fn eh(&self) -> Option<f64> {
        (self.f_a != 0.0).then(|| self.gamma * self.h_prime * self.f_v / self.f_a)
    }

    /// ε per unit Δθ, F_a/h′ (Eq. 25); `None` when F_a = 0.
    pub fn epsilon(&self) -> Option<f64> {
        (self.f_a != 0.0).then(|| self.f_a / self.h_prime)
    }

    /// Assembles the matrix A (row-major) and right side b of docs/theory.md §3:
    ///
    /// ```text
    /// [ h′        iγΩ          iΩσ ] [P ]   [ F_a − iγΩ F_v ]
    /// [ 1 + iΩ   −(1 + iγΩ)     0  ] [Rh] = [ 0             ]   (row 2: barotropy)
    /// [ σ         0             1  ] [V ]   [ 0             ]   (row 3: momentum)
    /// ```
    #[inline]
    pub fn assemble(&self) -> ([[c64; 3]; 3], [c64; 3]) {
        // The single cavity's rows from the one table of the cavity
        // equations (docs/theory.md §3, §7, §9): no cavity up- or downstream,
        // h′ on the mass row's diagonal.
        let cavity = Cavity {
            gamma: self.gamma,
            omega: self.omega,
            doppler: self.doppler,
            sigma: self.sigma,
            g_in: 0.0,
            mass: self.h_prime,
            up: 0.0,
            gap_forcing: c64::new(self.f_a, 0.0),
            volume_forcing: c64::new(self.f_v, 0.0),
            cells: self.omega * self.cells,
            upstream: false,
            inflow: 1.0,
        };
        let (k, _) = Coeffs::of(&cavity, self.barotropy, self.options);
        let zero = c64::new(0.0, 0.0);
        let row1 = [k.d00, k.d01, c64::new(0.0, k.d02)];
        let row2 = [k.d10, k.d11, zero];
        let row3 = [c64::new(k.sigma, 0.0), zero, k.d22];
        ([row1, row2, row3], [k.b0, zero, zero])
    }
}
