//! The 3×3 complex harmonic system in pressure, density and circumferential
//! velocity (MODEL.md §3), solved with faer and with nalgebra.

use crate::error::LinearError;
use faer::linalg::solvers::Solve;
use faer::{Mat, c64};
use seal_flow::param::check;
use serde::Serialize;

/// The tolerance on the normwise relative residual
/// ‖A x − b‖ / (‖A‖ ‖x‖ + ‖b‖) above which a solve is rejected as singular.
/// The norms are infinity norms with |z| measured as |Re z| + |Im z| (within
/// √2 of the modulus, and free of square roots in the hot path). A
/// backward-stable LU gives about 1e-16.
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
/// reproduces the paper (MODEL.md §3, §7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, serde::Deserialize)]
pub struct Options {
    /// The exit flow scales as p_c/√T_c and T̃ = p̃ − ρ̃ perturbs: row 1
    /// becomes [h′ − 1/2, iγΩ + 1/2, iΩσ] (the paper's hypothesis 1 drops it).
    pub exit_temperature: bool,
    /// The inlet jet brings no circumferential momentum while the exit takes
    /// the cavity's: row 3 becomes [σ, 0, 1 − i/(γΩ)] (MODEL.md §7).
    pub throughflow_momentum: bool,
}

/// Validated inputs of the harmonic system, per unit rotation amplitude Δθ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SystemParams {
    /// Ω (Eq. 14), > 0.
    pub omega: f64,
    /// σ = 1/St, ≥ 0 (0 for ND = 0).
    pub sigma: f64,
    /// γ, > 1.
    pub gamma: f64,
    /// h′ (Eq. 17), ≥ 1.
    pub h_prime: f64,
    /// Gap forcing per radian F_a = (r + L/2)/H1 − (r − L/2)/H2.
    pub f_a: f64,
    /// Volume forcing per radian F_v = r/s.
    pub f_v: f64,
    /// Row 2.
    pub barotropy: Barotropy,
    /// Rows 1 and 3 options.
    pub options: Options,
}

impl SystemParams {
    /// Validates the inputs.
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `omega` (finite, > 0), `sigma` (finite,
    /// ≥ 0), `gamma` (finite, > 1), `h_prime` (finite, ≥ 1), `f_a` or `f_v`
    /// (finite).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        omega: f64,
        sigma: f64,
        gamma: f64,
        h_prime: f64,
        f_a: f64,
        f_v: f64,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<Self, LinearError> {
        Ok(Self {
            omega: check::positive("omega", omega)?,
            sigma: check::non_negative("sigma", sigma)?,
            gamma: check::greater_than("gamma", gamma, 1.0, "finite and > 1")?,
            h_prime: check::at_least("h_prime", h_prime, 1.0, "finite and >= 1")?,
            f_a: check::finite("f_a", f_a)?,
            f_v: check::finite("f_v", f_v)?,
            barotropy,
            options,
        })
    }

    /// The system built from the hat parameters: F_a = 1 and F_v = ẽh′/(γh′),
    /// so that ε = 1/h′ and P̂ = h′ P.
    ///
    /// # Errors
    /// As [`SystemParams::new`], naming `eh` when ẽh′ is not finite.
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
        let g = check::greater_than("gamma", gamma, 1.0, "finite and > 1")?;
        Self::new(omega, sigma, g, h, 1.0, eh / (g * h), barotropy, options)
    }

    /// ẽh′ = γ h′ F_v/F_a; `None` when F_a = 0 (the hat form is singular).
    pub fn eh(&self) -> Option<f64> {
        (self.f_a != 0.0).then(|| self.gamma * self.h_prime * self.f_v / self.f_a)
    }

    /// ε per unit Δθ, F_a/h′ (Eq. 25); `None` when F_a = 0.
    pub fn epsilon(&self) -> Option<f64> {
        (self.f_a != 0.0).then(|| self.f_a / self.h_prime)
    }

    /// Assembles the matrix A (row-major) and right side b of MODEL.md §3:
    ///
    /// ```text
    /// [ h′        iγΩ          iΩσ ] [P ]   [ F_a − iγΩ F_v ]
    /// [ 1 + iΩ   −(1 + iγΩ)     0  ] [Rh] = [ 0             ]   (row 2: barotropy)
    /// [ σ         0             1  ] [V ]   [ 0             ]   (row 3: momentum)
    /// ```
    #[inline]
    pub fn assemble(&self) -> ([[c64; 3]; 3], [c64; 3]) {
        let (o, s, g, h) = (self.omega, self.sigma, self.gamma, self.h_prime);
        let c = |re: f64, im: f64| c64::new(re, im);
        // Row 1: mass (Eq. 18); with the exit-temperature option the exit
        // flow's −T̃/2 = −(P − Rh)/2 moves to the left side.
        let half = if self.options.exit_temperature { 0.5 } else { 0.0 };
        let row1 = [c(h - half, 0.0), c(half, g * o), c(0.0, o * s)];
        // Row 2: barotropy (Eq. 13, or its isentropic / isothermal limits).
        let row2 = match self.barotropy {
            Barotropy::HigherOrder => [c(1.0, o), c(-1.0, -g * o), c(0.0, 0.0)],
            Barotropy::Isentropic => [c(1.0, 0.0), c(-g, 0.0), c(0.0, 0.0)],
            Barotropy::Isothermal => [c(1.0, 0.0), c(-1.0, 0.0), c(0.0, 0.0)],
        };
        // Row 3: circumferential momentum (Eq. 21), with the optional
        // through-flow momentum exchange −(St/(γΩ)) ṽ.
        let v_coef = if self.options.throughflow_momentum { c(1.0, -1.0 / (g * o)) } else { c(1.0, 0.0) };
        let row3 = [c(s, 0.0), c(0.0, 0.0), v_coef];
        let b = [c(self.f_a, -g * o * self.f_v), c(0.0, 0.0), c(0.0, 0.0)];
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

/// |Re z| + |Im z|: within √2 of |z|, without a square root.
#[inline]
pub(crate) fn abs1(z: c64) -> f64 {
    z.re.abs() + z.im.abs()
}

#[inline]
fn inf_norm_mat(a: &[[c64; 3]; 3]) -> f64 {
    a.iter().map(|r| abs1(r[0]) + abs1(r[1]) + abs1(r[2])).fold(0.0, f64::max)
}

#[inline]
fn inf_norm(x: &[c64; 3]) -> f64 {
    abs1(x[0]).max(abs1(x[1])).max(abs1(x[2]))
}

/// Checks a candidate solution: finite, and a normwise relative residual
/// below [`RESIDUAL_TOL`].
#[inline]
fn checked(a: &[[c64; 3]; 3], b: &[c64; 3], x: [c64; 3]) -> Result<Response, LinearError> {
    if !x.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
        return Err(LinearError::Singular { residual: f64::INFINITY });
    }
    let mut r = [c64::new(0.0, 0.0); 3];
    for i in 0..3 {
        r[i] = a[i][0] * x[0] + a[i][1] * x[1] + a[i][2] * x[2] - b[i];
    }
    let scale = inf_norm_mat(a) * inf_norm(&x) + inf_norm(b);
    let residual = if scale == 0.0 { 0.0 } else { inf_norm(&r) / scale };
    if residual.is_nan() || residual > RESIDUAL_TOL {
        return Err(LinearError::Singular { residual });
    }
    Ok(Response { p: x[0], rh: x[1], v: x[2], residual })
}

/// Solves the system with faer's partial-pivot LU on a freshly allocated
/// `Mat<c64>`, and checks the residual.
///
/// # Errors
/// [`LinearError::Singular`] for a singular or ill-conditioned system.
///
/// # Examples
/// ```
/// use seal_linear::{Barotropy, Options, SystemParams, solve_faer};
/// let p = SystemParams::from_hat(0.1, 1.0, -0.2, 2.5, 1.4, Barotropy::HigherOrder, Options::default()).unwrap();
/// let x = solve_faer(&p).unwrap();
/// let p_hat = x.p_hat(&p).unwrap();
/// assert!((p_hat.im + 0.00764).abs() < 1e-5); // MODEL.md §4, exact form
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
    /// [`LinearError::Singular`] for a singular or ill-conditioned system.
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

/// Solves the system with nalgebra's fixed-size `Matrix3<Complex<f64>>` LU:
/// allocation-free, for hot loops. Agrees with [`solve_faer`] to ~1e-15.
///
/// # Errors
/// [`LinearError::Singular`] for a singular or ill-conditioned system.
pub fn solve_nalgebra(params: &SystemParams) -> Result<Response, LinearError> {
    let (a, b) = params.assemble();
    let m = nalgebra::Matrix3::from_fn(|i, j| a[i][j]);
    let v = nalgebra::Vector3::new(b[0], b[1], b[2]);
    let x = m.lu().solve(&v).ok_or(LinearError::Singular { residual: f64::INFINITY })?;
    checked(&a, &b, [x[0], x[1], x[2]])
}

/// Solves the system by Gaussian elimination with partial pivoting written
/// out for the fixed 3×3 size (straight-line code on stack arrays): the hot
/// path of dimensional maps and N = 2 modes. nalgebra's generic
/// [`solve_nalgebra`] walks dynamically sized views (pivot search, one `axpy`
/// per column) and takes ~200 ns per complex 3×3 LU on this machine.
/// Pivots are chosen by the largest |Re| + |Im| in the column, as nalgebra
/// does, and the residual is checked as for the other solvers.
///
/// # Errors
/// [`LinearError::Singular`] for a singular or ill-conditioned system.
pub fn solve_fixed(params: &SystemParams) -> Result<Response, LinearError> {
    let (a0, b0) = params.assemble();
    let (mut a, mut b) = (a0, b0);
    let singular = LinearError::Singular { residual: f64::INFINITY };
    // Column 0.
    let p0 = if abs1(a[1][0]) > abs1(a[0][0]) { 1 } else { 0 };
    let p0 = if abs1(a[2][0]) > abs1(a[p0][0]) { 2 } else { p0 };
    a.swap(0, p0);
    b.swap(0, p0);
    let i0 = recip(a[0][0]).ok_or(singular.clone())?;
    for i in 1..3 {
        let l = a[i][0] * i0;
        a[i][1] -= l * a[0][1];
        a[i][2] -= l * a[0][2];
        b[i] -= l * b[0];
    }
    // Column 1.
    if abs1(a[2][1]) > abs1(a[1][1]) {
        a.swap(1, 2);
        b.swap(1, 2);
    }
    let i1 = recip(a[1][1]).ok_or(singular.clone())?;
    let l = a[2][1] * i1;
    a[2][2] -= l * a[1][2];
    b[2] -= l * b[1];
    // Back substitution with the pivot reciprocals (one real division each).
    let i2 = recip(a[2][2]).ok_or(singular)?;
    let x2 = b[2] * i2;
    let x1 = (b[1] - a[1][2] * x2) * i1;
    let x0 = (b[0] - a[0][1] * x1 - a[0][2] * x2) * i0;
    checked(&a0, &b0, [x0, x1, x2])
}

/// 1/z, or `None` when z is zero or not finite.
#[inline]
fn recip(z: c64) -> Option<c64> {
    let n2 = z.re * z.re + z.im * z.im;
    if n2 == 0.0 || !n2.is_finite() {
        return None;
    }
    let s = 1.0 / n2;
    Some(c64::new(z.re * s, -z.im * s))
}
