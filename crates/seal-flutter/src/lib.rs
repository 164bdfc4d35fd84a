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
//! | [`compare`] | seal-compare | the cross-check of the solve against the closed forms |
//! | [`transient`] | seal-transient | the nonlinear cavity equations in time, validating the linear layer (MODEL.md §7) |
//!
//! and adds what the command line needs: [`case`] files, the [`run`] report,
//! streamed [`map`]s, SVG [`plot`]s, the [`reference`](mod@reference) tables of
//! `cargo xtask tables`, and the [`cli`] itself.

pub use seal_analytic as analytic;
pub use seal_compare as compare;
pub use seal_flow as flow;
pub use seal_linear as linear;
pub use seal_transient as transient;

pub mod case;
pub mod cli;
pub mod error;
pub mod map;
pub mod plot;
pub mod reference;
pub mod run;

pub use error::UserError;
