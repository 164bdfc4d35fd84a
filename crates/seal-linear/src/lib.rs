//! # seal-linear: the harmonic system, solved numerically
//!
//! The numeric layer of seal-flutter. It assembles the linearised mass
//! (Eq. 18), energy (Eq. 13) and circumferential momentum (Eq. 21)
//! equations of the inter-fin cavity for a travelling wave
//! θ = Δθ sin(τ + z̃) as a 3×3 complex system in the pressure, density and
//! velocity amplitudes (docs/theory.md §3) and solves it directly:
//!
//! ```text
//! [ h′        iγΩ          iΩσ ] [P ]   [ F_a − iγΩ F_v ]
//! [ 1 + iΩ   −(1 + iγΩ)     0  ] [Rh] = [ 0             ]
//! [ σ         0             1  ] [V ]   [ 0             ]
//! ```
//!
//! Row 2 is the barotropy ([`Barotropy`]: higher-order, isentropic or
//! isothermal). [`Options`] switch on the first-order effects the paper
//! leaves out (exit temperature, docs/theory.md §3; through-flow momentum, §7);
//! both are off by default, so the default reproduces the paper.
//!
//! | item | what |
//! |---|---|
//! | [`SystemParams::assemble`] | A and b of docs/theory.md §3, per unit Δθ |
//! | [`solve_faer`] | faer partial-pivot LU (`Mat<c64>`), residual checked |
//! | [`FaerWorkspace`] | the same with reused storage |
//! | [`condition_number`], [`Response::p_error_bound`] | κ∞(A) and the error bound on P it gives: how many digits a solve can be trusted with |
//! | [`solve_nalgebra`] | nalgebra `Matrix3<Complex<f64>>`: closed-form inverse, its LU when the residual check rejects that; allocation-free |
//! | [`solve_fixed`] | partial-pivot elimination written out for 3×3 on register-held rows, residual checked: the hot path of dimensional maps (timings: README, Speed) |
//! | [`Labyrinth`], [`LabyrinthResult`] | the one seal type, N ≥ 2 fins and N − 1 cavities ([`MultiGeometry`]): the block-tridiagonal system of docs/theory.md §8, solved in O(N) (dense faer LU as its cross-check), a swirl per cavity (§9), any mode shape (§10), stepped fins (§14), W per cavity; two fins at one radius solved by the paper's closed form inside the same call (visible only as the optional groups ẽh′, p̂_c, W̃ on the result, [`Groups`]) |
//! | [`ModeSummary`], [`Labyrinth::summary_in`] | W, verdict and ζ alone: the N-fin elimination forward only, W folded in, with a backward-stability certificate per step (growth of the elimination) and the full solve where it fails |
//! | [`Mode`], [`Shape`], [`GeneralShape`] | signed ND, a rigid rotation or a general shape per unit modal amplitude (§10) |
//! | [`Honeycomb`], [`MultiGeometry::with_honeycomb`] | honeycomb cells in the land as a capacitance on each cavity (§15): the mass row gains i Ω_k (ω_land,k/ω)(γ/n) φ_k P_k |
//! | [`Verdict`] | stable, neutral or unstable against the work scale (§5) |
//! | [`Groups`], [`Labyrinth::groups`] | the paper's non-dimensional groups of a two-fin seal at one radius: Ω, St, k, F_a, F_v, ẽh′, ε (§2) |
//! | `MultiSeal`, `MultiModeResult` | deprecated aliases of [`Labyrinth`] and [`LabyrinthResult`] (one release) |
//! | `Seal`, `SealGeometry`, `ModeResult` | deprecated: the two-fin closed form as a type of its own (one release); [`Labyrinth`] takes it inside its solve |
//!
//! The solve is the reference the closed forms of `seal-analytic` are
//! checked against (to 1e-12 relative, in `seal-compare` and this crate's
//! tests), and it covers what has no closed form: unequal gaps with F_a = 0,
//! the options, any barotropy. Every solve is checked by its normwise
//! relative residual ([`RESIDUAL_TOL`]); a breakdown (zero pivot, overflow,
//! non-finite input) is an error ([`LinearError::Singular`]), never NaN.
//!
//! Work per cycle (docs/theory.md §5): W = π S r p_c Δθ² Im(P), S = 2πRL; W > 0 is
//! unstable. With equal gaps this is Eq. 33, W = π p_c δ² S L W̃/(|r| H h′).
//!
//! ```
//! use seal_linear::{Barotropy, Options, SystemParams, solve_faer, solve_nalgebra};
//! let p = SystemParams::from_hat(10.0, 0.5, -0.75, 2.5, 1.4, Barotropy::HigherOrder, Options::default()).unwrap();
//! let (a, b) = (solve_faer(&p).unwrap(), solve_nalgebra(&p).unwrap());
//! assert!((a.p - b.p).norm() < 1e-13 * a.p.norm());
//! assert!(a.residual < 1e-15);
//! ```

mod cavity;
mod critical;
mod error;
mod geometry;
mod honeycomb;
mod labyrinth;
mod mode;
mod rows;
mod solve;
mod system;
mod two_fin;
mod verdict;

pub use critical::{CRITICAL_SWIRL_MACH_MAX, CRITICAL_SWIRL_RTOL, CRITICAL_SWIRL_SCAN};
pub use error::LinearError;
pub use faer::c64;
pub use geometry::{Land, Motion, RADIAL_NORMAL_TOLERANCE, normal_faces_riser, unit_normal};
pub use honeycomb::{CELL_RATIO_MAX, CellProcess, Honeycomb};
pub use labyrinth::{Labyrinth, LabyrinthResult, ModeScalars, ModeSummary, MultiGeometry, MultiWorkspace};
#[allow(deprecated)]
pub use labyrinth::{MultiModeResult, MultiSeal};

pub use cavity::{Barotropy, Options};
pub use mode::{GeneralShape, Mode, Shape};
pub use two_fin::Groups;
pub use verdict::{NEUTRAL_RTOL, Verdict};

/// The paper's two-fin seal as a type of its own.
#[deprecated(
    since = "0.4.0",
    note = "the two-fin closed form is chosen inside the solve: build a `Labyrinth` (two gaps, one height); its result carries the groups"
)]
pub type Seal = two_fin::Seal;

/// The two-fin geometry of the deprecated [`Seal`].
#[deprecated(
    since = "0.4.0",
    note = "use `MultiGeometry::new(radius, pitch, vec![height], vec![gap_inlet, gap_exit])`"
)]
pub type SealGeometry = two_fin::SealGeometry;

/// The result of the deprecated [`Seal`].
#[deprecated(since = "0.4.0", note = "use `LabyrinthResult` (the groups, p̂_c and W̃ as options)")]
pub type ModeResult = two_fin::ModeResult;
pub use solve::{FaerWorkspace, RESIDUAL_TOL, Response, condition_number, solve_faer, solve_fixed, solve_nalgebra};
pub use system::SystemParams;

/// The examples of the crate's README, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
