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

/// A value as a message shows it: NaN is spelled out, never printed as `NaN`;
/// magnitudes below 1e-4 or from 1e16 up in exponent form (`1e-300`, not
/// three hundred digits), the rest as given (`0.5`, `100000`).
pub fn show(value: f64) -> String {
    let plain = value == 0.0 || value.is_infinite() || (1e-4..1e16).contains(&value.abs());
    if value.is_nan() {
        "not-a-number".to_owned()
    } else if plain {
        value.to_string()
    } else {
        format!("{value:e}")
    }
}

/// A derived value as a message or warning shows it: `digits` significant
/// digits, trailing zeros dropped (`5.000000000000001` → `5`,
/// `104.16568532871081` → `104.17` with 5), NaN spelled out; exponent form
/// where [`show`] uses it.
pub fn show_digits(value: f64, digits: usize) -> String {
    if !value.is_finite() || value == 0.0 {
        return show(value);
    }
    let digits = digits.max(1);
    // Round to the digits in exponent form, then print as `show` would.
    let rounded: f64 = format!("{:.*e}", digits - 1, value).parse().unwrap_or(value);
    show(rounded)
}

impl std::error::Error for ParamError {}

/// The smallest heat-capacity ratio accepted, 1 + 1e-6: down to it the
/// orifice function, h′ and the work per cycle are computed without
/// cancellation (the γ − 1 differences are taken with `exp_m1`/`ln_1p`) and
/// vary smoothly toward the γ → 1 limit (tested); closer to 1 the model
/// itself (an ideal gas with cp/cv → 1) has no physical meaning.
pub const GAMMA_MIN: f64 = 1.0 + 1e-6;
/// The largest heat-capacity ratio accepted, 10: no ideal gas exceeds 5/3
/// (monatomic), and the choking ratio π* = ((γ+1)/2)^(γ/(γ−1)) stays below
/// 7 up to here, well inside the steady solver's brackets.
pub const GAMMA_MAX: f64 = 10.0;

/// The smallest effective area (gap) ratio between two fins accepted, 1e-4:
/// from 1e-4 to 1e4 the two-fin steady state is solved for every π_T from
/// one ulp above 1 (it is solved in ln π, which does not cancel) to 1e6
/// (tested on a dense grid); beyond, the throttling of one fin underflows double
/// precision, and fins whose gaps differ by 10⁴ are no labyrinth.
pub const AREA_RATIO_MIN: f64 = 1e-4;
/// The largest effective area (gap) ratio accepted, 1e4.
pub const AREA_RATIO_MAX: f64 = 1e4;

/// Range checks used by the validated constructors.
pub mod check {
    use super::{GAMMA_MAX, GAMMA_MIN, ParamError};

    /// The heat-capacity ratio γ: finite, from [`GAMMA_MIN`] to
    /// [`GAMMA_MAX`]. The one policy for γ of every layer and command.
    ///
    /// # Errors
    /// [`ParamError`] naming `gamma`.
    #[inline]
    pub fn gamma(value: f64) -> Result<f64, ParamError> {
        if value.is_finite() && (GAMMA_MIN..=GAMMA_MAX).contains(&value) {
            Ok(value)
        } else {
            Err(ParamError { name: "gamma", value, range: "finite, from 1 + 1e-6 to 10 (5/3 for a monatomic gas)" })
        }
    }

    /// An effective area ratio `name` (A2/A1, or the ratio of two fins'
    /// gaps): finite, from [`super::AREA_RATIO_MIN`] to [`super::AREA_RATIO_MAX`].
    ///
    /// # Errors
    /// [`ParamError`] naming `name`.
    pub fn area_ratio(name: &'static str, value: f64) -> Result<f64, ParamError> {
        if value.is_finite() && (super::AREA_RATIO_MIN..=super::AREA_RATIO_MAX).contains(&value) {
            Ok(value)
        } else {
            Err(ParamError { name, value, range: "finite, from 1e-4 to 1e4 (gaps within a factor 10^4 of each other)" })
        }
    }

    /// `value` must be finite and strictly positive.
    ///
    /// # Errors
    /// [`ParamError`] naming `name` when `value` is NaN, infinite or ≤ 0.
    #[inline]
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

    /// A list `name` must hold `want` values; `range` says how many in words.
    ///
    /// # Errors
    /// [`ParamError`] naming `name`, its value the length given.
    #[inline]
    pub fn count(name: &'static str, len: usize, want: usize, range: &'static str) -> Result<(), ParamError> {
        if len == want { Ok(()) } else { Err(ParamError { name, value: len as f64, range }) }
    }

    /// `value` must be finite (any sign).
    ///
    /// # Errors
    /// [`ParamError`] naming `name` when `value` is NaN or infinite.
    #[inline]
    pub fn finite(name: &'static str, value: f64) -> Result<f64, ParamError> {
        if value.is_finite() { Ok(value) } else { Err(ParamError { name, value, range: "finite" }) }
    }

    /// `value` must be finite and strictly greater than `bound`; `range` is the
    /// same condition in words for the message.
    ///
    /// # Errors
    /// [`ParamError`] naming `name` when the condition fails.
    #[inline]
    pub fn greater_than(name: &'static str, value: f64, bound: f64, range: &'static str) -> Result<f64, ParamError> {
        if value.is_finite() && value > bound { Ok(value) } else { Err(ParamError { name, value, range }) }
    }

    /// `value` must be finite and at least `bound`.
    ///
    /// # Errors
    /// [`ParamError`] naming `name` when the condition fails.
    #[inline]
    pub fn at_least(name: &'static str, value: f64, bound: f64, range: &'static str) -> Result<f64, ParamError> {
        if value.is_finite() && value >= bound { Ok(value) } else { Err(ParamError { name, value, range }) }
    }
}

#[cfg(test)]
mod tests {
    use super::show;

    #[test]
    fn values_are_shown_short_and_never_as_nan() {
        assert_eq!(show(f64::NAN), "not-a-number");
        assert_eq!(show(0.5), "0.5");
        assert_eq!(show(-2.0), "-2");
        assert_eq!(show(100000.0), "100000");
        assert_eq!(show(0.0), "0");
        assert_eq!(show(f64::INFINITY), "inf");
        assert_eq!(show(f64::NEG_INFINITY), "-inf");
        assert_eq!(show(1e-300), "1e-300");
        assert_eq!(show(-3.5e-7), "-3.5e-7");
        assert_eq!(show(2e300), "2e300");
        assert_eq!(show(1e-4), "0.0001");
    }

    #[test]
    fn a_list_of_the_wrong_length_is_named_with_its_length() {
        use super::check::count;
        assert_eq!(count("heights", 3, 3, "one per cavity"), Ok(()));
        let e = count("heights", 2, 3, "one per cavity").unwrap_err();
        assert_eq!((e.name, e.value, e.range), ("heights", 2.0, "one per cavity"));
        assert_eq!(count("gaps", 0, 1, "one per fin").unwrap_err().value, 0.0);
    }
}
