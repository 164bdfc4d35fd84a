//! One study of a case beside its nominal run (issue 40): the `[sweep]`
//! operating line and the Monte Carlo of `[uncertainty]`, evaluated in one
//! call, and the `run --json` document with both sections; the command
//! line and Python make this call and render what it returns.

use crate::case::{Case, CaseFile};
use crate::error::UserError;
use crate::run::RunResult;
use crate::sweep::Sweep;
use crate::uncertainty::Uncertainty;
use serde_json::Value;

/// What a study evaluates beside the nominal run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Request<'a> {
    /// Monte Carlo samples of `[uncertainty]` (none: no Monte Carlo).
    pub samples: Option<usize>,
    /// Its seed.
    pub seed: u64,
    /// How the caller names the samples in a message (`--samples`,
    /// `samples`).
    pub samples_name: &'a str,
}

/// The sections beside the nominal run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Beside {
    /// The `[sweep]` operating line, when the case file has one.
    pub sweep: Option<Sweep>,
    /// The Monte Carlo, when samples were asked for.
    pub uncertainty: Option<Uncertainty>,
}

/// The `[sweep]` of `file` (named `source`) and, with `request.samples`,
/// the Monte Carlo of its `[uncertainty]` (`tick` is called with the
/// samples done, for a progress bar). Without a file (standard input) there
/// is neither, and samples are refused.
///
/// # Errors
/// A section that cannot be evaluated, or samples without an
/// `[uncertainty]` section (or without a file).
pub fn beside(
    file: Option<(&CaseFile, &str)>,
    request: &Request<'_>,
    tick: &(dyn Fn(usize) + Sync),
) -> Result<Beside, UserError> {
    let sweep = match file {
        Some((f, source)) => f.sweep.as_ref().map(|sec| crate::sweep::evaluate(f, sec, source)).transpose()?,
        None => None,
    };
    let uncertainty = match request.samples {
        None => None,
        Some(n) => {
            let Some((f, source)) = file else {
                return Err(UserError::new(format!("{} needs a case file, not standard input", request.samples_name)));
            };
            let section = f.uncertainty.clone().ok_or_else(|| {
                UserError::new(format!(
                    "{source}: {} needs an [uncertainty] section (see the README, Screening an engine)",
                    request.samples_name
                ))
            })?;
            Some(crate::uncertainty::monte_carlo(f, &section, source, n, request.seed, tick)?)
        }
    };
    Ok(Beside { sweep, uncertainty })
}

impl Beside {
    /// The JSON sections of `run --json` beside the run's own:
    /// `uncertainty` and `sweep`, where evaluated.
    ///
    /// # Errors
    /// A section serde cannot write (not expected: finite numbers only).
    pub fn json_sections(&self) -> Result<Vec<(&'static str, Value)>, UserError> {
        let value = |v: serde_json::Result<Value>| v.map_err(|e| UserError::new(e.to_string()));
        let mut out = Vec::new();
        if let Some(u) = &self.uncertainty {
            out.push(("uncertainty", value(serde_json::to_value(u))?));
        }
        if let Some(sw) = &self.sweep {
            out.push(("sweep", value(serde_json::to_value(sw))?));
        }
        Ok(out)
    }

    /// What the decision takes from these sections (the operating line's
    /// worst point, P(any mode unstable), the sensitivity lever).
    pub fn decision(&self, case: &Case) -> crate::decision::Beside {
        crate::decision::Beside::of(case, self.sweep.as_ref(), self.uncertainty.as_ref())
    }

    /// The `run --json` document of `case`'s nominal run `main` with these
    /// sections and the decision they inform.
    ///
    /// # Errors
    /// As [`Beside::json_sections`].
    pub fn document(&self, case: &Case, main: &RunResult) -> Result<Value, UserError> {
        let mut doc = crate::run::to_json_beside(case, main, &self.decision(case));
        for (key, v) in self.json_sections()? {
            doc[key] = v;
        }
        Ok(doc)
    }
}
