//! How every output writes a number or a line of prose: significant
//! digits, fixed decimals without a negative zero, wrapped text, counts.

/// A derived number (a limit, a ratio, an accuracy) to five significant
/// digits: plain from 1e-3 to 1e6 without trailing zeros ("104.17",
/// "0.3"; a whole number from 1e5 on keeps its sixth digit, "179468"), in
/// exponent form elsewhere ("8.5000e-5"); a non-finite value spelled out.
/// The user's own values are echoed in full (`seal_flow::param::show`).
pub(crate) fn five_digits(x: f64) -> String {
    if !x.is_finite() {
        return seal_flow::param::show(x);
    }
    if x == 0.0 {
        return "0".to_owned();
    }
    if !(1e-3..1e6).contains(&x.abs()) {
        return format!("{x:.4e}");
    }
    // Five significant digits: 4 − ⌊log10 |x|⌋ decimals, then the zeros
    // they end in trimmed.
    let decimals = (4 - x.abs().log10().floor() as i32).max(0) as usize;
    let text = format!("{x:.decimals$}");
    if text.contains('.') { text.trim_end_matches('0').trim_end_matches('.').to_owned() } else { text }
}

/// `x` in `n` significant digits, without a sign when positive: plain
/// decimals from 1e-3 to below 10ⁿ (and 1e6) (0.12 in 5 digits: "0.12000", 7.9: "7.9000",
/// 200: "200.00"), scientific outside ("1.2346e7", "4.5000e-5"). The one
/// format of the value columns of `run` and of the report's tables.
pub fn sig(x: f64, n: usize) -> String {
    let n = n.max(1);
    if !x.is_finite() {
        return "–".into();
    }
    if x == 0.0 {
        return format!("{:.*}", n - 1, 0.0);
    }
    // The decade of x rounded to n digits (9.99996 in 5 digits is 10.000).
    let e = x.abs().log10().floor() as i32;
    let q = 10f64.powi(e - n as i32 + 1);
    let e = if (x.abs() / q).round() * q >= 10f64.powi(e + 1) { e + 1 } else { e };
    // Plain while every digit shown is significant (below 10^n, and 1e6).
    if (-3..(n as i32).min(6)).contains(&e) {
        let decimals = usize::try_from(n as i32 - 1 - e).unwrap_or(0);
        unsigned_zero(format!("{x:.decimals$}"))
    } else {
        unsigned_zero(format!("{x:.*e}", n - 1))
    }
}

/// `text` broken at spaces into lines of at most `width` columns, the
/// first indented by `indent` spaces and the rest by `indent + 2` (a word
/// longer than a line is left whole). Each line ends in a newline.
pub fn wrap(text: &str, width: usize, indent: usize) -> String {
    let mut out = String::new();
    let mut line = " ".repeat(indent);
    let mut empty = true;
    for word in text.split(' ').filter(|w| !w.is_empty()) {
        if !empty && line.chars().count() + 1 + word.chars().count() > width {
            out.push_str(&line);
            out.push('\n');
            line = " ".repeat(indent + 2);
            empty = true;
        }
        if !empty {
            line.push(' ');
        }
        line.push_str(word);
        empty = false;
    }
    out.push_str(&line);
    out.push('\n');
    out
}

/// `value` with the digits that a resolution of ± half `spacing` supports
/// (an interpolation between points `spacing` apart): 4248.9 between points
/// 500 apart reads "4200", between points 20 apart "4250".
pub fn to_spacing(value: f64, spacing: f64) -> String {
    let half = 0.5 * spacing.abs();
    if !(half > 0.0 && half.is_finite() && value.is_finite()) {
        return digits(value, 1);
    }
    // One significant digit of the half spacing sets the last digit shown.
    let k = half.log10().floor() as i32;
    let q = 10f64.powi(k);
    let decimals = usize::try_from(-k).unwrap_or(0);
    unsigned_zero(format!("{:.decimals$}", (value / q).round() * q))
}

/// Half of `spacing` in two significant digits: the ± of a value that
/// [`to_spacing`] prints (3000 rpm apart: "1500").
pub fn half_spacing(spacing: f64) -> String {
    let half = 0.5 * spacing.abs();
    if !(half > 0.0 && half.is_finite()) {
        return "0".into();
    }
    let k = half.log10().floor() as i32 - 1;
    let decimals = usize::try_from(-k).unwrap_or(0);
    format!("{:.decimals$}", (half / 10f64.powi(k)).round() * 10f64.powi(k))
}

/// `n` and its noun, singular for one: "1 seal", "2 seals", "1 cavity".
pub fn count(n: usize, one: &str, many: &str) -> String {
    if n == 1 { format!("1 {one}") } else { format!("{n} {many}") }
}

/// A number for a report: fixed with `decimals` decimals between 1e-3 and
/// 1e9, exponent form outside (no 300-digit numbers).
pub fn digits(x: f64, decimals: usize) -> String {
    let text =
        if x == 0.0 || (1e-3..1e9).contains(&x.abs()) { format!("{x:.decimals$}") } else { format!("{x:.decimals$e}") };
    unsigned_zero(text)
}

/// `-0.000` and `-0.00e0` (a negative zero, or a negative number that
/// rounds to zero) without the sign, which reads as a result of its own.
pub fn unsigned_zero(text: String) -> String {
    match text.strip_prefix('-') {
        Some(rest) if rest.bytes().take_while(|b| *b != b'e').all(|b| b == b'0' || b == b'.') => rest.to_owned(),
        _ => text,
    }
}

/// The lowercase hex SHA-256 of `text`.
#[cfg(feature = "report")]
pub fn sha256_hex(text: &str) -> String {
    use sha2::Digest as _;
    sha2::Sha256::digest(text.as_bytes()).iter().fold(String::with_capacity(64), |mut s, b| {
        let _ = std::fmt::Write::write_fmt(&mut s, format_args!("{b:02x}"));
        s
    })
}
