//! Labyrinths with N fins and N − 1 cavities (MODEL.md §8): one
//! block-tridiagonal complex system of 3(N − 1) unknowns, solved with faer.
//!
//! Unknowns per cavity k = 1..N−1, each normalised by the cavity's own
//! steady pressure and density: P_k, Rh_k, V_k. With Ω_k = ω ρ_k V_k/(γ ṁ),
//! g_j the log-slope of fin j, ã_j = (r − ξ_j)/H_j and F_v,k = (r − ξ̄_k)/s_k:
//!
//! ```text
//! mass k:     iγΩ_k Rh_k + iΩ_k σ V_k + (g_k + 1 + g_{k+1}) P_k − (1 + g_k) P_{k−1} − g_{k+1} P_{k+1}
//!                 = ã_k − ã_{k+1} − iγΩ_k F_v,k
//! energy k:   (1 + iΩ_k) P_k − (1 + iγΩ_k) Rh_k = P_{k−1} − Rh_{k−1}   (HO; CV P_k = γRh_k; isothermal P_k = Rh_k)
//! momentum k: σ P_k + V_k = 0                                          (exchange: (1 − i/(γΩ_k)) V_k)
//! ```
//!
//! with P_0 = P_N = Rh_0 = 0. The energy row's right side carries a cavity's
//! temperature perturbation into the next. The exit-temperature option adds
//! −(P_{j−1} − Rh_{j−1})/2 to fin j's flow perturbation.
//!
//! The matrix is banded (half-bandwidth 4 with the unknowns ordered by
//! cavity). Each V_k appears only in its own momentum row and mass row, so
//! it is eliminated exactly first (V_k = −σ P_k / c_k, a Schur complement on
//! a diagonal block); the remaining 2(N − 1) unknowns (P_k, Rh_k) are solved
//! by faer's dense partial-pivot LU, V_k is recovered, and the residual is
//! checked on the full 3(N − 1) system. The dense LU is O(N³): about 8 µs
//! per mode at N = 10 and 0.25 ms at N = 50 on this machine; beyond ~100
//! fins (~3 ms) a banded LU, O(N), would take over.

use crate::error::LinearError;
use crate::seal::Mode;
use crate::system::{Barotropy, Options, RESIDUAL_TOL, abs1};
use faer::{Mat, c64};
use seal_flow::param::check;
use seal_flow::{Gas, MultiFinState, OperatingPoint, ParamError, multi_fin};
use serde::Serialize;
use std::f64::consts::PI;

/// Validated N-fin geometry, metres.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MultiGeometry {
    /// Seal radius R, m.
    pub radius: f64,
    /// Fin pitch L (every cavity's length), m.
    pub pitch: f64,
    /// Cavity heights s_k, k = 1..N−1, m.
    pub heights: Vec<f64>,
    /// Effective gaps H_j = C_d·H, j = 1..N (fin 1 on the high-pressure side), m.
    pub gaps: Vec<f64>,
}

impl MultiGeometry {
    /// Validates the geometry: at least 2 fins, one height per cavity.
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `radius`, `pitch`, `heights` or `gaps`.
    pub fn new(radius: f64, pitch: f64, heights: Vec<f64>, gaps: Vec<f64>) -> Result<Self, LinearError> {
        let radius = check::positive("radius", radius)?;
        let pitch = check::positive("pitch", pitch)?;
        if gaps.len() < 2 {
            return Err(
                ParamError { name: "gaps", value: gaps.len() as f64, range: "a list of at least 2 fins" }.into()
            );
        }
        for &h in &gaps {
            check::positive("gaps", h)?;
        }
        if heights.len() != gaps.len() - 1 {
            return Err(ParamError {
                name: "heights",
                value: heights.len() as f64,
                range: "one height per cavity (one fewer than gaps)",
            }
            .into());
        }
        for &s in &heights {
            check::positive("heights", s)?;
        }
        Ok(Self { radius, pitch, heights, gaps })
    }

    /// Number of fins N.
    pub fn fins(&self) -> usize {
        self.gaps.len()
    }

    /// Number of cavities N − 1.
    pub fn cavities(&self) -> usize {
        self.gaps.len() - 1
    }

    /// Position ξ_j of fin j (1-based) from the seal midpoint along the flow, m.
    pub fn fin_position(&self, j: usize) -> f64 {
        (j as f64 - 1.0 - 0.5 * (self.fins() as f64 - 1.0)) * self.pitch
    }

    /// Midpoint ξ̄_k of cavity k (1-based), m.
    pub fn cavity_midpoint(&self, k: usize) -> f64 {
        0.5 * (self.fin_position(k) + self.fin_position(k + 1))
    }

    /// Seal surface of one cavity S = 2πRL, m².
    pub fn surface(&self) -> f64 {
        2.0 * PI * self.radius * self.pitch
    }
}

/// An N-fin seal with its steady state solved.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MultiSeal {
    /// The gas.
    pub gas: Gas,
    /// The operating point.
    pub operating: OperatingPoint,
    /// The geometry.
    pub geometry: MultiGeometry,
    /// The non-dimensional steady state.
    pub state: MultiFinState,
    /// Cavity pressures p_k, Pa.
    pub cavity_pressures: Vec<f64>,
    /// Cavity densities ρ_k = p_k/(R_g T0), kg/m³.
    pub cavity_densities: Vec<f64>,
    /// Speed of sound, the same in every cavity (T0), m/s.
    pub a_c: f64,
    /// Leakage per unit circumferential length, kg/(s·m).
    pub m_dot_per_length: f64,
    /// Total leakage 2πR ṁ, kg/s.
    pub m_dot: f64,
}

/// The result of one mode of an N-fin seal.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MultiModeResult {
    /// The mode.
    pub mode: Mode,
    /// The barotropy.
    pub barotropy: Barotropy,
    /// Ω_k of each cavity.
    pub omega: Vec<f64>,
    /// St (`None` for ND = 0).
    pub st: Option<f64>,
    /// (P_k, Rh_k, V_k) per cavity, per unit Δθ.
    pub response: Vec<[c64; 3]>,
    /// Each cavity's work per cycle π S (r − ξ̄_k) p_k Δθ² Im(P_k), J.
    pub cavity_work: Vec<f64>,
    /// Total work per cycle, J (W > 0 unstable).
    pub work_per_cycle: f64,
    /// W < 0.
    pub stable: bool,
    /// ζ = −W/(2π I ω² Δθ²), `None` without the modal inertia.
    pub damping_ratio: Option<f64>,
    /// The normwise relative residual of the solve.
    pub residual: f64,
}

/// Reusable storage for N-fin solves (no allocation after the first solve
/// of a given size).
pub struct MultiWorkspace {
    a: Mat<c64>,
    red: Mat<c64>,
    red_rhs: Mat<c64>,
    red_x: Mat<c64>,
    lu: Mat<c64>,
    rhs: Mat<c64>,
    x: Mat<c64>,
    fwd: Vec<usize>,
    bwd: Vec<usize>,
    stack: faer::dyn_stack::MemBuffer,
    n: usize,
}

impl std::fmt::Debug for MultiWorkspace {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MultiWorkspace").field("n", &self.n).finish_non_exhaustive()
    }
}

impl Default for MultiWorkspace {
    fn default() -> Self {
        Self::new()
    }
}

impl MultiWorkspace {
    /// An empty workspace; it grows to the first system it solves.
    pub fn new() -> Self {
        Self {
            a: Mat::zeros(0, 0),
            red: Mat::zeros(0, 0),
            red_rhs: Mat::zeros(0, 1),
            red_x: Mat::zeros(0, 1),
            lu: Mat::zeros(0, 0),
            rhs: Mat::zeros(0, 1),
            x: Mat::zeros(0, 1),
            fwd: Vec::new(),
            bwd: Vec::new(),
            stack: faer::dyn_stack::MemBuffer::new(faer::dyn_stack::StackReq::EMPTY),
            n: 0,
        }
    }

    fn resize(&mut self, n: usize) {
        use faer::linalg::lu::partial_pivoting::{factor, solve};
        if self.n == n {
            self.a.fill(c64::new(0.0, 0.0));
            return;
        }
        let par = faer::Par::Seq;
        let m = 2 * n / 3;
        let req = factor::lu_in_place_scratch::<usize, c64>(m, m, par, Default::default())
            .or(solve::solve_in_place_scratch::<usize, c64>(m, 1, par));
        self.a = Mat::zeros(n, n);
        self.red = Mat::zeros(m, m);
        self.red_rhs = Mat::zeros(m, 1);
        self.red_x = Mat::zeros(m, 1);
        self.lu = Mat::zeros(m, m);
        self.rhs = Mat::zeros(n, 1);
        self.x = Mat::zeros(n, 1);
        self.fwd = vec![0; m];
        self.bwd = vec![0; m];
        self.stack = faer::dyn_stack::MemBuffer::new(req);
        self.n = n;
    }

    /// Eliminates the velocities, LU-solves the (P, Rh) system, recovers
    /// the velocities and checks the residual of the full system.
    fn solve(&mut self) -> Result<f64, LinearError> {
        use faer::linalg::lu::partial_pivoting::{factor, solve};
        use faer::{Conj, dyn_stack::MemStack, perm::PermRef};
        let par = faer::Par::Seq;
        let nc = self.n / 3;
        // Reduced system: unknown 2c ↔ P, 2c + 1 ↔ Rh of cavity c.
        self.red.fill(c64::new(0.0, 0.0));
        for c in 0..nc {
            for (row, red_row) in [(3 * c, 2 * c), (3 * c + 1, 2 * c + 1)] {
                let (lo, hi) = ((3 * c).saturating_sub(3), (3 * c + 5).min(self.n));
                for j in lo..hi {
                    if j % 3 != 2 {
                        self.red[(red_row, 2 * (j / 3) + j % 3)] = self.a[(row, j)];
                    } else {
                        // Only the cavity's own mass row holds its velocity.
                        debug_assert!(j == 3 * c + 2 && row == 3 * c || self.a[(row, j)] == c64::new(0.0, 0.0));
                    }
                }
                self.red_rhs[(red_row, 0)] = self.rhs[(row, 0)];
            }
            // Mass row c: A[p,v] V = A[p,v] (−A[v,p]/A[v,v]) P.
            let (p, v) = (3 * c, 3 * c + 2);
            let schur = -self.a[(p, v)] * self.a[(v, p)] / self.a[(v, v)];
            self.red[(2 * c, 2 * c)] += schur;
        }
        self.lu.copy_from(&self.red);
        self.red_x.copy_from(&self.red_rhs);
        let y = &mut self.red_x;
        factor::lu_in_place(
            self.lu.as_mut(),
            &mut self.fwd,
            &mut self.bwd,
            par,
            MemStack::new(&mut self.stack),
            Default::default(),
        );
        let perm = PermRef::new_checked(&self.fwd, &self.bwd, 2 * nc);
        solve::solve_in_place_with_conj(
            self.lu.as_ref(),
            self.lu.as_ref(),
            perm,
            Conj::No,
            y.as_mut(),
            par,
            MemStack::new(&mut self.stack),
        );
        for c in 0..nc {
            let (p, v) = (3 * c, 3 * c + 2);
            self.x[(p, 0)] = y[(2 * c, 0)];
            self.x[(p + 1, 0)] = y[(2 * c + 1, 0)];
            self.x[(v, 0)] = -self.a[(v, p)] * y[(2 * c, 0)] / self.a[(v, v)];
        }
        let n = self.n;
        let mut xn = 0.0f64;
        for i in 0..n {
            let z = self.x[(i, 0)];
            if !(z.re.is_finite() && z.im.is_finite()) {
                return Err(LinearError::Singular { residual: f64::INFINITY });
            }
            xn = xn.max(abs1(z));
        }
        let (mut rn, mut an, mut bn) = (0.0f64, 0.0f64, 0.0f64);
        for i in 0..n {
            // The matrix is banded: only |i − j| ≤ 4 can be non-zero.
            let (lo, hi) = (i.saturating_sub(4), (i + 5).min(n));
            let mut r = -self.rhs[(i, 0)];
            let mut row = 0.0;
            for j in lo..hi {
                let aij = self.a[(i, j)];
                r += aij * self.x[(j, 0)];
                row += abs1(aij);
            }
            rn = rn.max(abs1(r));
            an = an.max(row);
            bn = bn.max(abs1(self.rhs[(i, 0)]));
        }
        let scale = an * xn + bn;
        let residual = if scale == 0.0 { 0.0 } else { rn / scale };
        if residual.is_nan() || residual > RESIDUAL_TOL {
            return Err(LinearError::Singular { residual });
        }
        Ok(residual)
    }
}

impl MultiSeal {
    /// Builds the seal and solves its N-fin steady state.
    ///
    /// # Errors
    /// [`LinearError::Flow`] from the steady state.
    pub fn new(gas: Gas, operating: OperatingPoint, geometry: MultiGeometry) -> Result<Self, LinearError> {
        let state = multi_fin(gas.orifice(), operating.pi_t(), &geometry.gaps)?;
        let rt0 = gas.r_gas() * operating.t0;
        let cavity_pressures: Vec<f64> = state.cavity_pressures.iter().map(|p| p * operating.p0).collect();
        let cavity_densities = cavity_pressures.iter().map(|p| p / rt0).collect();
        let m_dot_per_length = state.m_dot_scaled * operating.p0 / rt0.sqrt();
        Ok(Self {
            a_c: gas.sound_speed(operating.t0),
            m_dot: 2.0 * PI * geometry.radius * m_dot_per_length,
            gas,
            operating,
            geometry,
            state,
            cavity_pressures,
            cavity_densities,
            m_dot_per_length,
        })
    }

    /// Ω_k of every cavity for angular frequency `w` (rad/s).
    pub fn omegas(&self, w: f64) -> Vec<f64> {
        let g = &self.geometry;
        (0..g.cavities())
            .map(|c| w * self.cavity_densities[c] * g.heights[c] * g.pitch / (self.gas.gamma() * self.m_dot_per_length))
            .collect()
    }

    /// Evaluates `mode` with a fresh workspace.
    ///
    /// # Errors
    /// [`LinearError::Singular`] for a singular system.
    pub fn evaluate(
        &self,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<MultiModeResult, LinearError> {
        self.evaluate_in(&mut MultiWorkspace::new(), mode, barotropy, options)
    }

    /// Evaluates `mode` in a reusable workspace.
    ///
    /// # Errors
    /// [`LinearError::Singular`] for a singular system.
    pub fn evaluate_in(
        &self,
        ws: &mut MultiWorkspace,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<MultiModeResult, LinearError> {
        let geo = &self.geometry;
        let nc = geo.cavities();
        let gamma = self.gas.gamma();
        let w = mode.omega();
        let omega = self.omegas(w);
        let nd = f64::from(mode.nodal_diameter);
        let st = (mode.nodal_diameter > 0).then(|| w * geo.radius / (nd * self.a_c));
        let sigma = st.map_or(0.0, |s| 1.0 / s);
        let r = mode.torsion_centre;
        let a_j: Vec<f64> = (1..=geo.fins()).map(|j| (r - geo.fin_position(j)) / geo.gaps[j - 1]).collect();
        let g = &self.state.g;
        ws.resize(3 * nc);
        let i = c64::new(0.0, 1.0);
        let re = |x: f64| c64::new(x, 0.0);
        let half = if options.exit_temperature { 0.5 } else { 0.0 };
        for c in 0..nc {
            let (p, rh, v) = (3 * c, 3 * c + 1, 3 * c + 2);
            let o = omega[c];
            let fv = (r - geo.cavity_midpoint(c + 1)) / geo.heights[c];
            // Mass.
            ws.a[(p, rh)] = i * (gamma * o) + re(half);
            ws.a[(p, v)] = i * (o * sigma);
            ws.a[(p, p)] = re(g[c] + 1.0 + g[c + 1] - half);
            if c > 0 {
                ws.a[(p, p - 3)] = re(-(1.0 + g[c]) + half);
                ws.a[(p, rh - 3)] = re(-half);
            }
            if c + 1 < nc {
                ws.a[(p, p + 3)] = re(-g[c + 1]);
            }
            ws.rhs[(p, 0)] = c64::new(a_j[c] - a_j[c + 1], -gamma * o * fv);
            // Energy (barotropy).
            match barotropy {
                Barotropy::HigherOrder => {
                    ws.a[(rh, p)] = c64::new(1.0, o);
                    ws.a[(rh, rh)] = c64::new(-1.0, -gamma * o);
                    if c > 0 {
                        ws.a[(rh, p - 3)] = re(-1.0);
                        ws.a[(rh, rh - 3)] = re(1.0);
                    }
                }
                Barotropy::Isentropic => {
                    ws.a[(rh, p)] = re(1.0);
                    ws.a[(rh, rh)] = re(-gamma);
                }
                Barotropy::Isothermal => {
                    ws.a[(rh, p)] = re(1.0);
                    ws.a[(rh, rh)] = re(-1.0);
                }
            }
            ws.rhs[(rh, 0)] = re(0.0);
            // Momentum.
            ws.a[(v, p)] = re(sigma);
            ws.a[(v, v)] = if options.throughflow_momentum { c64::new(1.0, -1.0 / (gamma * o)) } else { re(1.0) };
            ws.rhs[(v, 0)] = re(0.0);
        }
        let residual = ws.solve()?;
        let dtheta = mode.amplitude;
        let s = geo.surface();
        let response: Vec<[c64; 3]> =
            (0..nc).map(|c| [ws.x[(3 * c, 0)], ws.x[(3 * c + 1, 0)], ws.x[(3 * c + 2, 0)]]).collect();
        let cavity_work: Vec<f64> = (0..nc)
            .map(|c| {
                PI * s
                    * (r - geo.cavity_midpoint(c + 1))
                    * self.cavity_pressures[c]
                    * dtheta
                    * dtheta
                    * response[c][0].im
            })
            .collect();
        let work: f64 = cavity_work.iter().sum();
        if !work.is_finite() {
            return Err(ParamError {
                name: "case",
                value: work,
                range: "inputs whose work per cycle is representable",
            }
            .into());
        }
        let damping_ratio = mode.modal_inertia.map(|inertia| -work / (2.0 * PI * inertia * w * w * dtheta * dtheta));
        Ok(MultiModeResult {
            mode: *mode,
            barotropy,
            omega,
            st,
            response,
            cavity_work,
            work_per_cycle: work,
            stable: work < 0.0,
            damping_ratio,
            residual,
        })
    }
}
