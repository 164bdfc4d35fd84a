//! The 3×3 complex harmonic system in pressure, density and circumferential
//! velocity (docs/theory.md §3), solved with faer and with nalgebra.

use crate::error::LinearError;
use faer::linalg::solvers::Solve;
use faer::{Mat, c64};
use seal_flow::param::check;
use serde::Serialize;

/// The tolerance on the normwise relative residual
/// ‖A x − b‖ / (‖A‖ ‖x‖ + ‖b‖) above which a solve is rejected as singular.
/// The norms are infinity norms with |z| measured as |Re z| + |Im z| (within
/// √2 of the modulus, and free of square roots in the hot path). A
/// backward-stable LU gives about 1e-16; for a 3×3 partial-pivot LU the
/// growth factor is at most (1 + √2)² with these pivots, so a finite
/// solution fails the test only after an overflow or underflow.
pub const RESIDUAL_TOL: f64 = 1e-12;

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
        let (o, s, g, h) = (self.omega, self.sigma, self.gamma, self.h_prime);
        let d = self.doppler;
        // Ω in the time-derivative terms is the gas frame's Ω_f = Ω ω_f/ω
        // (docs/theory.md §9); exactly Ω without swirl (d = 1).
        let of = o * d;
        let c = |re: f64, im: f64| c64::new(re, im);
        // Row 1: mass (Eq. 18); with the exit-temperature option the exit
        // flow's −T̃/2 = −(P − Rh)/2 moves to the left side.
        let half = if self.options.exit_temperature { 0.5 } else { 0.0 };
        let row1 = [c(h - half, 0.0), c(half, g * of), c(0.0, o * s)];
        // Row 2: barotropy (Eq. 13, or its isentropic / isothermal limits).
        let row2 = match self.barotropy {
            Barotropy::HigherOrder => [c(1.0, of), c(-1.0, -g * of), c(0.0, 0.0)],
            Barotropy::Isentropic => [c(1.0, 0.0), c(-g, 0.0), c(0.0, 0.0)],
            Barotropy::Isothermal => [c(1.0, 0.0), c(-1.0, 0.0), c(0.0, 0.0)],
        };
        // Row 3: circumferential momentum (Eq. 21) divided by Ω, so that it
        // stays regular at ω_f = 0 (§9), with the optional through-flow
        // momentum exchange −(St/(γΩ)) ṽ (§7).
        let x = if self.options.throughflow_momentum { 1.0 } else { 0.0 };
        let row3 = [c(s, 0.0), c(0.0, 0.0), c(d, -x / (g * o))];
        let b = [c(self.f_a, -g * of * self.f_v), c(0.0, 0.0), c(0.0, 0.0)];
        ([row1, row2, row3], b)
    }
}

/// The solution of the harmonic system: complex amplitudes per unit Δθ of
/// p̃ = p′/p_c, ρ̃ = ρ′/ρ_c and ṽ_θ = γ v_θ/a_c, with q = Im(Q e^{iη}),
/// θ = Δθ sin η (so Re Q is the in-phase and Im Q the out-of-phase part).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Response {
    /// P, the pressure amplitude.
    pub p: c64,
    /// Rh, the density amplitude.
    pub rh: c64,
    /// V, the circumferential-velocity amplitude.
    pub v: c64,
    /// The normwise relative residual of the solve.
    pub residual: f64,
}

impl Response {
    /// The hat pressure p̂ = P/ε = P h′/F_a (Eq. 25); `None` when F_a = 0.
    pub fn p_hat(&self, params: &SystemParams) -> Option<c64> {
        params.epsilon().map(|e| self.p / e)
    }
}

impl Response {
    /// A bound on the absolute error |ΔP| (measured as |Re| + |Im|) of the
    /// computed P, given the condition number κ of the system
    /// ([`condition_number`]): 2κη/(1 − 2κη)·‖x‖∞ with η the backward error
    /// ([`Response::residual`], at least the machine epsilon). It holds to
    /// first order in the rounding of the residual itself, and is ∞ once
    /// 2κη ≥ 1/2 (no digit of P can be vouched for).
    pub fn p_error_bound(&self, kappa: f64) -> f64 {
        let k_eta = 2.0 * kappa * self.residual.max(f64::EPSILON);
        let x_norm = max2(max2(abs1(self.p), abs1(self.rh)), abs1(self.v));
        if k_eta < 0.5 { k_eta / (1.0 - k_eta) * x_norm } else { f64::INFINITY }
    }
}

/// The condition number κ∞(A) = ‖A‖∞ ‖A⁻¹‖∞ of the assembled system, with
/// |z| measured as |Re z| + |Im z| (a submultiplicative norm on ℂ, so the
/// usual perturbation bounds hold), from three fixed-size solves for the
/// columns of A⁻¹; ∞ when one of them breaks down. A backward-stable solve
/// loses about log10 κ digits: near an acoustic resonance at large Ω the
/// two O(Ω) terms of row 1 cancel and κ grows like Ω².
pub fn condition_number(params: &SystemParams) -> f64 {
    condition3(&params.assemble().0)
}

/// κ∞ of any 3×3 matrix, as [`condition_number`].
fn condition3(a: &[[c64; 3]; 3]) -> f64 {
    let one = c64::new(1.0, 0.0);
    let zero = c64::new(0.0, 0.0);
    let mut inv_row_sums = [0.0; 3];
    for e in [[one, zero, zero], [zero, one, zero], [zero, zero, one]] {
        let Ok(col) = eliminate3(a, &e) else { return f64::INFINITY };
        for (sum, z) in inv_row_sums.iter_mut().zip([col.p, col.rh, col.v]) {
            *sum += abs1(z);
        }
    }
    let row_norm = |i: usize| abs1(a[i][0]) + abs1(a[i][1]) + abs1(a[i][2]);
    let a_norm = max2(max2(row_norm(0), row_norm(1)), row_norm(2));
    a_norm * max2(max2(inv_row_sums[0], inv_row_sums[1]), inv_row_sums[2])
}

/// |Re z| + |Im z|: within √2 of |z|, without a square root.
#[inline]
pub(crate) fn abs1(z: c64) -> f64 {
    z.re.abs() + z.im.abs()
}

/// The larger of two finite numbers (a plain comparison: the callers reject
/// non-finite solutions separately, so NaN handling is not needed here).
#[inline(always)]
fn max2(u: f64, v: f64) -> f64 {
    if u > v { u } else { v }
}

/// Checks a candidate solution: finite, and a normwise relative residual
/// ‖A x − b‖∞ / (‖A‖∞ ‖x‖∞ + ‖b‖∞) below [`RESIDUAL_TOL`]. Written as
/// independent straight-line expressions so that it costs ~25 ns on top of
/// the solve.
#[inline(always)]
fn checked(a: &[[c64; 3]; 3], b: &[c64; 3], x: [c64; 3]) -> Result<Response, LinearError> {
    // v·0 is 0 for finite v and NaN for ±∞ or NaN: the sum is 0 exactly
    // when every component is finite (and cannot overflow).
    let finite = x.iter().map(|z| z.re * 0.0 + z.im * 0.0).sum::<f64>() == 0.0;
    if !finite {
        return Err(LinearError::Singular { residual: f64::INFINITY });
    }
    let row = |i: usize| a[i][0] * x[0] + a[i][1] * x[1] + a[i][2] * x[2] - b[i];
    let (r0, r1, r2) = (row(0), row(1), row(2));
    let row_norm = |i: usize| abs1(a[i][0]) + abs1(a[i][1]) + abs1(a[i][2]);
    let a_norm = max2(max2(row_norm(0), row_norm(1)), row_norm(2));
    let norm3 = |v: [c64; 3]| max2(max2(abs1(v[0]), abs1(v[1])), abs1(v[2]));
    let scale = a_norm * norm3(x) + norm3(*b);
    let r_norm = norm3([r0, r1, r2]);
    // scale = 0 only for A = 0 and b = 0 (x = 0, residual 0).
    let residual = if scale > 0.0 { r_norm / scale } else { r_norm };
    // A NaN or overflowed residual fails the comparison.
    if residual <= RESIDUAL_TOL {
        Ok(Response { p: x[0], rh: x[1], v: x[2], residual })
    } else {
        Err(LinearError::Singular { residual: if residual.is_nan() { f64::INFINITY } else { residual } })
    }
}

/// Solves the system with faer's partial-pivot LU on a freshly allocated
/// `Mat<c64>`, and checks the residual.
///
/// # Errors
/// [`LinearError::Singular`] when the LU breaks down (a zero pivot, an
/// overflow) or the backward error exceeds [`RESIDUAL_TOL`].
///
/// # Examples
/// ```
/// use seal_linear::{Barotropy, Options, SystemParams, solve_faer};
/// let p = SystemParams::from_hat(0.1, 1.0, -0.2, 2.5, 1.4, Barotropy::HigherOrder, Options::default()).unwrap();
/// let x = solve_faer(&p).unwrap();
/// let p_hat = x.p_hat(&p).unwrap();
/// assert!((p_hat.im + 0.00764).abs() < 1e-5); // docs/theory.md §4, exact form
/// ```
pub fn solve_faer(params: &SystemParams) -> Result<Response, LinearError> {
    let (a, b) = params.assemble();
    // Views of the stack arrays: faer's LU copies A into its own Mat.
    // The solution overwrites a stack copy of b.
    let am = faer::MatRef::from_row_major_slice(a.as_flattened(), 3, 3);
    let mut x = b;
    am.partial_piv_lu().solve_in_place(faer::MatMut::from_column_major_slice_mut(&mut x, 3, 1));
    checked(&a, &b, x)
}

/// Reusable storage for repeated faer solves of the 3×3 system: the matrix,
/// right side and LU permutation live in this struct, so a loop of solves
/// allocates nothing after the first.
pub struct FaerWorkspace {
    lu: Mat<c64>,
    rhs: Mat<c64>,
    perm_fwd: [usize; 3],
    perm_bwd: [usize; 3],
    stack: faer::dyn_stack::MemBuffer,
}

impl std::fmt::Debug for FaerWorkspace {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FaerWorkspace").finish_non_exhaustive()
    }
}

impl Default for FaerWorkspace {
    fn default() -> Self {
        Self::new()
    }
}

impl FaerWorkspace {
    /// Allocates the storage for 3×3 solves.
    pub fn new() -> Self {
        use faer::linalg::lu::partial_pivoting::{factor, solve};
        let par = faer::Par::Seq;
        let req = factor::lu_in_place_scratch::<usize, c64>(3, 3, par, Default::default())
            .or(solve::solve_in_place_scratch::<usize, c64>(3, 1, par));
        Self {
            lu: Mat::zeros(3, 3),
            rhs: Mat::zeros(3, 1),
            perm_fwd: [0; 3],
            perm_bwd: [0; 3],
            stack: faer::dyn_stack::MemBuffer::new(req),
        }
    }

    /// Solves the system in this workspace and checks the residual.
    ///
    /// # Errors
    /// [`LinearError::Singular`] when the LU breaks down (a zero pivot, an
    /// overflow) or the backward error exceeds [`RESIDUAL_TOL`].
    pub fn solve(&mut self, params: &SystemParams) -> Result<Response, LinearError> {
        use faer::linalg::lu::partial_pivoting::{factor, solve};
        use faer::{Conj, dyn_stack::MemStack, perm::PermRef};
        let (a, b) = params.assemble();
        for (i, row) in a.iter().enumerate() {
            for (j, z) in row.iter().enumerate() {
                self.lu[(i, j)] = *z;
            }
            self.rhs[(i, 0)] = b[i];
        }
        let par = faer::Par::Seq;
        let stack = MemStack::new(&mut self.stack);
        let (_, perm) = factor::lu_in_place(
            self.lu.as_mut(),
            &mut self.perm_fwd,
            &mut self.perm_bwd,
            par,
            stack,
            Default::default(),
        );
        let _ = perm;
        let perm = PermRef::new_checked(&self.perm_fwd, &self.perm_bwd, 3);
        let stack = MemStack::new(&mut self.stack);
        solve::solve_in_place_with_conj(
            self.lu.as_ref(),
            self.lu.as_ref(),
            perm,
            Conj::No,
            self.rhs.as_mut(),
            par,
            stack,
        );
        checked(&a, &b, [self.rhs[(0, 0)], self.rhs[(1, 0)], self.rhs[(2, 0)]])
    }
}

/// Solves the system with nalgebra's fixed-size `Matrix3<Complex<f64>>`,
/// allocation-free. The fast path is nalgebra's closed-form 3×3 inverse
/// (`Matrix3::try_inverse`, cofactors over the determinant), x = A⁻¹ b,
/// ~55 ns. A cofactor inverse is not backward stable: its backward error
/// grows with the condition number (measured on random complex matrices:
/// ~1e-14 at κ = 1e4, ~3e-12 at κ = 1e8), so when the residual check
/// rejects it the system is solved again with nalgebra's partial-pivot LU
/// (`Matrix3::lu`, backward error ~1e-16 at any κ) and that result is
/// checked. The seal system at physical Ω is well conditioned and takes
/// the fast path (tested over Ω = 0.1 … 100, σ = 0 … 3). Agrees with
/// [`solve_faer`] to ~κ·1e-16.
///
/// # Errors
/// [`LinearError::Singular`] when the LU breaks down (a zero pivot, an
/// overflow) or its backward error exceeds [`RESIDUAL_TOL`].
pub fn solve_nalgebra(params: &SystemParams) -> Result<Response, LinearError> {
    let (a, b) = params.assemble();
    nalgebra3(&a, &b)
}

/// The two nalgebra paths of [`solve_nalgebra`] for any 3×3 system A x = b:
/// the cofactor inverse, then the LU if the check rejects that.
fn nalgebra3(a: &[[c64; 3]; 3], b: &[c64; 3]) -> Result<Response, LinearError> {
    nalgebra_inverse3(a, b).or_else(|_| {
        let m = nalgebra::Matrix3::from_fn(|i, j| a[i][j]);
        let x = m.lu().solve(&nalgebra::Vector3::new(b[0], b[1], b[2]));
        let x = x.ok_or(LinearError::Singular { residual: f64::INFINITY })?;
        checked(a, b, [x[0], x[1], x[2]])
    })
}

/// The fast path of [`solve_nalgebra`]: x = A⁻¹ b with nalgebra's
/// closed-form `Matrix3::try_inverse`, checked.
#[inline(always)]
fn nalgebra_inverse3(a: &[[c64; 3]; 3], b: &[c64; 3]) -> Result<Response, LinearError> {
    let m = nalgebra::Matrix3::from_fn(|i, j| a[i][j]);
    let inv = m.try_inverse().ok_or(LinearError::Singular { residual: f64::INFINITY })?;
    let x = inv * nalgebra::Vector3::new(b[0], b[1], b[2]);
    checked(a, b, [x[0], x[1], x[2]])
}

/// Solves the system by Gaussian elimination with partial pivoting written
/// out for the fixed 3×3 size: the hot path of dimensional maps and N = 2
/// modes. The augmented rows [a_i0, a_i1, a_i2, b_i] are held as values
/// (registers), and a row exchange swaps values instead of memory, so the
/// whole solve, residual check included, is one inlined straight-line
/// block (~75 ns on this machine). nalgebra's `Matrix3::lu` is generic
/// over the dimension (pivot search, row swaps and one `axpy` per column on
/// matrix views) and takes ~110 ns for the same LU and solve, without
/// assembly or the check.
/// Pivots are chosen by the largest |Re| + |Im| in the column, as nalgebra
/// does, and the residual is checked as for the other solvers.
///
/// # Errors
/// [`LinearError::Singular`] when the LU breaks down (a zero pivot, an
/// overflow) or the backward error exceeds [`RESIDUAL_TOL`].
#[inline]
pub fn solve_fixed(params: &SystemParams) -> Result<Response, LinearError> {
    let (a, b) = params.assemble();
    eliminate3(&a, &b)
}

/// The elimination of [`solve_fixed`] for any 3×3 system A x = b.
#[inline(always)]
fn eliminate3(a: &[[c64; 3]; 3], b: &[c64; 3]) -> Result<Response, LinearError> {
    let aug = |i: usize| [a[i][0], a[i][1], a[i][2], b[i]];
    let (mut r0, mut r1, mut r2) = (aug(0), aug(1), aug(2));
    // Column 0: the largest of the three becomes the pivot row r0.
    if abs1(r1[0]) > abs1(r0[0]) {
        std::mem::swap(&mut r0, &mut r1);
    }
    if abs1(r2[0]) > abs1(r0[0]) {
        std::mem::swap(&mut r0, &mut r2);
    }
    let i0 = recip(r0[0]);
    let eliminate = |r: [c64; 4]| {
        let l = r[0] * i0;
        [r[1] - l * r0[1], r[2] - l * r0[2], r[3] - l * r0[3]]
    };
    // The reduced 2×2 rows [u_1, u_2, rhs].
    let (mut u1, mut u2) = (eliminate(r1), eliminate(r2));
    // Column 1.
    if abs1(u2[0]) > abs1(u1[0]) {
        std::mem::swap(&mut u1, &mut u2);
    }
    let i1 = recip(u1[0]);
    let l = u2[0] * i1;
    let a22 = u2[1] - l * u1[1];
    let b2 = u2[2] - l * u1[2];
    // Back substitution with the pivot reciprocals (one real division each).
    let i2 = recip(a22);
    let x2 = b2 * i2;
    let x1 = (u1[2] - u1[1] * x2) * i1;
    let x0 = (r0[3] - r0[1] * x1 - r0[2] * x2) * i0;
    checked(a, b, [x0, x1, x2])
}

/// 1/z with one real division. A zero pivot gives non-finite components and
/// a pivot beyond ~1e154 (|z|² overflows) gives 0; either way the solution
/// fails the finiteness or residual test of [`checked`], so no test is
/// needed here, on the critical path of the elimination.
#[inline(always)]
fn recip(z: c64) -> c64 {
    let s = 1.0 / (z.re * z.re + z.im * z.im);
    c64::new(z.re * s, -z.im * s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> c64 {
        c64::new(re, im)
    }

    /// A general complex matrix with entries from a fixed linear
    /// congruential sequence in [−1, 1) (seeded, reproducible).
    fn random_system(seed: &mut u64) -> ([[c64; 3]; 3], [c64; 3]) {
        let mut next = || {
            *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (*seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut a = [[c(0.0, 0.0); 3]; 3];
        for row in &mut a {
            for z in row.iter_mut() {
                *z = c(next(), next());
            }
        }
        let b = [c(next(), next()), c(next(), next()), c(next(), next())];
        (a, b)
    }

    fn faer_reference(a: &[[c64; 3]; 3], b: &[c64; 3]) -> [c64; 3] {
        let am = faer::MatRef::from_row_major_slice(a.as_flattened(), 3, 3);
        let mut x = *b;
        am.partial_piv_lu().solve_in_place(faer::MatMut::from_column_major_slice_mut(&mut x, 3, 1));
        x
    }

    type Solver3 = fn(&[[c64; 3]; 3], &[c64; 3]) -> Result<Response, LinearError>;

    /// Checks a 3×3 solver against faer on 2000 general dense matrices,
    /// which exercise every pivot order (the seal system, with its fixed
    /// zeros, does not).
    fn matches_faer_on_general_matrices(solve: Solver3) {
        let mut seed = 0x5ea1_f1a7;
        for _ in 0..2000 {
            let (a, b) = random_system(&mut seed);
            let x = solve(&a, &b).unwrap();
            let r = faer_reference(&a, &b);
            let xn = r.iter().map(|z| abs1(*z)).fold(0.0, f64::max);
            // Forward error of two backward-stable solves: κ·u·‖x‖; these
            // random matrices have κ < 1e6 except rarely, hence 1e-9.
            for (u, v) in [x.p, x.rh, x.v].iter().zip(r) {
                assert!(abs1(*u - v) <= 1e-9 * xn, "{u} vs {v}");
            }
            assert!(x.residual < 1e-15, "residual {}", x.residual);
        }
    }

    #[test]
    fn the_fixed_elimination_matches_faer_on_general_matrices() {
        matches_faer_on_general_matrices(eliminate3);
    }

    #[test]
    fn the_nalgebra_solve_matches_faer_on_general_matrices() {
        // On these well-conditioned matrices the cofactor fast path leaves a
        // backward error as small as the LU's (worst measured 2.9e-16).
        matches_faer_on_general_matrices(nalgebra3);
    }

    #[test]
    fn a_pivot_in_each_row_is_found() {
        // A permuted diagonal: the pivot of column 0 sits in row k.
        for k in 0..3 {
            let mut a = [[c(0.0, 0.0); 3]; 3];
            for j in 0..3 {
                a[(k + j) % 3][j] = c(1.0 + j as f64, 0.5);
            }
            let b = [c(1.0, 0.0), c(0.0, 1.0), c(2.0, -1.0)];
            let x = eliminate3(&a, &b).unwrap();
            let xs = [x.p, x.rh, x.v];
            for j in 0..3 {
                let expected = b[(k + j) % 3] / c(1.0 + j as f64, 0.5);
                assert!((xs[j] - expected).norm() <= 1e-15 * expected.norm(), "k {k} j {j}");
            }
        }
    }

    #[test]
    fn breakdowns_are_errors_not_nan() {
        let b = [c(1.0, 0.0), c(1.0, 0.0), c(1.0, 0.0)];
        let r0 = [c(1.0, 2.0), c(0.5, 0.0), c(-1.0, 1.0)];
        let r1 = [c(0.0, 1.0), c(2.0, 0.0), c(1.0, 0.0)];
        let zero = [c(0.0, 0.0); 3];
        let no_col0 =
            [[c(0.0, 0.0), r0[1], r0[2]], [c(0.0, 0.0), r1[1], r1[2]], [c(0.0, 0.0), c(1.0, 0.0), c(3.0, 0.0)]];
        let huge = [c(1e200, 0.0), c(0.0, 1e200), c(1.0, 0.0)];
        let nan = [c(f64::NAN, 0.0), c(1.0, 0.0), c(0.0, 0.0)];
        let inf = [c(1.0, 0.0), c(f64::INFINITY, 0.0), c(0.0, 0.0)];
        for a in [[r0, zero, r1], no_col0, [huge, r1, r0], [nan, r1, r0], [r0, r1, inf]] {
            match eliminate3(&a, &b) {
                Err(LinearError::Singular { residual }) => assert!(!residual.is_nan()),
                other => panic!("{a:?} gave {other:?}"),
            }
            match nalgebra3(&a, &b) {
                Err(LinearError::Singular { residual }) => assert!(!residual.is_nan()),
                other => panic!("nalgebra: {a:?} gave {other:?}"),
            }
        }
    }

    #[test]
    fn the_residual_test_certifies_backward_stability_not_conditioning() {
        // Rank 2 in exact arithmetic (row 2 = row 0 + row 1, exactly
        // representable): rounding leaves a pivot of ~1e-16 and a solution
        // of ~1e15 that solves a neighbouring system to the last bit. The
        // residual test accepts it, as it accepts faer's; what it guarantees
        // is a backward error below RESIDUAL_TOL, which this checks.
        let r0 = [c(1.0, 2.0), c(0.5, 0.0), c(-1.0, 1.0)];
        let r1 = [c(0.0, 1.0), c(2.0, 0.0), c(1.0, 0.0)];
        let r2 = [r0[0] + r1[0], r0[1] + r1[1], r0[2] + r1[2]];
        let a = [r0, r1, r2];
        let b = [c(1.0, 0.0), c(1.0, 0.0), c(1.0, 0.0)];
        let x = eliminate3(&a, &b).unwrap();
        let xs = [x.p, x.rh, x.v];
        let an = 7.5; // ‖A‖∞ with |z| = |Re| + |Im|: row 2, 4 + 2.5 + 1.
        let r = (0..3).map(|i| abs1(a[i][0] * xs[0] + a[i][1] * xs[1] + a[i][2] * xs[2] - b[i])).fold(0.0, f64::max);
        let xn = xs.iter().map(|z| abs1(*z)).fold(0.0, f64::max);
        assert!(xn > 1e12, "the solution blows up: ‖x‖ {xn}");
        assert!(r / (an * xn + 1.0) <= RESIDUAL_TOL);
        assert!((x.residual - r / (an * xn + 1.0)).abs() <= 1e-12 * x.residual, "{}", x.residual);
    }

    #[test]
    fn condition_numbers_of_known_matrices() {
        let z = c(0.0, 0.0);
        // Diagonal: ‖A‖ = |4 + 4i|₁ = 8, ‖A⁻¹‖ = max(1, 1/2, 8/32) = 1.
        let d = [[c(1.0, 0.0), z, z], [z, c(0.0, 2.0), z], [z, z, c(4.0, 4.0)]];
        assert!((condition3(&d) - 8.0).abs() <= 1e-15 * 8.0);
        // A shear: A and A⁻¹ = [[1, −t, 0], …] both have norm 1 + |t|₁.
        for t in [c(1e3, 0.0), c(3e5, -7e5)] {
            let a = [[c(1.0, 0.0), t, z], [z, c(1.0, 0.0), z], [z, z, c(1.0, 0.0)]];
            let expected = (1.0 + abs1(t)).powi(2);
            assert!((condition3(&a) - expected).abs() <= 1e-12 * expected, "{} vs {expected}", condition3(&a));
        }
        // Singular: infinite.
        let s = [[c(1.0, 0.0), z, z], [z, z, z], [z, z, c(1.0, 0.0)]];
        assert_eq!(condition3(&s), f64::INFINITY);
    }

    #[test]
    fn the_error_bound_is_two_kappa_eta_times_the_solution_norm() {
        // η is at least the machine epsilon: with κ = 1e4 and ‖x‖ = 3 the
        // bound is 2e4 ε/(1 − 2e4 ε) · 3.
        let z = c(0.0, 0.0);
        let r = Response { p: c(1.0, -2.0), rh: c(0.5, 0.0), v: z, residual: 1e-18 };
        let k_eta = 2e4 * f64::EPSILON;
        assert!((r.p_error_bound(1e4) - k_eta / (1.0 - k_eta) * 3.0).abs() <= 1e-15 * r.p_error_bound(1e4));
        // A larger backward error counts as it is.
        let r2 = Response { residual: 1e-10, ..r };
        assert!((r2.p_error_bound(1e4) - 2e-6 / (1.0 - 2e-6) * 3.0).abs() <= 1e-12 * r2.p_error_bound(1e4));
        // Past 2κη = 1/2 nothing is vouched for.
        assert_eq!(r.p_error_bound(1.2e15), f64::INFINITY);
    }

    #[test]
    fn a_zero_right_side_gives_the_zero_solution() {
        let (a, _) = random_system(&mut 7);
        let x = eliminate3(&a, &[c(0.0, 0.0); 3]).unwrap();
        assert_eq!([x.p, x.rh, x.v], [c(0.0, 0.0); 3]);
        assert_eq!(x.residual, 0.0);
    }

    #[test]
    fn an_ill_conditioned_system_falls_back_to_the_nalgebra_lu() {
        // U·diag(1, 1e-6, 1e-12)·Vᴴ with random unitary U, V (κ ≈ 2.5e12):
        // the cofactor inverse leaves a backward error of ~1e-10, which the
        // check rejects; the LU's is ~1e-17.
        let a = [
            [
                c(-0.21186707182734899, -0.35527544759209606),
                c(-0.11644582780337079, -0.46495333800506033),
                c(0.06894696364479991, 0.11211282340337012),
            ],
            [
                c(-0.4489230434036846, -0.07680699844059943),
                c(-0.47246629450202365, -0.23513020626758244),
                c(0.1431596887797929, 0.022488979894065002),
            ],
            [
                c(-0.11975344727763934, -0.12767411922846045),
                c(-0.09024102213588842, -0.18165374276287982),
                c(0.03865325953235127, 0.040100477453095904),
            ],
        ];
        let b = [c(1.0, 0.0), c(0.0, 1.0), c(1.0, -1.0)];
        match nalgebra_inverse3(&a, &b) {
            Err(LinearError::Singular { residual }) => assert!(residual > 1e-11, "{residual}"),
            other => panic!("the cofactor inverse should fail the check here: {other:?}"),
        }
        let x = nalgebra3(&a, &b).unwrap();
        assert!(x.residual < 1e-15, "residual {}", x.residual);
        // Two solves with backward error ≤ ε differ by at most ~4κε‖x‖.
        let kappa = condition3(&a);
        assert!(kappa > 1e12 && kappa < 1e13, "κ {kappa}");
        let r = faer_reference(&a, &b);
        let xn = r.iter().map(|z| abs1(*z)).fold(0.0, f64::max);
        for (u, w) in [x.p, x.rh, x.v].iter().zip(r) {
            assert!(abs1(*u - w) <= 4.0 * kappa * f64::EPSILON * xn, "{u} vs {w}");
        }
    }

    #[test]
    fn the_seal_system_takes_the_cofactor_path_at_physical_omega() {
        // The default case's ẽh′ = −0.4, h′ = 2.87 over Ω = 0.1 … 100 and
        // σ = 0 … 3: the inverse alone passes the check, so solve_nalgebra
        // costs one cofactor inverse there.
        for omega in [0.1, 1.0, 10.0, 100.0] {
            for sigma in [0.0, 0.5, 3.0] {
                for b in crate::Barotropy::ALL {
                    let p =
                        SystemParams::from_hat(omega, sigma, -0.4, 2.87, 1.4, b, crate::Options::default()).unwrap();
                    let (a, rhs) = p.assemble();
                    let r = nalgebra_inverse3(&a, &rhs).unwrap();
                    assert!(r.residual < 1e-15, "Ω {omega} σ {sigma}: {}", r.residual);
                }
            }
        }
    }
}
