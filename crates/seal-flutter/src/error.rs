//! The one error type the command line reports: a single line, exit code 2.

use seal_flow::ParamError;
use std::fmt;

/// A user-facing error: one line that names the argument, field or file
/// and, for a value, its valid range. The CLI prints it and exits with 2.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UserError(pub String);

impl fmt::Display for UserError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Never more than one line, whatever a dependency's message holds.
        let one_line: String = self.0.split_whitespace().collect::<Vec<_>>().join(" ");
        f.write_str(&one_line)
    }
}

impl std::error::Error for UserError {}

impl UserError {
    /// An error from a message.
    pub fn new(msg: impl Into<String>) -> Self {
        Self(msg.into())
    }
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

#[cfg(feature = "cli")]
impl From<seal_plot::PlotError> for UserError {
    fn from(e: seal_plot::PlotError) -> Self {
        Self::new(format!("--svg: {e}"))
    }
}
