//! The fits of one calibration (docs/theory.md §16): the effective gaps
//! of every clearance set, or one discharge model over every row; the set
//! the calibrated case takes; and κ from the sets or the drawing.

use super::data::sets;
use super::{FitKind, Row, SetFit, message};
use crate::case::{Case, CaseFile};
use crate::error::UserError;
use seal_calibrate::{Drawn, Fit, Forward, Point, Unknowns, direct_gaps, fit, kappa_from_sets, kappa_std_errors};

/// What every fit of one calibration shares: the validated case and its
/// file (named `source`), the data's name, the forward model and each
/// fin's carry-over.
pub(super) struct Setup<'a> {
    pub(super) case: &'a Case,
    pub(super) file: &'a CaseFile,
    pub(super) source: &'a str,
    pub(super) data_name: &'a str,
    pub(super) forward: &'a Forward,
    pub(super) carry: &'a [bool],
}

impl Setup<'_> {
    /// The fits of `kind` to `rows`: the effective gaps of every clearance
    /// set apart, or one discharge model over every row.
    ///
    /// # Errors
    /// A fit that does not converge or a discharge fit without a drawing.
    pub(super) fn fits(&self, kind: FitKind, rows: &[Row]) -> Result<Vec<SetFit>, UserError> {
        let (seal, drawing, file) = (self.case.seal(), self.case.drawing(), self.file);
        let fit_of = |unknowns: &Unknowns, members: &[&Row], start: &[f64]| -> Result<Fit, UserError> {
            let points: Vec<Point> = members.iter().map(|r| r.point.clone()).collect();
            fit(self.forward, &points, unknowns, start).map_err(|e| message(e, self.data_name, members))
        };
        let mut fits = Vec::new();
        match kind {
            FitKind::Gaps => {
                for (label, members) in &sets(rows) {
                    // Start from the direct inversion of the set's first complete point.
                    let start = members
                        .iter()
                        .find_map(|r| direct_gaps(self.forward, &r.point).ok())
                        .unwrap_or_else(|| seal.gaps().to_vec());
                    let f = fit_of(&Unknowns::Gaps, members, &start)?;
                    fits.push(SetFit {
                        label: label.clone(),
                        clearances: members[0].point.clearances.clone(),
                        lines: members.iter().map(|r| r.line).collect(),
                        fit: f,
                    });
                }
            }
            FitKind::Cd | FitKind::Laby3Scale | FitKind::CdMu => {
                let d = self.drawn(kind.name())?;
                let cd: Vec<f64> = drawing.map(|w| w.fins.iter().map(|f| f.cd).collect()).unwrap_or_default();
                let (unknowns, start) = match kind {
                    FitKind::Cd => (Unknowns::ConstantCd(d), cd),
                    FitKind::Laby3Scale => {
                        (Unknowns::Laby3Scale(d), vec![file.discharge.as_ref().and_then(|s| s.cd_scale).unwrap_or(1.0)])
                    }
                    _ => {
                        // C_d over the drawing's μ, and μ's factor 1.
                        let start = cd.iter().copied().chain(std::iter::repeat_n(1.0, seal.fins())).collect();
                        (Unknowns::CdAndMu(d), start)
                    }
                };
                let all: Vec<&Row> = rows.iter().collect();
                let f = fit_of(&unknowns, &all, &start)?;
                fits.push(SetFit {
                    label: "all".into(),
                    clearances: None,
                    lines: all.iter().map(|r| r.line).collect(),
                    fit: f,
                });
            }
        }
        Ok(fits)
    }

    /// The drawing a discharge fit (`--fit what`) works on.
    ///
    /// # Errors
    /// A case without `[geometry] clearances`.
    fn drawn(&self, what: &str) -> Result<Drawn, UserError> {
        let d = self.case.drawing().ok_or_else(|| {
            UserError::new(format!(
                "{}: --fit {what} fits the discharge model of [geometry] clearances (with tip_width), which the case does not give: fit its effective gaps (--fit gaps)",
                self.source
            ))
        })?;
        Ok(Drawn {
            clearances: d.clearances(),
            tip_widths: d.fins.iter().map(|f| f.tip_width).collect(),
            pitch: self.case.seal().pitch(),
            carry_over: self.carry.to_vec(),
        })
    }
}

/// The set of `fits` nearest the clearances `c0` (least Σ ln²(c/c0); a set
/// without clearances is at them).
pub(super) fn nearest_set(fits: &[SetFit], c0: &[f64]) -> usize {
    let dist = |k: usize| {
        fits[k].clearances.as_ref().map_or(0.0, |c| c.iter().zip(c0).map(|(x, y)| (x / y).ln().powi(2)).sum())
    };
    (0..fits.len()).min_by(|&a, &b| dist(a).total_cmp(&dist(b))).unwrap_or(0)
}

/// κ per fin of a gaps fit, its standard errors and where it came from.
pub(super) struct GapKappa {
    pub(super) kappa: Vec<Option<f64>>,
    pub(super) std_errors: Vec<Option<f64>>,
    pub(super) source: String,
}

/// κ of a gaps fit (docs/theory.md §16): from the sets `kappa_sets` of
/// `fits` (those with clearances) when there are two or more, with the
/// standard error from their covariances, and a fin whose clearance never
/// changed from the `drawing`'s discharge model at the reference
/// clearances `at`; from that model alone at one set; otherwise unknown.
pub(super) fn gap_kappa(
    fits: &[SetFit],
    kappa_sets: &[usize],
    drawing: Option<&seal_flow::discharge::Drawing>,
    at: &[f64],
) -> GapKappa {
    let fins = fits[0].fit.values.len();
    let model = drawing.and_then(|d| {
        let widths: Vec<f64> = d.fins.iter().map(|f| f.tip_width).collect();
        let flags: Vec<bool> = d.fins.iter().map(|f| f.carry_over).collect();
        seal_flow::discharge::Drawing::with_carry(at, &widths, d.pitch, d.model.clone(), d.carry_over, &flags)
            .ok()
            .map(|d| d.fins.iter().map(|f| f.kappa).collect::<Vec<_>>())
    });
    if kappa_sets.len() < 2 {
        return match model {
            Some(k) => GapKappa {
                kappa: k.into_iter().map(Some).collect(),
                std_errors: vec![None; fins],
                source: "from the case's discharge model at the data's clearances (docs/theory.md §13): the data are at one clearance set".into(),
            },
            None => GapKappa {
                kappa: vec![None; fins],
                std_errors: vec![None; fins],
                source: "not known: no data at a second clearance set and no discharge model (steady data at one clearance cannot give kappa)".into(),
            },
        };
    }
    let sets: Vec<(Vec<f64>, Vec<f64>)> = kappa_sets
        .iter()
        .map(|&k| (fits[k].clearances.clone().unwrap_or_default(), fits[k].fit.values.clone()))
        .collect();
    let from_sets = kappa_from_sets(&sets);
    let same: Vec<String> =
        from_sets.iter().enumerate().filter(|(_, k)| k.is_none()).map(|(j, _)| (j + 1).to_string()).collect();
    let kappa = from_sets.iter().enumerate().map(|(j, k)| k.or(model.as_ref().map(|m| m[j]))).collect();
    let variances: Option<Vec<Vec<f64>>> = kappa_sets
        .iter()
        .map(|&k| fits[k].fit.covariance_ln.as_ref().map(|c| (0..fins).map(|j| c[j][j]).collect()))
        .collect();
    let std_errors = variances
        .map_or(vec![None; fins], |v| kappa_std_errors(&sets.iter().map(|s| s.0.clone()).collect::<Vec<_>>(), &v));
    let mut source = format!("from the gaps of {} clearance sets (d ln H/d ln c)", sets.len());
    if !same.is_empty() {
        source += &format!(
            "; fin {} kept its clearance in every set: {}",
            same.join(", "),
            if model.is_some() { "from the case's discharge model" } else { "not known" }
        );
    }
    GapKappa { kappa, std_errors, source }
}
