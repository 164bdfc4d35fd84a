//! The uncertainty section of `run`'s text.

use super::{Uncertainty, shown_unit_of};
use crate::output::digits;

/// The uncertainty section of the text report (within 100 columns): the
/// per-mode statistics, the ζ percentiles where the case gives them, and
/// the sensitivity table.
pub fn to_text(u: &Uncertainty) -> String {
    let d = |x: f64| format!("{x:+.4e}");
    let opt = |z: Option<f64>| z.map_or_else(|| "-".to_owned(), d);
    // Why samples left the model, when any did.
    let why = if u.samples_rejected_by.is_empty() {
        String::new()
    } else {
        let parts: Vec<String> = u.samples_rejected_by.iter().map(|(r, n)| format!("{r}: {n}")).collect();
        format!(" ({})", parts.join(", "))
    };
    let mut o = crate::output::wrap(
        &format!(
            "uncertainty: {} (seed {}), {} left the model{why}",
            crate::output::count(u.samples, "sample", "samples"),
            u.seed,
            u.samples_rejected
        ),
        100,
        0,
    );
    o.insert(0, '\n');
    // P(unstable) with its 95 % Wilson interval (at 0 of n a standard
    // error of 0 would claim certainty; the interval's upper end does not).
    o += &format!(
        "  {:>4} {:>9} {:>11} {:>15} {:>11} {:>11} {:>11}\n",
        "ND", "f (Hz)", "P(unstable)", "95 % interval", "W p5 (J)", "W p50 (J)", "W p95 (J)"
    );
    for m in &u.modes {
        let (lo, hi) = u.interval95(m);
        o += &format!(
            "  {:>4} {:>9} {:>11.4} {:>15} {:>11} {:>11} {:>11}\n",
            m.nd,
            digits(m.frequency, 2),
            m.p_unstable,
            format!("{lo:.4} - {hi:.4}"),
            d(m.w_p5),
            d(m.w_p50),
            d(m.w_p95)
        );
    }
    // ζ percentiles when the case gives a modal inertia or mass.
    if u.modes.iter().any(|m| m.zeta_p50.is_some()) {
        o += &format!("  {:>4} {:>9} {:>11} {:>11} {:>11}\n", "ND", "f (Hz)", "zeta p5", "zeta p50", "zeta p95");
        for m in &u.modes {
            o += &format!(
                "  {:>4} {:>9} {:>11} {:>11} {:>11}\n",
                m.nd,
                digits(m.frequency, 2),
                opt(m.zeta_p5),
                opt(m.zeta_p50),
                opt(m.zeta_p95)
            );
        }
    }
    o += &crate::output::wrap(
        &format!(
            "sensitivity of ND {} at {} Hz (the least stable mode), one input at a time at its 5 % and 95 % quantiles; per +1sd: the secant across them times the input's standard deviation",
            u.sensitivity_mode.0,
            digits(u.sensitivity_mode.1, 2)
        ),
        100,
        0,
    );
    let zeta = u.sensitivity.iter().any(|s| s.zeta_per_sd.is_some());
    // The name column fits the longest name (torsion_centre_radius).
    let width = u.sensitivity.iter().map(|s| s.input.chars().count()).max().unwrap_or(0).max(15);
    let zeta_head = if zeta { format!(" {:>11}", "dzeta/+1sd") } else { String::new() };
    o += &format!(
        "  {:<width$} {:<4} {:>10} {:>10} {:>11} {:>11} {:>11}{zeta_head}\n",
        "input", "unit", "5 %", "95 %", "W at 5 %", "W at 95 %", "dW/+1sd (J)"
    );
    for s in &u.sensitivity {
        let z = if zeta { format!(" {:>11}", opt(s.zeta_per_sd)) } else { String::new() };
        let (unit, k) = shown_unit_of(&s.input);
        o += &format!(
            "  {:<width$} {:<4} {:>10} {:>10} {:>11} {:>11} {:>11}{z}\n",
            s.input,
            unit,
            crate::output::sig(s.low * k, 5),
            crate::output::sig(s.high * k, 5),
            opt(s.w_low),
            opt(s.w_high),
            opt(s.w_per_sd)
        );
    }
    if u.sensitivity.iter().any(|s| s.w_low.is_none() || s.w_high.is_none()) {
        o += "  (-: at that quantile the case left the model)\n";
    }
    o
}
