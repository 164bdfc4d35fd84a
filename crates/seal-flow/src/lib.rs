//! # seal-flow: the steady flow of a labyrinth seal
//!
//! The first layer of seal-flutter. It models the quasi-steady flow through
//! the fins and the steady state of the inter-fin cavity, and supplies the
//! one number of the base flow that the flutter model needs: h′.
//!
//! | item | what | paper |
//! |---|---|---|
//! | [`Orifice::f`] | f(π, γ) = π^(−(γ+1)/(2γ)) √(2γ/(γ−1) (π^((γ−1)/γ) − 1)), capped at f_e | Eq. 3, Eq. 5 |
//! | [`Orifice::g`] | g(π) = d ln f / d ln π, zero when choked | linearisation of Eq. 4 |
//! | [`two_fin`] | π_s f(π_s) = (A2/A1) f(π_T/π_s); h′ = 1 + g(π_s) + g(π_c) | Eq. 4, Eq. 17 (App. A of ref. 1) |
//! | [`steady_seal`] | p_c, ρ_c, a_c, leakage from P0, T0, p_e and the gaps | docs/theory.md §1 |
//! | [`multi_fin`], [`SteadyLabyrinth`] | N fins: one flow through every fin, any fin choked; the dimensional state per cavity (two fins: the closed form as it is) | docs/theory.md §8, §14 |
//! | [`swirl::estimate_swirl`] | the steady cavity swirl from pre-swirl and rotor speed (Childs–Scharrer balance, Blasius shear) | docs/theory.md §9 |
//! | [`discharge::from_drawing`] | effective gaps H = C_d μ c from clearances and tip widths (Laby3 C_d, Vermes carry-over) and κ = d ln H/d ln c | docs/theory.md §13 |
//! | [`roots::brent`] | the bracketed root finder used by every layer | — |
//!
//! Validity: ideal gas, adiabatic seal (the cavity's total temperature is
//! T0), the inlet jet fully dissipated in the cavity (its total pressure
//! equals its static pressure), forward flow (P0 > p_e). Either fin may be
//! choked; with equal gaps and γ = 1.4 the exit chokes first, at π_T ≈ 2.3443.
//!
//! Every constructor validates its inputs ([`FlowError`], whose
//! [`ParamError`] names the parameter and its valid range): no `f64` input
//! makes this crate panic or return NaN.
//!
//! ```
//! use seal_flow::{Orifice, two_fin};
//! let air = Orifice::new(1.4).unwrap();
//! let s = two_fin(&air, 2.0, 1.0).unwrap();
//! assert!((s.pi_s - 1.230366).abs() < 1e-6);
//! assert!((s.h_prime - 2.87191).abs() < 1e-5);
//! ```

pub mod discharge;
mod error;
mod multi;
mod orifice;
pub mod param;
pub mod roots;
mod steady;
pub mod swirl;

pub use error::FlowError;
pub use multi::{MultiFinState, SteadyLabyrinth, multi_fin};

pub use orifice::Orifice;
pub use param::ParamError;
pub use steady::{
    AIR_GAMMA, AIR_R_GAS, Gas, OperatingPoint, STEADY_RTOL, SteadySeal, TwoFinState, representable, steady_seal,
    two_fin,
};

/// The examples of the crate's README, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
