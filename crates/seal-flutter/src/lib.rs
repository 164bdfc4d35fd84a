//! # seal-flutter: labyrinth-seal flutter prediction
//!
//! The umbrella of the seal-flutter workspace and the `seal-flutter`
//! command-line tool. It re-exports each layer, so a user can depend on
//! this crate alone, or on one layer:
//!
//! | module | crate | what it models |
//! |---|---|---|
//! | [`flow`] | seal-flow | orifice function, steady state, h′ (Eqs. 3–5, 17) |
//! | [`analytic`] | seal-analytic | closed forms and stability limits (Eqs. 29–37) |
//! | [`linear`] | seal-linear | the 3×3 harmonic system (faer), the dimensional seal (Eqs. 13, 18, 21, 32–33) |
//! | [`transient`] | seal-transient | the nonlinear cavity equations in time, validating the linear layer (docs/theory.md §7) |
//! | [`calibration`] | seal-calibrate | effective gaps and C_d fitted to measured pressures and leakage (docs/theory.md §16) |
//!
//! and adds what an engineer's job needs: [`case`] files, every mode's
//! [`evaluation`] and the [`ranking`] of the least stable, the [`run`]
//! report, the one stability [`decision`] every output tells, and
//! streamed [`map`]s; with the `report` feature `calibrate` (a
//! case matched to a data file); with the `report` feature SVG plots and
//! the HTML design-review report (the `report` module), and with
//! the `cli` feature (on by default, required by the binary, and implying
//! `report`) the command line itself (`cli`). The paper's reproduction (tables, figures, claims) is the
//! separate `seal-paper` crate, and the cross-checks are `seal-compare`: the
//! product carries neither.

pub use seal_analytic as analytic;
pub use seal_calibrate as calibration;
pub use seal_flow as flow;
pub use seal_linear as linear;
pub use seal_transient as transient;

#[cfg(feature = "report")]
pub mod calibrate;
pub mod case;
#[cfg(feature = "cli")]
pub mod cli;
pub mod critical;
pub mod decision;
pub mod documents;
pub mod error;
pub mod evaluation;
pub mod fe;
pub mod honeycomb;
pub mod map;
pub mod nonlinear;
pub mod output;
pub mod point;
pub mod ranking;
#[cfg(feature = "report")]
pub use seal_plot as plot;
#[cfg(feature = "report")]
pub mod report;
pub mod run;
pub mod screen;
pub mod study;
pub mod sweep;
pub mod swirl;
pub mod uncertainty;
pub mod validity;

pub use error::UserError;

/// The examples of the crate's README, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
