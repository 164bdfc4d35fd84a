//! What the solve of one mode of a [`Labyrinth`](super::Labyrinth)(super::Labyrinth) gives:
//! the full result and the summary.

use crate::cavity::Barotropy;
use crate::mode::Mode;
use crate::two_fin::{Groups, ModeResult};
use crate::verdict::Verdict;
use faer::c64;
use serde::Serialize;

/// One mode of a [`Labyrinth`](super::Labyrinth): the same fields for every fin count; what
/// exists for two fins at one radius alone (the groups ẽh′, p̂_c, W̃) is an
/// `Option`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LabyrinthResult {
    /// The mode.
    pub mode: Mode,
    /// The barotropy it was solved with.
    pub barotropy: Barotropy,
    /// St = ωR/(ND a_c), signed like ND; `None` for ND = 0.
    pub st: Option<f64>,
    /// Ω_k of every cavity (Eq. 14), in the frame of the vibrating part.
    pub omega: Vec<f64>,
    /// ω_f/ω of every cavity (docs/theory.md §9).
    pub doppler: Vec<f64>,
    /// The two-fin groups (`None` unless two fins at one radius).
    pub groups: Option<Groups>,
    /// p̂_c (two fins, rigid torsion with F_a ≠ 0).
    pub p_hat_c: Option<f64>,
    /// W̃ (two fins, rigid torsion with F_a ≠ 0).
    pub w_tilde: Option<f64>,
    /// P_k, Rh_k, V_k of every cavity, per unit modal amplitude.
    pub response: Vec<[c64; 3]>,
    /// The normwise backward error of the solve: the certificate's bound
    /// where the block elimination's holds, the measured residual otherwise
    /// (docs/theory.md §8); at most [`crate::RESIDUAL_TOL`].
    pub residual: f64,
    /// Each cavity's share of the work, J (docs/theory.md §10).
    pub cavity_work: Vec<f64>,
    /// Work per cycle, J (Eq. 32–33, per cavity §10).
    pub work_per_cycle: f64,
    /// The scale the verdict compares W with, J.
    pub work_scale: f64,
    /// Stable, neutral or unstable (docs/theory.md §5).
    pub verdict: Verdict,
    /// Not unstable.
    pub stable: bool,
    /// ζ = −W/(4πE), with the mode's modal inertia or mass.
    pub damping_ratio: Option<f64>,
}

impl LabyrinthResult {
    /// k = Ω/St of the first cavity (Eq. 37), 0 for ND = 0.
    pub fn k(&self) -> f64 {
        k_of(self.st, self.omega.first().copied().unwrap_or(0.0))
    }

    /// The two-fin closed form's result in the labyrinth's terms, every
    /// number as that solve gave it.
    pub(super) fn from_two_fin(r: ModeResult) -> Self {
        LabyrinthResult {
            mode: r.mode,
            barotropy: r.barotropy,
            st: r.groups.st,
            omega: vec![r.groups.omega],
            doppler: vec![r.groups.doppler],
            groups: Some(r.groups),
            p_hat_c: r.p_hat_c,
            w_tilde: r.w_tilde,
            response: vec![[r.response.p, r.response.rh, r.response.v]],
            residual: r.response.residual,
            cavity_work: vec![r.work_per_cycle],
            work_per_cycle: r.work_per_cycle,
            work_scale: r.work_scale,
            verdict: r.verdict,
            stable: r.stable,
            damping_ratio: r.damping_ratio,
        }
    }
}

/// k = Ω/St (Eq. 37) of a mode's St and its first cavity's Ω, 0 for
/// ND = 0 (no St): what [`LabyrinthResult::k`] and [`ModeScalars::k`] give.
fn k_of(st: Option<f64>, omega: f64) -> f64 {
    st.map_or(0.0, |s| omega / s)
}

/// One mode of a [`Labyrinth`](super::Labyrinth) without its per-cavity
/// lists ([`Labyrinth::scalars_in`](super::Labyrinth::scalars_in)): the
/// numbers of [`LabyrinthResult`] that are one per mode, bit for bit as it
/// gives them, with nothing allocated. What a table of many modes prints.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModeScalars {
    /// St = ωR/(ND a_c), signed like ND; `None` for ND = 0.
    pub st: Option<f64>,
    /// Ω of the first cavity (Eq. 14), in the frame of the vibrating part.
    pub omega: f64,
    /// The two-fin groups (`None` unless two fins at one radius).
    pub groups: Option<Groups>,
    /// p̂_c (two fins, rigid torsion with F_a ≠ 0).
    pub p_hat_c: Option<f64>,
    /// W̃ (two fins, rigid torsion with F_a ≠ 0).
    pub w_tilde: Option<f64>,
    /// Work per cycle, J (Eq. 32–33, per cavity §10).
    pub work_per_cycle: f64,
    /// The scale the verdict compares W with, J.
    pub work_scale: f64,
    /// Stable, neutral or unstable (docs/theory.md §5).
    pub verdict: Verdict,
    /// ζ = −W/(4πE), with the mode's modal inertia or mass.
    pub damping_ratio: Option<f64>,
    /// The normwise backward error of the solve, as
    /// [`LabyrinthResult::residual`].
    pub residual: f64,
}

impl ModeScalars {
    /// k = Ω/St of the first cavity (Eq. 37), 0 for ND = 0: as
    /// [`LabyrinthResult::k`].
    pub fn k(&self) -> f64 {
        k_of(self.st, self.omega)
    }

    /// The two-fin closed form's numbers, as [`LabyrinthResult`] takes them.
    pub(super) fn from_two_fin(r: &ModeResult) -> Self {
        ModeScalars {
            st: r.groups.st,
            omega: r.groups.omega,
            groups: Some(r.groups),
            p_hat_c: r.p_hat_c,
            w_tilde: r.w_tilde,
            work_per_cycle: r.work_per_cycle,
            work_scale: r.work_scale,
            verdict: r.verdict,
            damping_ratio: r.damping_ratio,
            residual: r.response.residual,
        }
    }
}

impl LabyrinthResult {
    /// The numbers that are one per mode.
    pub fn scalars(&self) -> ModeScalars {
        ModeScalars {
            st: self.st,
            omega: self.omega.first().copied().unwrap_or(0.0),
            groups: self.groups,
            p_hat_c: self.p_hat_c,
            w_tilde: self.w_tilde,
            work_per_cycle: self.work_per_cycle,
            work_scale: self.work_scale,
            verdict: self.verdict,
            damping_ratio: self.damping_ratio,
            residual: self.residual,
        }
    }
}

/// W, the verdict and ζ of one mode without its per-cavity solution
/// ([`Labyrinth::summary_in`](super::Labyrinth::summary_in)).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModeSummary {
    /// Total work per cycle, J (W > 0 unstable).
    pub work_per_cycle: f64,
    /// The work scale the verdict is judged against, J (§5).
    pub work_scale: f64,
    /// The verdict.
    pub verdict: Verdict,
    /// ζ = −W/(4πE); `None` without the modal inertia or mass.
    pub damping_ratio: Option<f64>,
    /// A bound on the normwise backward error of the solve: the summary
    /// solve's certificate c u ρ, or the measured residual where the full
    /// solve was taken (both at most [`crate::RESIDUAL_TOL`]).
    pub backward_error: f64,
    /// Whether the certificate held; `false` where the full solve (with its
    /// residual) was taken instead: a vanishing pivot, a frozen wave, or
    /// growth beyond the certificate's bound.
    pub certified: bool,
}

impl ModeSummary {
    /// The summary of a full solve (or of the two-fin closed form): not
    /// certified by the summary's own bound, with the full solve's
    /// backward error.
    pub(super) fn of(s: &ModeScalars) -> Self {
        ModeSummary {
            work_per_cycle: s.work_per_cycle,
            work_scale: s.work_scale,
            verdict: s.verdict,
            damping_ratio: s.damping_ratio,
            backward_error: s.residual,
            certified: false,
        }
    }
}
