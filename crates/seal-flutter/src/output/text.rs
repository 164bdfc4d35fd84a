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

/// Appends `v` to `out` as `format!("{v:e}")` writes it, byte for byte
/// ("1.857935966807601e-5", "2.45e3", "0e0", "-0e0": the shortest digits
/// that read back as `v`, one before the point, the exponent without a
/// '+'), from Żmij's shortest round-trip text (`zmij`), about five times
/// faster than `core::fmt`'s: the `--csv` table's number cells.
///
/// The two part only where two texts of the shortest length are equally
/// near `v` (Żmij takes the even last digit, `core::fmt` the larger), so
/// a value whose exact decimal is that short goes through `core::fmt`
/// ([`may_tie`]), as does a value that is not finite ("inf", "NaN").
pub(crate) fn push_exponent_form(out: &mut Vec<u8>, v: f64) {
    use std::io::Write as _;
    if !v.is_finite() || may_tie(v) {
        let _ = write!(out, "{v:e}");
        return;
    }
    let mut buf = zmij::Buffer::new();
    let text = buf.format_finite(v).as_bytes();
    let (sign, rest) = match text.split_first() {
        Some((b'-', rest)) => (&text[..1], rest),
        _ => (&text[..0], text),
    };
    out.extend_from_slice(sign);
    // Żmij's exponent form, "d[.ddd]e[+|-]x", is the same but for a '+';
    // its 'e' is among the last five bytes (the exponent has at most three
    // digits), where the plain form has none.
    let tail = rest.len().saturating_sub(5);
    if let Some(e) = rest[tail..].iter().position(|&b| b == b'e').map(|i| tail + i) {
        out.extend_from_slice(&rest[..=e]);
        out.extend_from_slice(rest[e + 1..].strip_prefix(b"+").unwrap_or(&rest[e + 1..]));
        return;
    }
    // Its plain form, "ddd.ddd" (a digit after the point, "0." below 1):
    // the first digit not zero, the digits after it without the point and
    // the trailing zeros, and the first digit's decade.
    let point = rest.iter().position(|&b| b == b'.').unwrap_or(rest.len());
    let (int, frac) = (&rest[..point], rest.get(point + 1..).unwrap_or(&[]));
    let mut digits = [0u8; 40];
    let (lead, n, exp) = if int != b"0" {
        let n = int.len() - 1 + frac.len();
        digits[..int.len() - 1].copy_from_slice(&int[1..]);
        digits[int.len() - 1..n].copy_from_slice(frac);
        (int[0], n, int.len() as i64 - 1)
    } else {
        match frac.iter().position(|&b| b != b'0') {
            Some(z) => {
                let n = frac.len() - z - 1;
                digits[..n].copy_from_slice(&frac[z + 1..]);
                (frac[z], n, -(z as i64) - 1)
            }
            None => (b'0', 0, 0),
        }
    };
    let n = digits[..n].iter().rposition(|&b| b != b'0').map_or(0, |i| i + 1);
    out.push(lead);
    if n > 0 {
        out.push(b'.');
        out.extend_from_slice(&digits[..n]);
    }
    out.push(b'e');
    out.extend_from_slice(itoa::Buffer::new().format(exp).as_bytes());
}

/// Whether `v` (finite) may lie halfway between two shortest texts. The
/// shortest text has at most 17 digits, and a tie between two of n digits
/// needs the exact decimal of v to end in a 5 at digit n + 1. With
/// v = m 2^e (m odd) and e < 0 that decimal is N = m 5^−e over 10^−e, so
/// a tie needs N below 10^18; with e ≥ 0 v is an integer, exact in its
/// own digits below 2^53 (no tie), and taken as a possible tie above.
fn may_tie(v: f64) -> bool {
    let bits = v.to_bits();
    let field = ((bits >> 52) & 0x7ff) as i32;
    let fraction = bits & ((1u64 << 52) - 1);
    let (m, e) = if field == 0 { (fraction, -1074) } else { (fraction | (1u64 << 52), field - 1075) };
    if m == 0 {
        return false;
    }
    let tz = m.trailing_zeros();
    let (m, e) = (m >> tz, e + tz as i32);
    if e >= 0 {
        return v.abs() >= 2f64.powi(53);
    }
    // 5^27 > 10^18: N is too long to tie whatever m.
    let k = -e;
    k <= 26 && u128::from(m) * u128::from(5u64.pow(k as u32)) < 1_000_000_000_000_000_000
}
