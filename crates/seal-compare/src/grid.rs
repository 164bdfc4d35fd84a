//! The comparison grid and the two answers at one of its points: the faer
//! solve and the closed form.

use seal_analytic as an;
use seal_linear::{Barotropy, FaerWorkspace, LinearError, Options, SystemParams};

/// The comparison grid.
///
/// - Ω: 9 points per decade, log-spaced over [1e-2, 1e2] (37 values);
/// - St: 12 values log-spaced over [0.3, 10], and ∞ (ND = 0);
/// - ẽh′: −2 to 1 in steps of 0.25 (13 values);
/// - h′ ∈ {2.553, 2.872, 5, 20} (choked, π_T = 2, and two low π_T);
/// - γ ∈ {1.3, 1.4, 5/3}.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    omega: Vec<f64>,
    st: Vec<f64>,
    eh: Vec<f64>,
    h_prime: Vec<f64>,
    gamma: Vec<f64>,
}

impl Default for Grid {
    fn default() -> Self {
        let omega = (0..=36).map(|i| 10f64.powf(-2.0 + f64::from(i) / 9.0)).collect();
        let mut st: Vec<f64> = (0..12).map(|i| 0.3 * (10.0f64 / 0.3).powf(f64::from(i) / 11.0)).collect();
        st.push(f64::INFINITY);
        let eh = (0..=12).map(|i| -2.0 + 0.25 * f64::from(i)).collect();
        Self { omega, st, eh, h_prime: vec![2.553, 2.872, 5.0, 20.0], gamma: vec![1.3, 1.4, 5.0 / 3.0] }
    }
}

impl Grid {
    /// A custom grid; every value is validated as [`seal_analytic::Params::new`]
    /// validates it, so that every point of the grid can be solved.
    ///
    /// # Errors
    /// [`an::AnalyticError::Param`] naming the first axis that is empty
    /// (`omega`, `st`, `eh`, `h_prime` or `gamma`: at least one value each) or
    /// the first value out of its range.
    ///
    /// # Examples
    /// ```
    /// let g = seal_compare::Grid::new(vec![1.0, 10.0], vec![2.0, f64::INFINITY], vec![-0.5], vec![2.5], vec![1.4]).unwrap();
    /// assert_eq!(g.len(), 4);
    /// assert!(seal_compare::Grid::new(vec![0.0], vec![2.0], vec![-0.5], vec![2.5], vec![1.4]).is_err());
    /// assert!(seal_compare::Grid::new(vec![], vec![2.0], vec![-0.5], vec![2.5], vec![1.4]).is_err());
    /// ```
    pub fn new(
        omega: Vec<f64>,
        st: Vec<f64>,
        eh: Vec<f64>,
        h_prime: Vec<f64>,
        gamma: Vec<f64>,
    ) -> Result<Self, an::AnalyticError> {
        for (name, axis) in [("omega", &omega), ("st", &st), ("eh", &eh), ("h_prime", &h_prime), ("gamma", &gamma)] {
            if axis.is_empty() {
                return Err(seal_flow::ParamError { name, value: 0.0, range: "at least one value" }.into());
            }
        }
        let grid = Self { omega, st, eh, h_prime, gamma };
        for p in grid.points() {
            an::Params::new(p.omega, p.st, p.eh, p.h_prime, p.gamma)?;
        }
        Ok(grid)
    }

    /// Ω values.
    pub fn omega(&self) -> &[f64] {
        &self.omega
    }

    /// St values; `f64::INFINITY` is ND = 0.
    pub fn st(&self) -> &[f64] {
        &self.st
    }

    /// ẽh′ values.
    pub fn eh(&self) -> &[f64] {
        &self.eh
    }

    /// h′ values.
    pub fn h_prime(&self) -> &[f64] {
        &self.h_prime
    }

    /// γ values.
    pub fn gamma(&self) -> &[f64] {
        &self.gamma
    }
}

/// One grid point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridPoint {
    /// Ω.
    pub omega: f64,
    /// St (∞ for ND = 0).
    pub st: f64,
    /// ẽh′.
    pub eh: f64,
    /// h′.
    pub h_prime: f64,
    /// γ.
    pub gamma: f64,
}

impl GridPoint {
    /// σ = 1/St.
    pub fn sigma(&self) -> f64 {
        if self.st.is_infinite() { 0.0 } else { 1.0 / self.st }
    }
}

impl Grid {
    /// Every point, Ω-major.
    pub fn points(&self) -> impl Iterator<Item = GridPoint> + '_ {
        self.omega.iter().flat_map(move |&omega| {
            self.st.iter().flat_map(move |&st| {
                self.eh.iter().flat_map(move |&eh| {
                    self.h_prime.iter().flat_map(move |&h_prime| {
                        self.gamma.iter().map(move |&gamma| GridPoint { omega, st, eh, h_prime, gamma })
                    })
                })
            })
        })
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        self.omega.len() * self.st.len() * self.eh.len() * self.h_prime.len() * self.gamma.len()
    }

    /// Whether the grid has no point.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The hat pressure P̂ = (p̂_s, p̂_c) of the faer solve at a grid point.
///
/// # Errors
/// [`LinearError::Param`] for a point outside the validated ranges (a point
/// of a [`Grid`] never is); [`LinearError::Singular`] if the solve breaks down.
pub fn solve_hat(ws: &mut FaerWorkspace, b: Barotropy, p: &GridPoint) -> Result<(f64, f64), LinearError> {
    let sp = SystemParams::from_hat(p.omega, p.sigma(), p.eh, p.h_prime, p.gamma, b, Options::default())?;
    let x = ws.solve(&sp)?;
    // F_a = 1 in the hat form, so P̂ always exists.
    let ph = x.p_hat(&sp).unwrap_or(x.p);
    Ok((ph.re, ph.im))
}

/// The solve of a point of a validated [`Grid`]: every such point is valid
/// and the seal system with the default options is regular (Re of its Schur
/// complement exceeds h′ ≥ 1), so a failure here is a bug in seal-linear,
/// reported as a NaN that the reports print as `NaN` and the tests reject.
pub(crate) fn solve_grid_point(ws: &mut FaerWorkspace, b: Barotropy, p: &GridPoint) -> (f64, f64) {
    solve_hat(ws, b, p).unwrap_or((f64::NAN, f64::NAN))
}

/// The closed form (p̂_s, p̂_c) of a barotropy.
pub fn closed_form(b: Barotropy, p: &GridPoint) -> (f64, f64) {
    let (o, s, e, h, g) = (p.omega, p.sigma(), p.eh, p.h_prime, p.gamma);
    match b {
        Barotropy::HigherOrder => (an::p_hat_s_exact(o, s, e, h, g), an::p_hat_c_exact(o, s, e, h, g)),
        Barotropy::Isentropic => (an::p_hat_s_cv(o, s, e, h), an::p_hat_c_cv(o, s, e, h)),
        Barotropy::Isothermal => (an::p_hat_s_isothermal(o, s, e, h, g), an::p_hat_c_isothermal(o, s, e, h, g)),
    }
}
