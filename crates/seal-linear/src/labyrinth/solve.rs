//! The solve of one mode of a [`Labyrinth`]: its per-cavity inputs, the
//! cavity rows, the block solve or the summary solve, and the result
//! (docs/theory.md §8–§10, §14, §15).

use super::{Labyrinth, LabyrinthResult, ModeScalars, ModeSummary};
use crate::cavity::{Barotropy, Options};
use crate::error::LinearError;
use crate::mode::{Mode, Shape};
use crate::rows::{BlockStore, Rows, summarize};
use crate::verdict::Totals;
use crate::verdict::Verdict;
use faer::c64;
use seal_flow::ParamError;
use seal_flow::param::check;
use std::f64::consts::PI;

/// Reusable storage for N-fin solves: O(N), no allocation after the first
/// solve of a given size.
#[derive(Debug, Clone, Default)]
pub struct MultiWorkspace {
    inputs: Inputs,
    store: BlockStore,
    x: Vec<[c64; 3]>,
}

/// The per-fin and per-cavity inputs of one mode's rows.
#[derive(Debug, Clone, Default)]
struct Inputs {
    a: Vec<c64>,
    fv: Vec<c64>,
    omega: Vec<f64>,
    doppler: Vec<f64>,
    sigma: Vec<f64>,
    /// The cells' storage Ω_k (ω_land,k/ω)(γ/n) φ_k (§15); empty for
    /// smooth lands.
    cells: Vec<f64>,
}

/// Which of a mode's inputs are those of the mode solved just before it
/// in the same workspace on the same labyrinth, and are not formed again
/// ([`Labyrinth::scalars_each`]): the cavities' Ω_k where the frequency
/// is the same bits, the forcing ã_j and F_v,k where the shape is.
#[derive(Debug, Clone, Copy, Default)]
struct Reuse {
    omega: bool,
    forcing: bool,
}

impl Reuse {
    /// Everything formed afresh: any solve that is not one of a run.
    const NONE: Reuse = Reuse { omega: false, forcing: false };

    /// What `mode` shares with `before`, the mode solved just before it:
    /// bit for bit (a torsion centre of −0 is not one of +0), so that the
    /// inputs kept are the ones `mode` would form.
    fn between(before: &Mode, mode: &Mode) -> Reuse {
        Reuse { omega: before.frequency().to_bits() == mode.frequency().to_bits(), forcing: before.same_shape(mode) }
    }
}

impl MultiWorkspace {
    /// An empty workspace; it grows to the first system it solves.
    pub fn new() -> Self {
        Self::default()
    }
}

impl Labyrinth {
    /// σ = ND a_c/(ωR) = 1/St at the reference radius R (Eq. 15; 0 at
    /// ND 0): the one place the block solve and the case's checks form it.
    #[inline]
    fn sigma(&self, mode: &Mode) -> f64 {
        let nd = f64::from(mode.nodal_diameter());
        if mode.nodal_diameter() == 0 { 0.0 } else { nd * self.steady.a_c / (mode.omega() * self.geometry.radius()) }
    }

    /// St = ωR/(ND a_c) of `mode` at the reference radius R (Eq. 15),
    /// signed like ND, as the block solve's result gives it; `None` at ND 0.
    /// (The two-fin closed form gives the paper's group of the same name,
    /// equal to rounding.)
    pub fn strouhal(&self, mode: &Mode) -> Option<f64> {
        let sigma = self.sigma(mode);
        (sigma != 0.0).then(|| 1.0 / sigma)
    }

    /// Evaluates `mode` with a fresh workspace.
    ///
    /// # Errors
    /// [`LinearError::Singular`] for a singular system.
    pub fn evaluate(
        &self,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<LabyrinthResult, LinearError> {
        self.evaluate_in(&mut MultiWorkspace::new(), mode, barotropy, options)
    }

    /// Fills the per-fin and per-cavity inputs of `mode` with the cavities
    /// swirling at `swirl` (m/s, one per cavity); σ_k = σ R/R̄_k per cavity
    /// from σ at the reference radius R (docs/theory.md §14). What `reuse`
    /// says is the mode before's is kept as it is: those inputs are a
    /// function of the frequency, or of the shape, alone.
    fn prepare(&self, ws: &mut Inputs, mode: &Mode, swirl: &[f64], reuse: Reuse) -> Result<(), LinearError> {
        let geo = &self.geometry;
        let nc = geo.cavities();
        let w = mode.omega();
        let nd = f64::from(mode.nodal_diameter());
        let sigma = self.sigma(mode);
        if !reuse.omega {
            ws.omega.clear();
            ws.omega.extend((0..nc).map(|c| self.omega_of(c, w)));
        }
        // The Doppler ratio ω_f,k/ω = 1 − ND U_k/(ω R̄_k) and σ_k (§9, §14).
        ws.doppler.clear();
        // The same shift for the land's frequency (§15): 1 − ND U_land,k/(ω R̄_k).
        let shifted = |c: usize, u: f64| 1.0 - nd * u / (w * geo.radius() * self.radius_ratio(c));
        if swirl.iter().all(|&u| u == 0.0) {
            // 1 − (±0) is exactly 1: no division per cavity.
            ws.doppler.resize(nc, 1.0);
        } else {
            ws.doppler.extend(swirl.iter().enumerate().map(|(c, &u)| shifted(c, u)));
        }
        ws.sigma.clear();
        if geo.is_straight() {
            // R̄_k/R is exactly 1 and σ/1 exactly σ.
            ws.sigma.resize(nc, sigma);
        } else {
            ws.sigma.extend((0..nc).map(|c| sigma / self.radius_ratio(c)));
        }
        // The cells' storage at the frequency the land sees (§15):
        // Ω_k (1 − ND U_land,k/(ω R̄_k)) (γ/n) φ_k.
        ws.cells.clear();
        if let Some(cells) = geo.honeycomb() {
            let factor = cells.process().storage_factor(self.gas.gamma());
            let speeds = land_speed(cells, mode.nodal_diameter())?;
            ws.cells.extend(
                (0..nc).map(|c| ws.omega[c] * shifted(c, speeds.map_or(0.0, |s| s[c])) * factor * geo.cell_ratio(c)),
            );
        }
        // The forcing of a shape the mode before had (and passed the
        // checks below with) is the same.
        if !reuse.forcing {
            ws.a.clear();
            ws.fv.clear();
            match mode.shape() {
                Shape::Torsion { centre } if geo.rotation_needs_centre_radius() => {
                    return Err(ParamError {
                        name: "torsion_centre",
                        value: *centre,
                        range: "a rigid motion with the centre's radius for a stepped seal or a fin facing a riser (MultiGeometry::rigid_shape): its gap changes depend on r_c",
                    }
                    .into());
                }
                Shape::Torsion { centre: r } => {
                    ws.a.extend((1..=geo.fins()).map(|j| c64::new((r - geo.fin_position(j)) / geo.gaps()[j - 1], 0.0)));
                    ws.fv.extend((1..=nc).map(|k| c64::new((r - geo.cavity_midpoint(k)) / geo.heights()[k - 1], 0.0)));
                }
                Shape::General(shape) => {
                    check::count("gap_change", shape.gap_change().len(), geo.fins(), "one value per fin of the seal")?;
                    ws.a.extend(shape.gap_change().iter().zip(geo.gaps()).map(|(d, h)| d / h));
                    ws.fv.extend(shape.area_change().iter().zip(geo.heights()).map(|(d, s)| d / (s * geo.pitch())));
                }
            }
        }
        Ok(())
    }

    /// The fast path's check of what `prepare` refuses: a land speed that
    /// is not known at ND ≠ 0 over cells.
    fn check_land_speed(&self, mode: &Mode) -> Result<(), LinearError> {
        match self.geometry.honeycomb() {
            Some(cells) => land_speed(cells, mode.nodal_diameter()).map(|_| ()),
            None => Ok(()),
        }
    }

    fn rows<'a>(&'a self, ws: &'a Inputs, barotropy: Barotropy, options: Options) -> Rows<'a> {
        Rows {
            gamma: self.gas.gamma(),
            g: &self.steady.state.g,
            omega: &ws.omega,
            doppler: &ws.doppler,
            sigma: &ws.sigma,
            gap_forcing: &ws.a,
            volume_forcing: &ws.fv,
            inflow: (!self.inflow.is_empty()).then_some(&self.inflow[..]),
            cells: (!ws.cells.is_empty()).then_some(&ws.cells[..]),
            barotropy,
            options,
        }
    }

    /// Evaluates `mode` in a reusable workspace: two fins at one radius by
    /// the paper's closed form (crate-private: the 3×3 system of a
    /// rigid rotation, the N = 2 rows of a general shape), any other seal
    /// by the O(N) block solve of the cavity rows (docs/theory.md §8).
    ///
    /// # Errors
    /// [`LinearError::Singular`] for a singular system; [`LinearError::Param`]
    /// for a shape of the wrong size or a result that overflows.
    pub fn evaluate_in(
        &self,
        ws: &mut MultiWorkspace,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<LabyrinthResult, LinearError> {
        match self.closed_form() {
            Some(seal) => {
                self.check_land_speed(mode)?;
                seal.evaluate(mode, barotropy, options).map(LabyrinthResult::from_two_fin)
            }
            None => self.evaluate_swirl_in(ws, mode, barotropy, options, &self.swirl),
        }
    }

    /// The numbers of [`Labyrinth::evaluate_in`] that are one per mode, bit
    /// for bit, by the same solve, without the per-cavity lists: nothing is
    /// allocated once the workspace has grown. What a table of many modes
    /// reads (`run --csv`, through [`Labyrinth::scalars_each`]).
    ///
    /// # Errors
    /// As [`Labyrinth::evaluate_in`].
    pub fn scalars_in(
        &self,
        ws: &mut MultiWorkspace,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<ModeScalars, LinearError> {
        self.scalars_reusing(ws, mode, barotropy, options, Reuse::NONE)
    }

    /// [`Labyrinth::scalars_in`] of each of `modes` in turn in `ws`: the
    /// same numbers and errors, bit for bit, with what depends on the
    /// frequency alone (each cavity's Ω_k, Eq. 14) or on the shape alone
    /// (the forcing ã_j and F_v,k) formed once for a run of modes that
    /// share it, as an ND list of one frequency and one torsion centre
    /// does: an eighth of a ten-cavity mode's instructions.
    pub fn scalars_each<'a>(
        &'a self,
        ws: &'a mut MultiWorkspace,
        modes: impl IntoIterator<Item = &'a Mode> + 'a,
        barotropy: Barotropy,
        options: Options,
    ) -> impl Iterator<Item = Result<ModeScalars, LinearError>> + 'a {
        // The mode solved just before, while its inputs are whole in `ws`
        // (a failed solve may have left them half formed).
        let mut before: Option<&'a Mode> = None;
        modes.into_iter().map(move |mode| {
            let reuse = before.map_or(Reuse::NONE, |b| Reuse::between(b, mode));
            let s = self.scalars_reusing(ws, mode, barotropy, options, reuse);
            before = s.is_ok().then_some(mode);
            s
        })
    }

    /// [`Labyrinth::scalars_in`], keeping the inputs `reuse` names.
    fn scalars_reusing(
        &self,
        ws: &mut MultiWorkspace,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
        reuse: Reuse,
    ) -> Result<ModeScalars, LinearError> {
        if let Some(seal) = self.closed_form() {
            self.check_land_speed(mode)?;
            return seal.evaluate(mode, barotropy, options).map(|r| ModeScalars::from_two_fin(&r));
        }
        let residual = self.block_solve(ws, mode, barotropy, options, &self.swirl, reuse)?;
        let (work_unit, scale_unit) = self.work_units(mode, &ws.x, |_| {});
        let t = self.totals(mode, work_unit, scale_unit)?;
        Ok(ModeScalars {
            st: self.strouhal(mode),
            omega: ws.inputs.omega.first().copied().unwrap_or(0.0),
            groups: None,
            p_hat_c: None,
            w_tilde: None,
            work_per_cycle: t.work,
            work_scale: t.scale,
            verdict: t.verdict,
            damping_ratio: t.damping_ratio,
            residual,
        })
    }

    /// W, the verdict and ζ of `mode` by the summary solve (the `labyrinth`
    /// module's `summarize`): the elimination forward only, with W's sum
    /// folded into it and a certificate of backward stability accumulated
    /// on the way (the growth of the elimination, O(1) per cavity). Where
    /// the certificate fails it takes the full solve
    /// ([`Labyrinth::scalars_in`], nothing allocated) with its own bound or
    /// measured residual, so the answer is always one
    /// [`crate::RESIDUAL_TOL`] vouches for. Equal to
    /// [`Labyrinth::evaluate_in`]'s W to rounding.
    ///
    /// # Errors
    /// As [`Labyrinth::evaluate_in`].
    pub fn summary_in(
        &self,
        ws: &mut MultiWorkspace,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<ModeSummary, LinearError> {
        if self.closed_form().is_some() {
            // Two fins: the 3×3 closed-form solve is O(1) already.
            return self.scalars_in(ws, mode, barotropy, options).map(|s| ModeSummary::of(&s));
        }
        self.prepare(&mut ws.inputs, mode, &self.swirl, Reuse::NONE)?;
        let rows = self.rows(&ws.inputs, barotropy, options);
        // W_k = 2π² R̄_k p_k Im(P_k conj δA_k) with δA_k = s_k L F_v,k (the
        // volume forcing the rows were given): Im(c_k P_k), c_k = w_k conj F_v,k,
        // and the verdict's scale w_k |F_v,k|.
        let (fv, ww) = (&ws.inputs.fv, &self.work_weights);
        let weight = |c: usize| -> (c64, f64) {
            let f = fv[c];
            (f.conj() * ww[c], ww[c] * (f.re * f.re + f.im * f.im).sqrt())
        };
        if let Some(s) = summarize(&rows, weight) {
            let t = self.totals(mode, s.sum.im + 0.0, s.scale)?;
            return Ok(ModeSummary {
                work_per_cycle: t.work,
                work_scale: t.scale,
                verdict: t.verdict,
                damping_ratio: t.damping_ratio,
                backward_error: s.bound,
                certified: true,
            });
        }
        self.scalars_in(ws, mode, barotropy, options).map(|s| ModeSummary::of(&s))
    }

    /// The block solve of `mode`'s rows with the cavities swirling at
    /// `swirl`, the solution left in `ws` (its inputs kept as `reuse`
    /// says); returns its backward error.
    fn block_solve(
        &self,
        ws: &mut MultiWorkspace,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
        swirl: &[f64],
        reuse: Reuse,
    ) -> Result<f64, LinearError> {
        self.prepare(&mut ws.inputs, mode, swirl, reuse)?;
        let rows = self.rows(&ws.inputs, barotropy, options);
        crate::rows::solve(&rows, &mut ws.store, &mut ws.x)
    }

    /// The block solve of `mode` (whatever N: no two-fin fast path) with the
    /// cavities swirling at `swirl` (m/s, one per cavity) instead of the
    /// seal's own swirl.
    pub(crate) fn evaluate_swirl_in(
        &self,
        ws: &mut MultiWorkspace,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
        swirl: &[f64],
    ) -> Result<LabyrinthResult, LinearError> {
        let residual = self.block_solve(ws, mode, barotropy, options, swirl, Reuse::NONE)?;
        self.result(&ws.inputs, mode, barotropy, &ws.x, residual)
    }

    /// The same evaluation by a dense faer LU of the whole system (O(N³)):
    /// the cross-check of [`Labyrinth::evaluate_in`].
    ///
    /// # Errors
    /// As [`Labyrinth::evaluate_in`].
    pub fn evaluate_dense(
        &self,
        mode: &Mode,
        barotropy: Barotropy,
        options: Options,
    ) -> Result<LabyrinthResult, LinearError> {
        let mut inputs = Inputs::default();
        self.prepare(&mut inputs, mode, &self.swirl, Reuse::NONE)?;
        let (x, residual) = crate::rows::solve_dense(&self.rows(&inputs, barotropy, options))?;
        self.result(&inputs, mode, barotropy, &x, residual)
    }

    /// δA_k of cavity `c` (0-based) per unit modal amplitude: L(r − ξ̄_k)
    /// for a torsion, the shape's own otherwise.
    #[inline(always)]
    fn area_change(&self, mode: &Mode, c: usize) -> c64 {
        let geo = &self.geometry;
        match mode.shape() {
            Shape::Torsion { centre: r } => c64::new(geo.pitch() * (r - geo.cavity_midpoint(c + 1)), 0.0),
            Shape::General(shape) => shape.area_change()[c],
        }
    }

    /// W, its scale, the verdict and ζ from the work and the scale per unit
    /// modal amplitude squared (docs/theory.md §5, §10).
    fn totals(&self, mode: &Mode, work_unit: f64, scale_unit: f64) -> Result<Totals, LinearError> {
        if !work_unit.is_finite() || !scale_unit.is_finite() {
            return Err(LinearError::Overflow { quantity: "work per cycle" });
        }
        Ok(Totals::of(mode, work_unit, scale_unit))
    }

    /// W and the verdict's scale Σ k p_k |δA_k| per unit modal amplitude
    /// squared from the cavities' solution `x`, in one pass (Eq. 32 per
    /// cavity, docs/theory.md §10), each cavity's W_k handed to `each`: the
    /// one place the block solve forms them. Per unit amplitude squared, so
    /// the verdict and ζ stay defined when Δq² underflows; W_k carries the
    /// cavity's own mean radius (§14): 2π² R̄_k. The work is +0, never −0.
    #[inline]
    fn work_units(&self, mode: &Mode, x: &[[c64; 3]], mut each: impl FnMut(f64)) -> (f64, f64) {
        let k0 = 2.0 * PI * PI * self.geometry.radius();
        let (mut work_unit, mut scale_unit) = (0.0, 0.0);
        for (c, (xc, &p)) in x.iter().zip(&self.steady.cavity_pressures).enumerate() {
            let (a, kp) = (self.area_change(mode, c), k0 * self.radius_ratio(c) * p);
            let w = kp * (xc[0] * a.conj()).im;
            work_unit += w;
            scale_unit += kp * (a.re * a.re + a.im * a.im).sqrt();
            each(w);
        }
        (work_unit + 0.0, scale_unit)
    }

    fn result(
        &self,
        ws: &Inputs,
        mode: &Mode,
        barotropy: Barotropy,
        x: &[[c64; 3]],
        residual: f64,
    ) -> Result<LabyrinthResult, LinearError> {
        let dq = mode.amplitude();
        // cavity_work holds W_k per unit amplitude² until it is scaled below.
        let mut cavity_work = Vec::with_capacity(self.geometry.cavities());
        let (work_unit, scale_unit) = self.work_units(mode, x, |w| cavity_work.push(w));
        // + 0.0: a work that is zero (no forcing) is +0, never −0.
        cavity_work.iter_mut().for_each(|w| *w = *w * dq * dq + 0.0);
        let t = self.totals(mode, work_unit, scale_unit)?;
        Ok(LabyrinthResult {
            mode: mode.clone(),
            barotropy,
            omega: ws.omega.clone(),
            doppler: ws.doppler.clone(),
            st: self.strouhal(mode),
            groups: None,
            p_hat_c: None,
            w_tilde: None,
            response: x.to_vec(),
            cavity_work,
            work_per_cycle: t.work,
            work_scale: t.scale,
            verdict: t.verdict,
            stable: t.verdict != Verdict::Unstable,
            damping_ratio: t.damping_ratio,
            residual,
        })
    }
}

/// The land speeds of `cells` for a mode at nodal diameter `nd`: `None`
/// (zero) at ND 0, where ω_land = ω whatever the land does.
///
/// # Errors
/// [`LinearError::Param`] naming `land_speed` at ND ≠ 0 when it is not
/// known (docs/theory.md §15).
fn land_speed(cells: &crate::Honeycomb, nd: i32) -> Result<Option<&[f64]>, LinearError> {
    match cells.land_speed() {
        Some(u) => Ok(Some(u)),
        None if nd == 0 => Ok(None),
        None => Err(ParamError {
            name: "land_speed",
            value: f64::from(nd),
            range: "known for a mode at ND != 0 over honeycomb cells: the cells see the frequency of their land, which moves relative to the vibrating part (give land_speed, or the rotor speed and which parts carry the fins and vibrate)",
        }
        .into()),
    }
}
