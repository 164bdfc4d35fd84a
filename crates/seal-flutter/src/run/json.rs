//! The `run --json` document as serde types: the same keys for two and N
//! fins (README, "Output").

use super::{Case, RunResult};
use seal_linear::Verdict;
use serde::Serialize;
use serde_json::Value;

/// The `--json` document (docs: README "Output"), as serde types.
#[derive(Debug, Clone, Serialize)]
pub struct RunJson<'a> {
    /// The case file, or "default".
    pub case: &'a str,
    /// The model used.
    pub model: ModelJson,
    /// The steady state.
    pub steady: SteadyJson,
    /// One entry per mode, in the case's order.
    pub modes: Vec<ModeJson>,
    /// The case's warnings (inputs outside the model's assumptions).
    pub warnings: &'a [String],
    /// The stability decision (crate::decision) as every output tells it
    /// (without the CV model's comparison, which `run --json` does not
    /// evaluate); null for a case without modes.
    pub stability: Option<crate::decision::Decision>,
}

/// The model of a run.
#[derive(Debug, Clone, Serialize)]
pub struct ModelJson {
    /// `ho`, `cv` or `isothermal`.
    pub barotropy: &'static str,
    /// docs/theory.md §7.
    pub exit_temperature: bool,
    /// docs/theory.md §7.
    pub throughflow_momentum: bool,
}

/// The steady state of a run: the same keys for two and N fins, where the
/// one-cavity quantities (`h_prime`, `p_c`, `rho_c`) are those of the one
/// cavity of two fins (closed form or not) and null for N ≥ 3, and the
/// N-fin lists (`h_prime_cavities`, `cavity_pressures`, `choked_fins`) are
/// present only for N ≥ 3.
#[derive(Debug, Clone, Serialize)]
pub struct SteadyJson {
    /// N.
    pub fins: usize,
    /// π_T = p0/pe.
    pub pi_t: f64,
    /// The first fin's pressure ratio.
    pub pi_s: f64,
    /// The last fin's pressure ratio.
    pub pi_c: f64,
    /// h′ of the one cavity (two fins; null for N ≥ 3).
    pub h_prime: Option<f64>,
    /// h′ of every cavity (N ≥ 3).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub h_prime_cavities: Option<Vec<f64>>,
    /// The one cavity's pressure, Pa (two fins; null for N ≥ 3).
    pub p_c: Option<f64>,
    /// Every cavity's pressure, Pa (N ≥ 3).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cavity_pressures: Option<Vec<f64>>,
    /// Cavity density, kg/m³ (two fins).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rho_c: Option<f64>,
    /// Speed of sound, m/s.
    pub a_c: f64,
    /// Total leakage, kg/s.
    pub m_dot: f64,
    /// Leakage per unit circumferential length, kg/(s m).
    pub m_dot_per_length: f64,
    /// Fin 1 choked.
    pub inlet_choked: bool,
    /// Fin N choked.
    pub exit_choked: bool,
    /// The choked fins, 1-based (N ≥ 3).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub choked_fins: Option<Vec<usize>>,
    /// Cavity swirl relative to the vibrating part, m/s per cavity.
    pub cavity_swirl: Vec<f64>,
    /// Cavity swirl in the stationary frame, m/s (when estimated).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cavity_swirl_stationary: Option<Vec<f64>>,
    /// Every fin (docs/theory.md §13): from the drawing its clearance, tip
    /// width, C_d, carry-over factor and κ; for effective gaps given
    /// directly those are null and the effective gap is the gap. (`fins`
    /// is the count.)
    pub fin_gaps: Vec<FinJson>,
    /// Every fin's tip radius, m (a stepped seal, docs/theory.md §14).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tip_radii: Option<Vec<f64>>,
    /// Honeycomb cells in the land (docs/theory.md §15).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub honeycomb: Option<HoneycombJson>,
}

/// The honeycomb cells over the cavities (docs/theory.md §15).
#[derive(Debug, Clone, Serialize)]
pub struct HoneycombJson {
    /// Cell depth d_k per cavity, m.
    pub cell_depth: Vec<f64>,
    /// Open-area fraction φ_open.
    pub open_fraction: f64,
    /// φ_k = V_h,k/V_k per cavity.
    pub cell_volume_ratio: Vec<f64>,
    /// "isentropic" | "isothermal".
    pub cell_process: &'static str,
    /// U_land,k per cavity, m/s relative to the vibrating part; null when
    /// not known (then only ND 0 is solved).
    pub land_speed: Option<Vec<f64>>,
}

impl HoneycombJson {
    /// The cells of `geometry`, when it has them.
    pub fn of(geometry: &seal_linear::MultiGeometry) -> Option<Self> {
        let h = geometry.honeycomb()?;
        Some(HoneycombJson {
            cell_depth: h.depths().to_vec(),
            open_fraction: h.open_fraction(),
            cell_volume_ratio: (0..geometry.cavities()).map(|c| geometry.cell_ratio(c)).collect(),
            cell_process: h.process().name(),
            land_speed: h.land_speed().map(<[f64]>::to_vec),
        })
    }
}

/// The rigid motion a mode was made from and the shape the chord rule
/// gives (docs/theory.md §14), per unit modal amplitude.
#[derive(Debug, Clone, Serialize)]
pub struct MotionJson {
    /// u_z, m (+ toward the low-pressure side).
    pub axial: f64,
    /// u_r, m (+ outward).
    pub radial: f64,
    /// θ, rad.
    pub rotation: f64,
    /// (z_c, r_c), m.
    pub centre: [f64; 2],
    /// δH_j per fin, m (+ opening; κ-scaled from the drawing).
    pub gap_change: Vec<f64>,
    /// δA_k per cavity, m²/m (+ growing).
    pub area_change: Vec<f64>,
}

/// One fin.
#[derive(Debug, Clone, Serialize)]
pub struct FinJson {
    /// Geometric radial clearance c, m (null for effective gaps).
    pub clearance: Option<f64>,
    /// Tip width w, m (null for effective gaps).
    pub tip_width: Option<f64>,
    /// Discharge coefficient C_d (null for effective gaps).
    pub cd: Option<f64>,
    /// Carry-over factor μ (null for effective gaps).
    pub carry_over_factor: Option<f64>,
    /// Whether Vermes' carry-over applies to this fin (null for effective
    /// gaps): never fin 1, and by default not behind a step larger than
    /// the clearance or at a fin facing a riser (docs/theory.md §14).
    pub carry_over: Option<bool>,
    /// κ = d ln H/d ln c (null for effective gaps).
    pub kappa: Option<f64>,
    /// Effective gap H, m.
    pub effective_gap: f64,
    /// dH/dc = κ C_d μ: how the effective gap follows the clearance (1 for
    /// effective gaps given directly, which imply δH = δc).
    pub gap_sensitivity: f64,
}

/// One mode of a run.
#[derive(Debug, Clone, Serialize)]
pub struct ModeJson {
    /// Nodal diameter, signed.
    pub nd: i32,
    /// St (null for ND = 0).
    pub st: Option<f64>,
    /// Ω of the first cavity.
    pub omega: f64,
    /// k = Ω/St.
    pub k: f64,
    /// ẽh′ (two fins, rigid torsion).
    pub eh: Option<f64>,
    /// p̂_c (two fins, rigid torsion).
    pub p_hat_c: Option<f64>,
    /// W̃ (two fins, rigid torsion).
    pub w_tilde: Option<f64>,
    /// Work per cycle, J.
    pub work_per_cycle: f64,
    /// Not unstable.
    pub stable: bool,
    /// `stable`, `neutral` or `unstable`.
    pub verdict: &'static str,
    /// ζ (with a modal inertia or mass).
    pub damping_ratio: Option<f64>,
    /// The logarithmic decrement δ = 2πζ/√(1 − ζ²) (null without ζ or for |ζ| ≥ 1).
    pub log_decrement: Option<f64>,
    /// The structure's own damping ratio ζ_s, when given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub structural_damping: Option<f64>,
    /// ζ + ζ_s, when ζ_s is given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub net_damping_ratio: Option<f64>,
    /// The verdict of ζ + ζ_s, when ζ_s is given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub net_verdict: Option<&'static str>,
    /// Hz.
    pub frequency: f64,
    /// ω_f/ω per cavity.
    pub doppler: Vec<f64>,
    /// Uniform swirls where W changes sign, m/s (when computed).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical_swirl: Option<Vec<f64>>,
    /// Each cavity's share of W, J (N ≥ 3 fins or a general shape).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cavity_work: Option<Vec<f64>>,
    /// Ω of every cavity (N ≥ 3 fins or a general shape).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub omega_cavities: Option<Vec<f64>>,
    /// The rigid motion of the fin carrier the mode was made from.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub motion: Option<MotionJson>,
}

impl<'a> RunJson<'a> {
    /// The document of `run` on `case`, its decision with what the run has
    /// `beside` the nominal point.
    pub fn new(case: &'a Case, run: &RunResult, beside: &crate::decision::Beside) -> Self {
        let seal = case.seal();
        let multi = seal.fins() > 2;
        let (ratios, choked) = (seal.fin_ratios(), seal.choked());
        let n = seal.fins();
        // One cavity (two fins, with or without the closed form: stepped,
        // facing a riser): its h′, pressure and density by name.
        let one = (seal.cavities() == 1).then_some(0);
        let steady = SteadyJson {
            fins: n,
            pi_t: seal.operating().pi_t(),
            pi_s: ratios[0],
            pi_c: ratios[n - 1],
            h_prime: one.map(|k| seal.h_primes()[k]),
            h_prime_cavities: multi.then(|| seal.h_primes().to_vec()),
            p_c: one.map(|k| seal.cavity_pressures()[k]),
            cavity_pressures: multi.then(|| seal.cavity_pressures().to_vec()),
            rho_c: one.map(|k| seal.cavity_densities()[k]),
            a_c: seal.a_c(),
            m_dot: seal.m_dot(),
            m_dot_per_length: seal.m_dot_per_length(),
            inlet_choked: choked[0],
            exit_choked: choked[n - 1],
            choked_fins: multi.then(|| (1..=n).filter(|&j| choked[j - 1]).collect()),
            cavity_swirl: case.swirl().to_vec(),
            cavity_swirl_stationary: case.swirl_stationary().map(<[f64]>::to_vec),
            fin_gaps: match case.drawing() {
                Some(d) => d
                    .fins
                    .iter()
                    .map(|f| FinJson {
                        clearance: Some(f.clearance),
                        tip_width: Some(f.tip_width),
                        cd: Some(f.cd),
                        carry_over_factor: Some(f.mu),
                        carry_over: Some(f.carry_over),
                        kappa: Some(f.kappa),
                        effective_gap: f.effective_gap,
                        gap_sensitivity: f.gap_sensitivity(),
                    })
                    .collect(),
                None => seal
                    .gaps()
                    .iter()
                    .map(|&h| FinJson {
                        clearance: None,
                        tip_width: None,
                        cd: None,
                        carry_over_factor: None,
                        carry_over: None,
                        kappa: None,
                        effective_gap: h,
                        gap_sensitivity: 1.0,
                    })
                    .collect(),
            },
            tip_radii: seal.is_stepped().then(|| seal.tip_radii().to_vec()),
            honeycomb: HoneycombJson::of(seal.geometry()),
        };
        let modes = run.modes.iter().enumerate().map(|(i, r)| mode_json(case, i, r)).collect();
        RunJson {
            case: case.source(),
            model: ModelJson {
                barotropy: run.barotropy.name(),
                exit_temperature: case.options().exit_temperature,
                throughflow_momentum: case.options().throughflow_momentum,
            },
            steady,
            modes,
            warnings: case.warnings(),
            stability: (!run.modes.is_empty()).then(|| crate::decision::Decision::of(case, run, None).beside(beside)),
        }
    }
}

/// The JSON entry of mode `i` of `case`, whose row is `r`.
pub(super) fn mode_json(case: &Case, i: usize, r: &super::ModeRow) -> ModeJson {
    let motion = || -> Option<MotionJson> {
        let mo = *case.modes().get(i)?.motion()?;
        let seal_linear::Shape::General(shape) = case.modes().get(i)?.mode().shape() else { return None };
        Some(MotionJson {
            axial: mo.axial,
            radial: mo.radial,
            rotation: mo.rotation,
            centre: mo.centre,
            gap_change: shape.gap_change().iter().map(|z| z.re).collect(),
            area_change: shape.area_change().iter().map(|z| z.re).collect(),
        })
    };
    let per_cavity = case.seal().fins() > 2 || r.general_shape;
    ModeJson {
        nd: r.nd,
        st: r.st,
        omega: r.omega,
        k: r.k,
        eh: r.groups.and_then(|g| g.eh),
        p_hat_c: r.p_hat_c,
        w_tilde: r.w_tilde,
        work_per_cycle: r.work_per_cycle,
        stable: r.stable,
        verdict: r.verdict.name(),
        damping_ratio: r.damping_ratio,
        log_decrement: r.log_decrement(),
        structural_damping: r.structural_damping,
        net_damping_ratio: r.net_damping_ratio(),
        net_verdict: r.net_verdict().map(Verdict::name),
        frequency: r.frequency,
        doppler: r.doppler.clone(),
        critical_swirl: r.critical_swirl.clone(),
        cavity_work: per_cavity.then(|| r.cavity_work.clone()),
        omega_cavities: per_cavity.then(|| r.omega_cavities.clone()),
        motion: motion(),
    }
}

/// The `--json` document as a JSON value (other sections, such as
/// `uncertainty`, are added to it by their commands).
pub fn to_json(case: &Case, run: &RunResult) -> Value {
    to_json_beside(case, run, &crate::decision::Beside::default())
}

/// [`to_json`] with what the run has `beside` the nominal point (a
/// `[sweep]`'s operating line, the Monte Carlo) in its decision.
pub fn to_json_beside(case: &Case, run: &RunResult, beside: &crate::decision::Beside) -> Value {
    serde_json::to_value(RunJson::new(case, run, beside)).unwrap_or(Value::Null)
}
