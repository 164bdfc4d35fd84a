//! Least squares on ln p and ln ṁ by Levenberg–Marquardt, with the
//! parameters' covariance from the Jacobian.

use crate::{CalibrationError, Forward, Point, Unknowns, check_points};
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};
use serde::Serialize;

/// A direction of the Jacobian whose singular value is below this fraction
/// of the largest is one the data cannot see: its parameters are not
/// identifiable.
const RANK_RTOL: f64 = 1e-8;
/// The relative step of the central differences in ln x.
const STEP: f64 = 1e-6;

/// One measurement against the fitted model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Residual {
    /// The point's row, 1-based.
    pub row: usize,
    /// `m_dot` or `p<k>`.
    pub quantity: String,
    /// Measured, kg/s or Pa.
    pub measured: f64,
    /// The fitted model's, kg/s or Pa.
    pub model: f64,
    /// (ln model − ln measured)/σ_ln (σ_ln = sd/measured; 1 without
    /// standard deviations).
    pub normalised: f64,
}

/// What [`fit`] found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fit {
    /// The parameters' names.
    pub names: Vec<String>,
    /// Their fitted values (m for gaps, – for C_d and the scale).
    pub values: Vec<f64>,
    /// Their standard errors, in the same units; `None` for an exact fit
    /// without standard deviations (no degrees of freedom left).
    pub std_errors: Option<Vec<f64>>,
    /// Their correlation matrix (row-major), when the errors are known.
    pub correlation: Option<Vec<Vec<f64>>>,
    /// The covariance of the parameters' logarithms, when known.
    pub covariance_ln: Option<Vec<Vec<f64>>>,
    /// Every measurement against the model.
    pub residuals: Vec<Residual>,
    /// √Σ r², r the normalised residuals.
    pub residual_norm: f64,
    /// σ_max/σ_min of the weighted Jacobian at the fit.
    pub condition: f64,
    /// Whether the data gave standard deviations (the covariance is then
    /// that of known errors; otherwise scaled by the residual variance).
    pub weighted: bool,
    /// Measurements minus parameters.
    pub dof: usize,
    /// Residual evaluations of Levenberg–Marquardt.
    pub evaluations: usize,
}

impl Fit {
    /// The parameters at the standard normal draw `z` (one per parameter):
    /// ln p = ln p̂ + L z with L the Cholesky factor of the logarithms'
    /// covariance, so that draws of z give the fit's correlated
    /// distribution (docs/theory.md §16). `None` without a covariance, for
    /// one that is not positive definite, or a `z` of the wrong length.
    pub fn draw(&self, z: &[f64]) -> Option<Vec<f64>> {
        let cov = self.covariance_ln.as_ref()?;
        let n = self.values.len();
        if z.len() != n {
            return None;
        }
        let l = DMatrix::from_fn(n, n, |a, b| cov[a][b]).cholesky()?.l();
        let dx = l * DVector::from_column_slice(z);
        Some(self.values.iter().zip(dx.iter()).map(|(v, d)| v * d.exp()).collect())
    }
}

/// The problem as levenberg-marquardt sees it: x = ln(parameters).
struct Problem<'a> {
    forward: &'a Forward,
    points: &'a [Point],
    unknowns: &'a Unknowns,
    x: DVector<f64>,
    /// The residuals at x (`None` where the model cannot be solved).
    r: Option<DVector<f64>>,
}

/// The normalised residuals of ln-parameters `x`, with their measurements
/// (row, quantity, measured, model) beside.
type Evaluated = (DVector<f64>, Vec<(usize, String, f64, f64)>);

impl Problem<'_> {
    fn evaluate(&self, x: &DVector<f64>) -> Result<Evaluated, CalibrationError> {
        let values: Vec<f64> = x.iter().map(|v| v.exp()).collect();
        let (mut r, mut what) = (Vec::new(), Vec::new());
        for (i, p) in self.points.iter().enumerate() {
            let gaps = self.unknowns.gaps(&values, p)?;
            let (m, pressures) = self.forward.solve(p.p0, p.t0, p.pe, &gaps)?;
            let mut push = |name: String, measured: f64, model: f64, sd: Option<f64>| {
                let sigma = sd.map_or(1.0, |s| s / measured);
                r.push((model.ln() - measured.ln()) / sigma);
                what.push((i + 1, name, measured, model));
            };
            if let Some(mm) = p.m_dot {
                push("m_dot".into(), mm, m, p.sd_m_dot);
            }
            for (k, v) in p.pressures.iter().enumerate() {
                if let Some(v) = v {
                    push(format!("p{}", k + 1), *v, pressures[k], p.sd_pressure(k));
                }
            }
        }
        Ok((DVector::from_vec(r), what))
    }

    /// The Jacobian d r/d ln x by central differences.
    fn jacobian_at(&self, x: &DVector<f64>) -> Option<DMatrix<f64>> {
        let n = x.len();
        let m = self.r.as_ref()?.len();
        let mut j = DMatrix::zeros(m, n);
        for c in 0..n {
            let (mut up, mut down) = (x.clone(), x.clone());
            up[c] += STEP;
            down[c] -= STEP;
            let (ru, rd) = (self.evaluate(&up).ok()?.0, self.evaluate(&down).ok()?.0);
            j.set_column(c, &((ru - rd) / (2.0 * STEP)));
        }
        Some(j)
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        self.x.copy_from(x);
        self.r = self.evaluate(x).ok().map(|e| e.0);
    }

    fn params(&self) -> DVector<f64> {
        self.x.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        self.r.clone()
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        self.jacobian_at(&self.x)
    }
}

/// The parameters `unknowns` that best reproduce `points` on `forward`,
/// from the starting values `initial` (docs/theory.md §16): least squares
/// on the normalised residuals (ln model − ln measured)/σ_ln of every
/// leakage and cavity pressure given, σ_ln = sd/measured where the data
/// give standard deviations (1 otherwise), by Levenberg–Marquardt.
///
/// The covariance of the logarithms of the parameters is (JᵀJ)⁻¹ at the
/// fit, times the residual variance Σr²/(m − n) without standard
/// deviations; the standard error of a parameter p is p times that of
/// ln p. A direction of J with a singular value below 1e-8 of the largest
/// is one no prediction moves along: its parameters are reported, not
/// fitted.
///
/// # Errors
/// [`CalibrationError::Data`] and [`CalibrationError::TooFewData`] from
/// [`check_points`]; [`CalibrationError::Unidentifiable`];
/// [`CalibrationError::NoConvergence`]; the steady state's errors at the
/// starting values.
pub fn fit(forward: &Forward, points: &[Point], unknowns: &Unknowns, initial: &[f64]) -> Result<Fit, CalibrationError> {
    let n = unknowns.count(forward.fins());
    check_points(points, forward.fins(), n)?;
    if initial.len() != n || initial.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
        return Err(CalibrationError::NoConvergence(format!("{n} positive starting values are needed")));
    }
    let names = unknowns.names(forward.fins());
    let x0 = DVector::from_iterator(n, initial.iter().map(|v| v.ln()));
    let mut problem = Problem { forward, points, unknowns, x: x0.clone(), r: None };
    // The residuals at the start, with the error where the model fails there.
    problem.r = Some(problem.evaluate(&x0)?.0);
    // Identifiability first: a rank-deficient problem is told, not fitted.
    identifiable(&problem, &names)?;
    let (problem, report) = LevenbergMarquardt::new()
        .with_ftol(1e-15)
        .with_xtol(1e-15)
        .with_gtol(1e-15)
        .with_patience(200)
        .minimize(problem);
    if !report.termination.was_successful() {
        return Err(CalibrationError::NoConvergence(format!("{:?}", report.termination)));
    }
    let (condition, j) = identifiable(&problem, &names)?;
    let (r, what) = problem.evaluate(&problem.x)?;
    let weighted = crate::data::weighted(points);
    let (m, rss) = (r.len(), r.norm_squared());
    let scale = if weighted { Some(1.0) } else { (m > n).then(|| rss / (m - n) as f64) };
    let values: Vec<f64> = problem.x.iter().map(|v| v.exp()).collect();
    let cov = scale.and_then(|s| (j.transpose() * &j).try_inverse().map(|inv| inv * s));
    let std_errors = cov.as_ref().map(|c| (0..n).map(|i| values[i] * c[(i, i)].sqrt()).collect());
    let correlation = cov
        .as_ref()
        .map(|c| (0..n).map(|a| (0..n).map(|b| c[(a, b)] / (c[(a, a)] * c[(b, b)]).sqrt()).collect()).collect());
    let covariance_ln = cov.as_ref().map(|c| (0..n).map(|a| (0..n).map(|b| c[(a, b)]).collect()).collect());
    let residuals = what
        .into_iter()
        .zip(r.iter())
        .map(|((row, quantity, measured, model), &normalised)| Residual { row, quantity, measured, model, normalised })
        .collect();
    Ok(Fit {
        names,
        values,
        std_errors,
        correlation,
        covariance_ln,
        residuals,
        residual_norm: rss.sqrt(),
        condition,
        weighted,
        dof: m - n,
        evaluations: report.number_of_evaluations,
    })
}

/// σ_max/σ_min of the Jacobian at the problem's parameters, with the
/// Jacobian; or the parameters of its null direction.
fn identifiable(problem: &Problem<'_>, names: &[String]) -> Result<(f64, DMatrix<f64>), CalibrationError> {
    let j = problem.jacobian_at(&problem.x).ok_or_else(|| CalibrationError::NoConvergence("no Jacobian".into()))?;
    let svd = j.clone().svd(false, true);
    let s = &svd.singular_values;
    let (max, min) = (s.max(), s.min());
    let condition = if min > 0.0 { max / min } else { f64::INFINITY };
    if min <= RANK_RTOL * max {
        let v_t = svd.v_t.as_ref().ok_or_else(|| CalibrationError::NoConvergence("no SVD".into()))?;
        let k = s.imin();
        let row = v_t.row(k);
        let parameters = names.iter().zip(row.iter()).filter(|(_, v)| v.abs() > 0.1).map(|(n, _)| n.clone()).collect();
        return Err(CalibrationError::Unidentifiable { parameters, condition });
    }
    Ok((condition, j))
}
