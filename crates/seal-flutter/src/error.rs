//! The one error type the command line reports: a single line, exit code 2.

use seal_flow::ParamError;
use std::fmt;

/// A user-facing error: one line that names the argument, field or file
/// and, for a value, its valid range. The CLI prints it and exits with 2.
///
/// Where the error is about one input of a case (a field as the file names
/// it, `[operating] pe`, `[[modes]] entry 2 frequency`; a mode's check; a
/// mode's solve) it says so apart from the message ([`UserError::subject`]):
/// the typed reason a Monte Carlo sample that left the model is counted by.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}", one_line(&self.message))]
pub struct UserError {
    message: String,
    subject: Option<String>,
}

/// Never more than one line, whatever a dependency's message holds.
fn one_line(msg: &str) -> String {
    msg.split_whitespace().collect::<Vec<_>>().join(" ")
}

impl UserError {
    /// An error from a message.
    pub fn new(msg: impl Into<String>) -> Self {
        Self { message: msg.into(), subject: None }
    }

    /// The same error about `subject`: the field, check or solve it names
    /// (`[operating] pe`, `mode: frequency out of range`, `a mode's solve`).
    #[must_use]
    pub fn about(mut self, subject: impl Into<String>) -> Self {
        self.subject = Some(subject.into());
        self
    }

    /// What the error is about, where it is about one input of a case.
    pub fn subject(&self) -> Option<&str> {
        self.subject.as_deref()
    }

    /// The message as it was made (the `Display` form is it on one line).
    pub fn message(&self) -> &str {
        &self.message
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
            Some(p) => {
                let field = label(p.name);
                Self::new(param_message(&field, p)).about(field)
            }
            None => Self::new(e.to_string()),
        }
    }

    /// This error's message and subject behind `prefix` (the file's name:
    /// `"case.toml: "`), the subject kept.
    #[must_use]
    pub fn prefixed(self, prefix: &str) -> Self {
        Self { message: format!("{prefix}{}", self.message), subject: self.subject }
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
