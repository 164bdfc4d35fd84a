//! The one error type the command line reports: a single line, exit code 2.

use seal_flow::ParamError;
use std::fmt;

/// A user-facing error: one line that names the argument, field or file
/// and, for a value, its valid range. The CLI prints it and exits with 2.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}", one_line(.0))]
pub struct UserError(pub String);

/// Never more than one line, whatever a dependency's message holds.
fn one_line(msg: &str) -> String {
    msg.split_whitespace().collect::<Vec<_>>().join(" ")
}

impl UserError {
    /// An error from a message.
    pub fn new(msg: impl Into<String>) -> Self {
        Self(msg.into())
    }
}

/// A library layer's error: its message, and the offending input when it
/// is an input out of range. The one place where library errors become
/// user errors is [`UserError::from_library`].
pub trait LibraryError: fmt::Display {
    /// The input out of range, if that is the error.
    fn param(&self) -> Option<&ParamError>;
}

macro_rules! library_error {
    ($($t:ty),*) => {$(
        impl LibraryError for $t {
            fn param(&self) -> Option<&ParamError> {
                <$t>::param(self)
            }
        }
    )*};
}
library_error!(
    seal_flow::FlowError,
    seal_analytic::AnalyticError,
    seal_linear::LinearError,
    seal_transient::TransientError
);

impl UserError {
    /// A library error as the user sees it: an input out of range is named
    /// by `label(name)` (the flag `--pi-t`, the case field `[operating] pe`)
    /// with its value and range; any other error keeps the library's message.
    pub fn from_library(e: &impl LibraryError, label: impl Fn(&str) -> String) -> Self {
        match e.param() {
            Some(p) => Self::new(param_message(&label(p.name), p)),
            None => Self::new(e.to_string()),
        }
    }
}

/// A library error of a command-line argument: [`UserError::from_library`]
/// with the parameter named as its flag (`pi_t` → `--pi-t`), for `map_err`.
pub(crate) fn flag_err<E: LibraryError>(e: E) -> UserError {
    UserError::from_library(&e, flag)
}

/// Renders a [`ParamError`] with its name replaced by `label` (for example
/// `--pi-t` or `[operating] pe`).
pub fn param_message(label: &str, p: &ParamError) -> String {
    format!("{label} = {} is out of range: must be {}", seal_flow::param::show(p.value), p.range)
}

/// The command-line spelling of a library parameter name: `pi_t` → `--pi-t`.
pub fn flag(name: &str) -> String {
    format!("--{}", name.replace('_', "-"))
}

#[cfg(feature = "report")]
impl From<seal_plot::PlotError> for UserError {
    fn from(e: seal_plot::PlotError) -> Self {
        Self::new(format!("a figure cannot be drawn: {e}"))
    }
}
