//! `seal-flutter critical`: its arguments and its rendering.

use crate::cli::{ModelArg, analytic_err};
use crate::error::UserError;
use crate::output::emit;
use crate::run::digits;
use clap::Args;
use seal_analytic::{Model, Params};
use seal_flow::param::show;
use std::io::Write;

/// `critical`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub(crate) struct CriticalArgs {
    /// Non-dimensional torsion centre e h' (not with --zero-nd).
    #[arg(
        long,
        value_name = "E",
        allow_hyphen_values = true,
        required_unless_present = "zero_nd",
        conflicts_with = "zero_nd"
    )]
    pub(crate) eh: Option<f64>,
    /// h' (>= 1).
    #[arg(long = "h-prime", value_name = "H")]
    pub(crate) h_prime: f64,
    /// Omega fixed (explicit critical St).
    #[arg(long, value_name = "W", conflicts_with = "k")]
    pub(crate) omega: Option<f64>,
    /// k = Omega/St fixed (implicit, Eq. 37; every root in St 1e-3..1e3).
    #[arg(long, value_name = "K")]
    pub(crate) k: Option<f64>,
    /// The ND = 0 critical e h' at --omega instead.
    #[arg(long = "zero-nd")]
    pub(crate) zero_nd: bool,
    /// Heat-capacity ratio (> 1).
    #[arg(long, default_value_t = 1.4)]
    pub(crate) gamma: f64,
    /// Model.
    #[arg(long, value_enum, default_value_t = ModelArg::Ho)]
    pub(crate) model: ModelArg,
    /// Print one JSON object.
    #[arg(long)]
    pub(crate) json: bool,
}

pub(super) fn cmd_critical(a: &CriticalArgs, out: &mut dyn Write) -> Result<(), UserError> {
    let model: Model = a.model.into();
    if a.zero_nd {
        let omega = a.omega.ok_or_else(|| UserError::new("--zero-nd needs --omega W (> 0)"))?;
        if a.k.is_some() {
            return Err(UserError::new("--zero-nd takes --omega, not --k (k = Omega/St is 0 at ND = 0)"));
        }
        let e = seal_analytic::eh_critical_zero_nd(model, omega, a.h_prime, a.gamma).map_err(analytic_err)?;
        let text = if a.json {
            crate::documents::to_line(&crate::documents::ZeroNdCriticalJson {
                model: model.name(),
                omega,
                h_prime: a.h_prime,
                gamma: a.gamma,
                eh_critical: e,
            })?
        } else {
            format!(
                "ND = 0 critical e h' ({}, Omega = {}, h' = {}): {}\n  unstable for {} < e h' < 0; stable otherwise\n",
                model.name(),
                show(omega),
                show(a.h_prime),
                digits(e, 9),
                digits(e, 6)
            )
        };
        return emit(out, &text);
    }
    let eh = a.eh.ok_or_else(|| UserError::new("--eh E is required (or --zero-nd)"))?;
    let eh_max = crate::map::EH_RANGE_MAX;
    if !(eh.is_finite() && eh.abs() <= eh_max) {
        return Err(UserError::new(format!(
            "--eh = {} is out of range: must be finite with |e h'| <= {eh_max:e} (as for map --eh-range; beyond it the torsion centre zeroes the gap forcing)",
            show(eh)
        )));
    }
    let (roots, what) = match (a.omega, a.k) {
        (Some(o), None) => {
            (seal_analytic::st_critical_fixed_omega(model, o, eh, a.h_prime, a.gamma), format!("Omega = {}", show(o)))
        }
        (None, Some(k)) => (
            seal_analytic::st_critical_fixed_k(model, k, eh, a.h_prime, a.gamma),
            format!("k = Omega/St = {}", show(k)),
        ),
        _ => return Err(UserError::new("give exactly one of --omega W or --k K")),
    };
    let roots = if eh == 0.0 { Vec::new() } else { roots.map_err(analytic_err)? };
    // The unstable St intervals, from the sign of W~ at a point inside each
    // interval between the roots (always right, whatever the model and form).
    let mut unstable: Vec<(f64, f64)> = Vec::new();
    if eh != 0.0 {
        let mut edges = vec![0.0];
        edges.extend(&roots);
        edges.push(f64::INFINITY);
        for w in edges.windows(2) {
            let st = match (w[0] == 0.0, w[1].is_infinite()) {
                (true, true) => 1.0,
                (true, false) => 0.5 * w[1],
                (false, true) => 2.0 * w[0],
                (false, false) => (w[0] * w[1]).sqrt(),
            };
            let omega = a.omega.unwrap_or_else(|| a.k.unwrap_or(1.0) * st);
            let pt = Params::new(omega, st, eh, a.h_prime, a.gamma)
                .and_then(|p| seal_analytic::evaluate(model, &p))
                .map_err(analytic_err)?;
            if pt.w_tilde > 0.0 {
                unstable.push((w[0], w[1]));
            }
        }
    }
    let text = if a.json {
        crate::documents::to_line(&crate::documents::CriticalJson {
            model: model.name(),
            eh,
            h_prime: a.h_prime,
            gamma: a.gamma,
            omega: a.omega,
            k: a.k,
            st_critical: roots.clone(),
            unstable_st: unstable.iter().map(|&(lo, hi)| [Some(lo), hi.is_finite().then_some(hi)]).collect(),
        })?
    } else {
        let list = if eh == 0.0 {
            "none (W~ = 0 at every St)".to_owned()
        } else if roots.is_empty() {
            "none (no sign change of W~)".to_owned()
        } else {
            roots.iter().map(|&r| digits(r, 9)).collect::<Vec<_>>().join(", ")
        };
        let side = if eh == 0.0 {
            "e h' = 0 (torsion centre at the cavity midpoint): W~ = 0 at every St, neutral".to_owned()
        } else if unstable.is_empty() {
            "stable at every St".to_owned()
        } else {
            let parts: Vec<String> = unstable
                .iter()
                .map(|&(lo, hi)| match (lo == 0.0, hi.is_infinite()) {
                    (true, true) => "every St".to_owned(),
                    (true, false) => format!("St < {}", digits(hi, 6)),
                    (false, true) => format!("St > {}", digits(lo, 6)),
                    (false, false) => format!("{} < St < {} (between the two roots)", digits(lo, 6), digits(hi, 6)),
                })
                .collect();
            format!("unstable for {}; stable elsewhere", parts.join(" and "))
        };
        format!(
            "critical St ({}, {what}, e h' = {}, h' = {}): {list}\n  {side}\n",
            model.name(),
            show(eh),
            show(a.h_prime)
        )
    };
    emit(out, &text)
}
