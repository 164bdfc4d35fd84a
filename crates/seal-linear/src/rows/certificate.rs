//! The summary solve and the certificate of the structured elimination
//! (docs/theory.md §8): the forward pass with a bound on its normwise
//! backward error accumulated per cavity, folding W into it (the summary)
//! or keeping y and z for the back substitution (the full solve).

use super::{BlockStore, Rows, Step, ZERO, abs1, back_substitute, step};
use crate::solve::RESIDUAL_TOL;
use faer::c64;

/// The constant c of the summary's certificate η ≤ c u ρ (u = 2⁻⁵³): the
/// structured elimination is Gaussian elimination without pivoting in the
/// order (Rh_k, V_k, P_k), k = 1..N−1, whose every entry of L̂ Û and every
/// step of the two triangular solves is an inner product of at most six
/// terms (the band), so Higham's Theorems 9.3–9.4 give |ΔA| ≤ (3γ₆ + γ₆²)
/// |L̂||Û| ≈ 18u |L̂||Û| in real arithmetic; complex products and the
/// one-division reciprocal at most double that (Higham §3.6). 64 leaves a
/// margin of almost two.
pub(super) const CERTIFICATE_C: f64 = 64.0;

/// Unit roundoff u = 2⁻⁵³.
pub(super) const UNIT_ROUNDOFF: f64 = f64::EPSILON / 2.0;

/// What the summary solve returns.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Summary {
    /// Σ_k c_k P_k for the caller's weights c_k.
    pub sum: c64,
    /// Σ_k s_k, the caller's second per-cavity value (the verdict's scale).
    pub scale: f64,
    /// The bound c u ρ on the normwise backward error,
    /// ρ = ‖|L̂||Û|‖∞/‖A‖∞ (at most [`RESIDUAL_TOL`]).
    pub bound: f64,
}

/// Σ_k c_k P_k over the cavities without the per-cavity solution: the
/// structured elimination forward only, with the back substitution folded
/// into the sum. With P_k = y_k − z_k P_{k+1} (the P components of
/// [`Step`]), the partial sum Σ_{j≤k} c_j P_j = u_k + v_k P_{k+1} where
/// u_k = u_{k−1} + (v_{k−1} + c_k) y_k and v_k = −(v_{k−1} + c_k) z_k; the
/// last cavity has z = 0, so the sum is u_{N−1}. O(1) memory. `weight(k)`
/// gives (c_k, s_k); the s_k are summed alongside.
///
/// The certificate: the growth ρ = ‖|L̂||Û|‖∞/‖A‖∞ of the point LU this
/// elimination is, bounded row by row from the pivots and multipliers of
/// each step (each row of L̂ has at most five entries off its diagonal, so
/// O(1) per cavity, in real arithmetic on |·|₁ magnitudes, |ab|₁ ≤ |a|₁|b|₁).
/// The computed x̂ solves (A + ΔA) x̂ = b with ‖ΔA‖∞ ≤ c u ‖|L̂||Û|‖∞ ≤
/// c u ρ ‖A‖∞ ([`CERTIFICATE_C`]), and the folded back substitution is the
/// adjoint solve with the same Û, covered by the same bound. `None` (the
/// caller takes the full solve with its measured residual) where a pivot
/// vanishes, a value is not finite, or c u ρ exceeds [`RESIDUAL_TOL`], the
/// test every full solve passes.
#[inline]
pub(crate) fn summarize(rows: &Rows<'_>, weight: impl Fn(usize) -> (c64, f64)) -> Option<Summary> {
    match (rows.options.exit_temperature, rows.options.throughflow_momentum) {
        (false, false) => summarize_as::<false, false>(rows, weight),
        (true, false) => summarize_as::<true, false>(rows, weight),
        (false, true) => summarize_as::<false, true>(rows, weight),
        (true, true) => summarize_as::<true, true>(rows, weight),
    }
}

/// [`summarize`] with the step its options allow (see [`step`]).
#[inline(always)]
fn summarize_as<const EXIT: bool, const EXCH: bool>(
    rows: &Rows<'_>,
    weight: impl Fn(usize) -> (c64, f64),
) -> Option<Summary> {
    let (mut u, mut v, mut scale) = (ZERO, ZERO, 0.0);
    let bound = certified::<EXIT, EXCH>(rows, |c, s| {
        // The sum, with P_{k+1} still unknown.
        let (ck, sk) = weight(c);
        let w = v + ck;
        u += w * s.y[0];
        v = -(w * s.z[0]);
        scale += sk;
    })?
    .a_priori();
    let finite = u.re.is_finite() && u.im.is_finite();
    (finite && bound <= RESIDUAL_TOL).then_some(Summary { sum: u, scale, bound })
}

/// What the certificate accumulates over the forward pass: the norms its
/// a priori bound (the summary's) and its a posteriori bound (the full
/// solve's, once x̂ is known) are formed from.
#[derive(Debug, Clone, Copy)]
pub(super) struct Norms {
    /// ‖A‖∞.
    a: f64,
    /// ‖b‖∞.
    b: f64,
    /// ‖|L̂||Û|‖∞.
    lu: f64,
    /// The largest row sum of |L̂||Û| over the columns of P and Rh, and
    /// over the columns of V.
    lu_pr: f64,
    lu_v: f64,
}

impl Norms {
    /// The a priori bound c u ρ, ρ = ‖|L̂||Û|‖∞/‖A‖∞: from
    /// ‖b − A x̂‖ ≤ c u ‖|L̂||Û|‖ ‖x̂‖ and the denominator's ‖A‖ ‖x̂‖.
    pub(super) fn a_priori(&self) -> f64 {
        CERTIFICATE_C * UNIT_ROUNDOFF * (self.lu / self.a)
    }

    /// The a posteriori bound on the normwise backward error of the
    /// computed x̂ whose largest P or Rh is `x_pr` and largest V `x_v`
    /// (|·|₁): |b − A x̂| ≤ c u |L̂||Û||x̂| row by row, whose every row is at
    /// most [`Norms::lu_pr`] x_pr + [`Norms::lu_v`] x_v, over
    /// ‖A‖ ‖x̂‖ + ‖b‖; never above [`Norms::a_priori`]. At a high ND the
    /// mass row's Schur complement holds Ω σ²/d₂₂, σ times ‖A‖ (ρ ∝ σ), but
    /// V is σ/d₂₂ times P there too, so ‖A‖ ‖x̂‖ grows as fast and this
    /// bound stays O(c u) where the a priori one passes
    /// [`RESIDUAL_TOL`] (docs/theory.md §8).
    pub(super) fn a_posteriori(&self, x_pr: f64, x_v: f64) -> f64 {
        let prior = self.a_priori();
        let scale = self.a * x_pr.max(x_v) + self.b;
        if scale > 0.0 {
            prior.min(CERTIFICATE_C * UNIT_ROUNDOFF * ((self.lu_pr * x_pr + self.lu_v * x_v) / scale))
        } else {
            prior
        }
    }
}

/// The structured elimination forward, every cavity's [`Step`] handed to
/// `each`, with the certificate of [`summarize`] accumulated on the way:
/// the norms of its bounds on the normwise backward error (to be held to
/// [`RESIDUAL_TOL`] by the caller), or `None` where a pivot vanishes. The
/// summary folds W into `each`; the full solve keeps y and z.
#[inline(always)]
fn certified<const EXIT: bool, const EXCH: bool>(rows: &Rows<'_>, mut each: impl FnMut(usize, &Step)) -> Option<Norms> {
    let nc = rows.cavities();
    let mut n = Norms { a: 0.0, b: 0.0, lu: 0.0, lu_pr: 0.0, lu_v: 0.0 };
    let (mut yp, mut zp) = ([ZERO; 3], [ZERO; 3]);
    // Magnitudes of the upstream cavity's step: |1/d11|, |1/d22|, |d10'|,
    // |d20'|, |1/Schur|, |d22| and the 1-norms of its three rows of Û
    // (energy, momentum, mass); zero above the first cavity, which has no
    // upstream.
    let (mut i11p, mut i22p, mut d10p, mut d20p, mut isp, mut d22p) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    let mut pn = [0.0f64; 3];
    for c in 0..nc {
        let (k, row_sums) = rows.coeffs(c);
        n.a = n.a.max(row_sums[0]).max(row_sums[1]).max(row_sums[2]);
        n.b = n.b.max(abs1(k.b0));
        let s = step::<EXIT, EXCH>(&k, &yp, &zp)?;
        // Û rows: energy [d11 (Rh), d10' (P)], momentum [d22 (V), d20' (P)],
        // mass [Schur (P), up (P_{k+1})].
        let (d10, d20, d22) = (abs1(s.d10), abs1(s.d20), abs1(k.d22));
        let un = [abs1(k.d11) + d10, d22 + d20, abs1(s.schur) + k.up.abs()];
        // L̂ rows times the Û row norms: the unit diagonal, the mass row's
        // multipliers of Rh and V, and the multipliers of the upstream
        // cavity's pivots Rh_{k−1} (1/d11 per unit entry), V_{k−1} (i t/d22)
        // and P_{k−1} (the entries those eliminations leave, over the Schur
        // complement).
        let (l00, l01, l10, l11, t) = (k.l00.abs(), k.l01.abs(), k.l10.abs(), k.l11.abs(), k.t.abs());
        let rp = d10p * i11p;
        let e = un[0] + l11 * i11p * pn[0] + (l10 + l11 * rp) * isp * pn[2];
        let m = if EXCH { un[1] + t * i22p * (pn[1] + d20p * isp * pn[2]) } else { un[1] };
        let a2 = abs1(s.a2);
        let mass = if EXIT {
            un[2] + abs1(s.a1) * un[0] + a2 * un[1] + l01 * i11p * pn[0] + (l00 + l01 * rp) * isp * pn[2]
        } else {
            un[2] + abs1(s.a1) * un[0] + a2 * un[1] + l00 * isp * pn[2]
        };
        n.lu = n.lu.max(e).max(m).max(mass);
        // The same rows split by column: only the momentum rows of Û (this
        // cavity's and the upstream one's) reach a V column, through d22.
        let m_v = if EXCH { d22 + t * i22p * d22p } else { d22 };
        let m_pr = if EXCH { d20 + t * i22p * (d20p + d20p * isp * pn[2]) } else { d20 };
        let mass_v = a2 * d22;
        let mass_pr = if EXIT {
            un[2] + abs1(s.a1) * un[0] + a2 * d20 + l01 * i11p * pn[0] + (l00 + l01 * rp) * isp * pn[2]
        } else {
            un[2] + abs1(s.a1) * un[0] + a2 * d20 + l00 * isp * pn[2]
        };
        n.lu_v = n.lu_v.max(m_v).max(mass_v);
        n.lu_pr = n.lu_pr.max(e).max(m_pr).max(mass_pr);
        each(c, &s);
        (yp, zp) = (s.y, s.z);
        (i11p, i22p, d10p, d20p, isp, d22p) = (abs1(s.i11), abs1(s.i22), d10, d20, abs1(s.is), d22);
        pn = un;
    }
    Some(n)
}

/// The full solve certified once: [`certified`] keeping every cavity's y
/// and z, then the back substitution; the certificate's a posteriori bound
/// ([`Norms::a_posteriori`], with the norms of x̂ taken on the way; the
/// caller holds it to [`RESIDUAL_TOL`], measuring the residual where it is
/// larger), or `None` where a pivot vanishes or x is not finite.
pub(super) fn eliminate_certified(rows: &Rows<'_>, store: &mut BlockStore, x: &mut Vec<[c64; 3]>) -> Option<f64> {
    match (rows.options.exit_temperature, rows.options.throughflow_momentum) {
        (false, false) => eliminate_as::<false, false>(rows, store, x),
        (true, false) => eliminate_as::<true, false>(rows, store, x),
        (false, true) => eliminate_as::<false, true>(rows, store, x),
        (true, true) => eliminate_as::<true, true>(rows, store, x),
    }
}

/// [`eliminate_certified`] with the step its options allow.
fn eliminate_as<const EXIT: bool, const EXCH: bool>(
    rows: &Rows<'_>,
    store: &mut BlockStore,
    x: &mut Vec<[c64; 3]>,
) -> Option<f64> {
    store.y.clear();
    store.z.clear();
    let norms = certified::<EXIT, EXCH>(rows, |_, s| {
        store.y.push(s.y);
        store.z.push(s.z);
    })?;
    // The largest P or Rh and the largest V of x̂ (|·|₁); a value that is
    // not finite makes them so.
    let [x_pr, x_v] = back_substitute(store, x);
    (x_pr.is_finite() && x_v.is_finite()).then(|| norms.a_posteriori(x_pr, x_v))
}
