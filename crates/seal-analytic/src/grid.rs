//! Parameter grids for maps and tables: linearly and logarithmically spaced
//! values with exact end points, computed per index so that a streamed map
//! never holds its axes.

/// The `i`-th of `n` linearly spaced values from `a` to `b`; the end points
/// are exact. `n ≤ 1` or `i = 0` gives `a`; `i ≥ n − 1` gives `b`.
pub fn linspace(a: f64, b: f64, n: usize, i: usize) -> f64 {
    if n <= 1 || i == 0 {
        a
    } else if i >= n - 1 {
        b
    } else {
        let t = i as f64 / (n - 1) as f64;
        let span = b - a;
        // b − a can overflow for ends near ±f64::MAX: blend instead.
        if span.is_finite() { a + span * t } else { a * (1.0 - t) + b * t }
    }
}

/// The `i`-th of `n` logarithmically spaced values from `a` to `b` (both
/// positive); the end points are exact. `n ≤ 1` or `i = 0` gives `a`;
/// `i ≥ n − 1` gives `b`.
pub fn logspace(a: f64, b: f64, n: usize, i: usize) -> f64 {
    if n <= 1 || i == 0 {
        a
    } else if i >= n - 1 {
        b
    } else {
        (a.ln() + (b.ln() - a.ln()) * (i as f64 / (n - 1) as f64)).exp()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn end_points_are_exact_and_the_middle_is_spaced() {
        assert_eq!(linspace(-2.0, 1.0, 4, 0), -2.0);
        assert_eq!(linspace(-2.0, 1.0, 4, 3), 1.0);
        assert!((linspace(-2.0, 1.0, 4, 1) + 1.0).abs() < 1e-15);
        assert_eq!(logspace(0.1, 10.0, 3, 2), 10.0);
        assert!((logspace(0.1, 10.0, 3, 1) - 1.0).abs() < 1e-15);
        assert_eq!(linspace(3.0, 5.0, 1, 7), 3.0);
        // Ends near ±f64::MAX: b − a overflows, the grid stays finite.
        let x = linspace(-1e308, 1e308, 5, 2);
        assert!(x.is_finite() && x.abs() < 1e300, "{x}");
        assert!(linspace(-1e308, 1e308, 5, 3).is_finite());
    }
}
