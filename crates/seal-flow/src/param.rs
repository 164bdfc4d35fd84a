//! Validation of scalar inputs shared by every layer.
//!
//! Each layer has its own error enum; all of them carry a [`ParamError`] when a
//! caller's number is out of its physical range, so that a message always
//! names the parameter, the offending value and the valid range.

use std::fmt;

/// A parameter outside its valid range: the parameter's name, the value given
/// and the range it must lie in, in words ("finite and > 1").
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError {
    /// The parameter's name as the caller knows it (`"gamma"`, `"pi_t"`).
    pub name: &'static str,
    /// The value that was given.
    pub value: f64,
    /// The valid range, in words.
    pub range: &'static str,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {} is out of range: must be {}", self.name, show(self.value), self.range)
    }
}

/// A value as a message shows it: NaN is spelled out, never printed as `NaN`.
pub fn show(value: f64) -> String {
    if value.is_nan() { "not-a-number".to_owned() } else { value.to_string() }
}

impl std::error::Error for ParamError {}

/// Range checks used by the validated constructors.
pub mod check {
    use super::ParamError;

    /// `value` must be finite and strictly positive.
    ///
    /// # Errors
    /// [`ParamError`] naming `name` when `value` is NaN, infinite or ≤ 0.
    pub fn positive(name: &'static str, value: f64) -> Result<f64, ParamError> {
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(ParamError { name, value, range: "finite and > 0" })
        }
    }

    /// `value` must be finite and at least zero.
    ///
    /// # Errors
    /// [`ParamError`] naming `name` when `value` is NaN, infinite or < 0.
    pub fn non_negative(name: &'static str, value: f64) -> Result<f64, ParamError> {
        if value.is_finite() && value >= 0.0 {
            Ok(value)
        } else {
            Err(ParamError { name, value, range: "finite and >= 0" })
        }
    }

    /// `value` must be finite (any sign).
    ///
    /// # Errors
    /// [`ParamError`] naming `name` when `value` is NaN or infinite.
    pub fn finite(name: &'static str, value: f64) -> Result<f64, ParamError> {
        if value.is_finite() { Ok(value) } else { Err(ParamError { name, value, range: "finite" }) }
    }

    /// `value` must be finite and strictly greater than `bound`; `range` is the
    /// same condition in words for the message.
    ///
    /// # Errors
    /// [`ParamError`] naming `name` when the condition fails.
    pub fn greater_than(name: &'static str, value: f64, bound: f64, range: &'static str) -> Result<f64, ParamError> {
        if value.is_finite() && value > bound { Ok(value) } else { Err(ParamError { name, value, range }) }
    }

    /// `value` must be finite and at least `bound`.
    ///
    /// # Errors
    /// [`ParamError`] naming `name` when the condition fails.
    pub fn at_least(name: &'static str, value: f64, bound: f64, range: &'static str) -> Result<f64, ParamError> {
        if value.is_finite() && value >= bound { Ok(value) } else { Err(ParamError { name, value, range }) }
    }
}
