//! # seal-compare: the numeric solve cross-checks the closed forms
//!
//! The layer at the centre of the design: it evaluates the direct faer solve
//! of the 3×3 harmonic system (seal-linear) and the closed forms
//! (seal-analytic) on one documented [`Grid`], and renders what it finds as
//! fixed-format text tables that the tests keep as reviewed insta
//! snapshots:
//!
//! - [`cross_check`]: the solve against the exact higher-order, CV and
//!   isothermal closed forms (asserted to [`CROSS_CHECK_RTOL`]);
//! - [`eq29_report`]: where and by how much Eq. 29 as printed departs from
//!   the solve, per Ω decade and St band, and where its stability verdict
//!   differs;
//! - [`eq35_report`]: Eq. 35 as printed against the St → ∞ limit of the solve;
//! - [`claims_report`]: every check of docs/theory.md §6 with the paper's value,
//!   the computed value and a verdict;
//! - [`multi_fin_equivalence_report`], [`fin_count_report`]: the N-fin
//!   solver at N = 2 against the two-fin model, and the paper seal with N fins;
//! - [`transient_report`]: the nonlinear time-domain W against the linear W
//!   of the HO, CV and isothermal models (docs/theory.md §7);
//! - [`swirl`]: with cavity swirl, the solve against the closed forms at
//!   signed (Ω_f, σ_f) and the nonlinear W against the Doppler-shifted
//!   linear W (docs/theory.md §9);
//! - [`drawing_table`]: the nonlinear run with the drawing's instantaneous
//!   effective gaps against the κ-forced linear W (docs/theory.md §13);
//! - [`stepped_table`]: the nonlinear chained cavities of a stepped seal
//!   against the linear W of rigid motions by the chord rule (§14);
//! - [`honeycomb_table`]: the chained cavities with honeycomb cell gas
//!   against the linear W, and the closed forms with cells against the
//!   solve (§15).
//!
//! Everything here is deterministic: the same code gives the same bytes.

mod closed;
mod drawing;
mod grid;
mod honeycomb;
mod multi_fin;
mod proof;
mod stepped;
pub mod swirl;
mod transient;

pub use closed::{
    Agreement, Eq29Band, Eq29Flip, Eq35Row, cross_check, cross_check_report, eq29_bands, eq29_report, eq35_report,
    eq35_rows,
};
pub use drawing::{DrawingRow, drawing_rows, drawing_table};
use grid::solve_grid_point;
pub use grid::{Grid, GridPoint, closed_form, solve_hat};
pub use honeycomb::{HONEYCOMB_AMPLITUDES, HoneycombRow, cells_closed_form_deviation, honeycomb_rows, honeycomb_table};
use multi_fin::options_name;
pub use multi_fin::{ALL_OPTIONS, fin_count_report, multi_fin_equivalence, multi_fin_equivalence_report};
pub use proof::{PROOF_AMPLITUDES, PROOF_FINS, PROOF_NDS, ProofRow, proof_rows, proof_table};
pub use seal_paper::{Claim, claims, claims_report, paper_seal};
pub use stepped::{SteppedRow, stepped_rows, stepped_table};
pub use transient::{TRANSIENT_CASES, TransientRow, transient_report, transient_rows, transient_table};

/// The relative agreement the cross-check asserts between the faer solve and
/// the closed forms over the whole [`Grid`].
pub const CROSS_CHECK_RTOL: f64 = 1e-12;
