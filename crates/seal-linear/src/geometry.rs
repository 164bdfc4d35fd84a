//! The validated geometry of an N-fin labyrinth (docs/theory.md §8, §14):
//! pitch, a height per cavity, an effective gap and a tip radius per fin
//! (equal radii for a straight seal, their own for a stepped one), the side
//! of the land, and the fin and cavity positions along the flow; and the
//! gap and area changes of a rigid motion of the fin carrier (the chord
//! rule, §14).

use crate::error::LinearError;
use crate::honeycomb::{CELL_RATIO_MAX, Honeycomb};
use crate::mode::GeneralShape;
use crate::two_fin::SealGeometry;
use faer::c64;
use seal_flow::ParamError;
use seal_flow::param::check;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which side of the fin tips the land (the stationary seal surface the
/// fins face) is on (docs/theory.md §14).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Land {
    /// Radially outside the tips (fins on the inner part): a gap opens when
    /// the carrier moves inward.
    #[default]
    Outside,
    /// Radially inside the tips (fins on the outer part); the kinematics
    /// measure r toward the land.
    Inside,
}

impl Land {
    /// +1 outside, −1 inside: the sign that turns r into the coordinate
    /// measured toward the land.
    pub fn sign(self) -> f64 {
        match self {
            Land::Outside => 1.0,
            Land::Inside => -1.0,
        }
    }

    /// "outside" or "inside", as the case file writes it.
    pub fn name(self) -> &'static str {
        match self {
            Land::Outside => "outside",
            Land::Inside => "inside",
        }
    }
}

/// A rigid motion of the fin carrier in the meridional plane per unit modal
/// amplitude (docs/theory.md §14): an axial translation (m, + toward the
/// low-pressure side), a radial translation (m, + outward) and a rotation
/// (rad) about `centre` = (z_c, r_c) (m: z from the seal midpoint along the
/// flow, r absolute). A point (z, r) moves by
/// (u_z − θ(r − r_c), u_r + θ(z − z_c)), r measured toward the land.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Motion {
    /// u_z, m per unit amplitude.
    pub axial: f64,
    /// u_r, m per unit amplitude, + outward.
    pub radial: f64,
    /// θ, rad per unit amplitude.
    pub rotation: f64,
    /// (z_c, r_c), m.
    pub centre: [f64; 2],
}

impl Motion {
    /// A rigid rotation of one radian about (z_c, r_c).
    pub fn rotation_about(z_c: f64, r_c: f64) -> Self {
        Self { axial: 0.0, radial: 0.0, rotation: 1.0, centre: [z_c, r_c] }
    }
}

/// A land normal within this angle (rad) of the radial direction is radial:
/// CAD exports cos 90° as 6.1e-17, and single precision leaves 1e-7, where
/// the user drew a cylindrical land. 1e-6 rad is 0.2 arc seconds.
pub const RADIAL_NORMAL_TOLERANCE: f64 = 1e-6;

/// The unit normal `[n_z, n_r]` as the geometry keeps it: normalised, and
/// exactly radial ([0, ±1]) within [`RADIAL_NORMAL_TOLERANCE`] of radial;
/// `None` for a zero or non-finite vector.
pub fn unit_normal([nz, nr]: [f64; 2]) -> Option<[f64; 2]> {
    let len = nz.hypot(nr);
    if !(nz.is_finite() && nr.is_finite() && len > 0.0 && len.is_finite()) {
        return None;
    }
    let (nz, nr) = (nz / len, nr / len);
    // |n_z| is the sine of the angle from radial.
    Some(if nz.abs() <= RADIAL_NORMAL_TOLERANCE { [0.0, nr.signum()] } else { [nz, nr] })
}

/// Whether a fin with land normal `normal` (as given; see [`unit_normal`])
/// faces a riser on `land`'s side: the normal is not the radial one toward
/// the land. A zero or non-finite normal is no riser (the geometry refuses it).
pub fn normal_faces_riser(normal: [f64; 2], land: Land) -> bool {
    unit_normal(normal).is_some_and(|[nz, nr]| !(nz == 0.0 && land.sign() * nr > 0.0))
}

/// Validated N-fin geometry, metres.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MultiGeometry {
    /// Reference radius R (the mean tip radius), m.
    radius: f64,
    /// Tip radius R_j of every fin, m (all R for a straight seal).
    tip_radii: Vec<f64>,
    /// Every tip radius is the same (kept: the per-cavity hot paths ask).
    #[serde(skip)]
    straight: bool,
    /// The side of the land.
    land: Land,
    /// Unit normal (n_z, n_r) from each fin's tip toward its land; `None`:
    /// cylindrical lands (n = +e_r toward the land).
    land_normals: Option<Vec<[f64; 2]>>,
    /// Fin pitch L (every cavity's length), m.
    pitch: f64,
    /// Cavity heights s_k, k = 1..N−1, m.
    heights: Vec<f64>,
    /// Effective gaps H_j = C_d·H, j = 1..N (fin 1 on the high-pressure side), m.
    gaps: Vec<f64>,
    /// Honeycomb cells in the land over the cavities (docs/theory.md §15);
    /// `None`: smooth lands.
    #[serde(skip_serializing_if = "Option::is_none")]
    honeycomb: Option<Honeycomb>,
}

/// Read access to the validated fields.
impl MultiGeometry {
    /// Seal radius R, m: the mean tip radius of a stepped seal, the one
    /// that St and k are quoted at.
    #[inline]
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// Tip radius R_j of every fin, m.
    #[inline]
    pub fn tip_radii(&self) -> &[f64] {
        &self.tip_radii
    }

    /// The side of the land.
    #[inline]
    pub fn land(&self) -> Land {
        self.land
    }

    /// The unit normals from each tip toward its land, when given.
    #[inline]
    pub fn land_normals(&self) -> Option<&[[f64; 2]]> {
        self.land_normals.as_deref()
    }

    /// Fin pitch L (every cavity's length), m.
    #[inline]
    pub fn pitch(&self) -> f64 {
        self.pitch
    }

    /// Cavity heights s_k, k = 1..N−1, m.
    #[inline]
    pub fn heights(&self) -> &[f64] {
        &self.heights
    }

    /// Effective gaps H_j = C_d·H, j = 1..N (fin 1 on the high-pressure side), m.
    #[inline]
    pub fn gaps(&self) -> &[f64] {
        &self.gaps
    }

    /// The honeycomb cells in the land, when the land has them.
    #[inline]
    pub fn honeycomb(&self) -> Option<&Honeycomb> {
        self.honeycomb.as_ref()
    }
}

impl MultiGeometry {
    /// Validates the geometry: at least 2 fins, one height per cavity.
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `radius`, `pitch`, `heights` or `gaps`.
    pub fn new(radius: f64, pitch: f64, heights: Vec<f64>, gaps: Vec<f64>) -> Result<Self, LinearError> {
        let radius = check::positive("radius", radius)?;
        let pitch = check::positive("pitch", pitch)?;
        if gaps.len() < 2 {
            return Err(
                ParamError { name: "gaps", value: gaps.len() as f64, range: "a list of at least 2 fins" }.into()
            );
        }
        for &h in &gaps {
            check::positive("gaps", h)?;
        }
        check::count("heights", heights.len(), gaps.len() - 1, "one height per cavity (one fewer than gaps)")?;
        for &s in &heights {
            check::positive("heights", s)?;
        }
        let tip_radii = vec![radius; gaps.len()];
        Ok(Self {
            radius,
            tip_radii,
            straight: true,
            land: Land::Outside,
            land_normals: None,
            pitch,
            heights,
            gaps,
            honeycomb: None,
        })
    }

    /// The geometry of a two-fin seal: one cavity of height s between gaps
    /// H1 and H2, at one radius (everything `SealGeometry::new` accepts).
    #[deprecated(since = "0.4.0", note = "use `MultiGeometry::new(radius, pitch, vec![height], vec![h1, h2])`")]
    pub fn from_two_fin(g: &SealGeometry) -> Self {
        Self::of_two_fin(g)
    }

    /// [`MultiGeometry::from_two_fin`], for the crate's own closed form.
    pub(crate) fn of_two_fin(g: &SealGeometry) -> Self {
        let radius = g.radius();
        Self {
            radius,
            tip_radii: vec![radius; 2],
            straight: true,
            land: Land::Outside,
            land_normals: None,
            pitch: g.pitch(),
            heights: vec![g.height()],
            gaps: vec![g.gap_inlet(), g.gap_exit()],
            honeycomb: None,
        }
    }

    /// A stepped geometry (docs/theory.md §14): each fin at its own tip
    /// radius, the land on `land`'s side, optionally a normal per fin from
    /// its tip toward its land (normalised here; a fin facing a step riser
    /// has n = (±1, 0)). Equal radii without normals give [`Self::new`].
    ///
    /// # Errors
    /// As [`Self::new`], [`LinearError::Param`] naming `tip_radii` (one per
    /// fin, positive) or `land_normals` (one finite vector per fin),
    /// [`LinearError::ZeroNormal`] for a zero normal, and
    /// [`LinearError::TipRadii`] for a step of half the mean radius or more,
    /// or, with the land inside, a tip radius not above its gap. A normal
    /// within [`RADIAL_NORMAL_TOLERANCE`] of radial is kept as radial.
    pub fn stepped(
        tip_radii: Vec<f64>,
        pitch: f64,
        heights: Vec<f64>,
        gaps: Vec<f64>,
        land: Land,
        land_normals: Option<Vec<[f64; 2]>>,
    ) -> Result<Self, LinearError> {
        for &r in &tip_radii {
            check::positive("tip_radii", r)?;
        }
        check::count("tip_radii", tip_radii.len(), gaps.len(), "one radius per fin")?;
        // Radii near the largest double would overflow their sum: then
        // summed as fractions (which would underflow the smallest ones).
        let n = tip_radii.len() as f64;
        let sum = tip_radii.iter().sum::<f64>();
        let mean = if sum.is_finite() { sum / n } else { tip_radii.iter().map(|r| r / n).sum::<f64>() };
        let mut g = Self::new(mean, pitch, heights, gaps)?;
        let show = seal_flow::param::show_digits;
        // A step of half the mean radius or more is no stepped labyrinth
        // (the cavity's mean radius R̄_k no longer stands for its wall).
        if let Some(j) = (1..tip_radii.len())
            .find(|&j| tip_radii[j] != tip_radii[j - 1] && (tip_radii[j] - tip_radii[j - 1]).abs() >= 0.5 * mean)
        {
            return Err(LinearError::TipRadii {
                why: format!(
                    "fin {} steps by {} m from fin {j} ({} m to {} m): each step must be below half the mean tip radius, {} m",
                    j + 1,
                    show((tip_radii[j] - tip_radii[j - 1]).abs(), 5),
                    show(tip_radii[j - 1], 5),
                    show(tip_radii[j], 5),
                    show(0.5 * mean, 5)
                ),
            });
        }
        // A land inside the tips sits at R_j − H_j, which must be a radius.
        if land == Land::Inside
            && let Some(j) = (0..tip_radii.len()).find(|&j| tip_radii[j] <= g.gaps[j])
        {
            return Err(LinearError::TipRadii {
                why: format!(
                    "fin {}'s tip radius {} m is not above its gap {} m, so the land inside the tips (land = \"inside\") would sit at a radius <= 0: give tip radii above the gaps",
                    j + 1,
                    show(tip_radii[j], 5),
                    show(g.gaps[j], 5)
                ),
            });
        }
        let normals = match land_normals {
            None => None,
            Some(v) => {
                check::count("land_normals", v.len(), g.fins(), "one [n_z, n_r] per fin")?;
                let mut out = Vec::with_capacity(v.len());
                for (j, n) in v.into_iter().enumerate() {
                    check::finite("land_normals", n[0])?;
                    check::finite("land_normals", n[1])?;
                    let Some(unit) = unit_normal(n) else {
                        return Err(LinearError::ZeroNormal { fin: j + 1 });
                    };
                    out.push(unit);
                }
                Some(out)
            }
        };
        g.straight = tip_radii.iter().all(|&r| r == tip_radii[0]);
        g.tip_radii = tip_radii;
        g.land = land;
        g.land_normals = normals;
        Ok(g)
    }

    /// The same geometry with honeycomb cells in the land over its cavities
    /// (docs/theory.md §15); cells of depth 0 everywhere are a smooth land
    /// (`None` is kept).
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `cell_depth` for a count other than one
    /// per cavity, or a cell volume above [`CELL_RATIO_MAX`] times its
    /// cavity's.
    pub fn with_honeycomb(mut self, honeycomb: Honeycomb) -> Result<Self, LinearError> {
        check::count(
            "cell_depth",
            honeycomb.depths().len(),
            self.cavities(),
            "one depth per cavity (one fewer than the fins)",
        )?;
        for (c, &d) in honeycomb.depths().iter().enumerate() {
            let ratio = honeycomb.open_fraction() * d / self.heights[c];
            if ratio > CELL_RATIO_MAX {
                return Err(ParamError {
                    name: "cell_depth",
                    value: d,
                    range: "at most 100 x height / open_fraction, so that the cells hold at most 100 times the cavity's volume",
                }
                .into());
            }
        }
        self.honeycomb = honeycomb.any().then_some(honeycomb);
        Ok(self)
    }

    /// The same geometry with other effective gaps (a sweep point, a
    /// sample): every other input, the land's cells with it, kept.
    ///
    /// # Errors
    /// As [`MultiGeometry::stepped`].
    pub fn with_gaps(&self, gaps: Vec<f64>) -> Result<Self, LinearError> {
        let g = Self::stepped(self.tip_radii.clone(), self.pitch, self.heights.clone(), gaps, self.land, None)?;
        // The normals as validated (unit already: not normalised twice).
        Ok(Self { land_normals: self.land_normals.clone(), honeycomb: self.honeycomb.clone(), ..g })
    }

    /// The meridional area s_k L of cavity `c` (0-based), m² per unit
    /// circumference: its volume per unit length before the radius ratio
    /// of a stepped seal (docs/theory.md §8, §14). The one place it is formed.
    #[inline]
    pub fn cavity_area(&self, c: usize) -> f64 {
        self.heights[c] * self.pitch
    }

    /// φ_k = V_h,k/V_k = φ_open d_k/s_k of cavity `c` (0-based): the cells'
    /// volume over the cavity's (docs/theory.md §15); 0 for a smooth land.
    #[inline]
    pub fn cell_ratio(&self, c: usize) -> f64 {
        self.honeycomb.as_ref().map_or(0.0, |h| h.open_fraction() * h.depths()[c] / self.heights[c])
    }

    /// Whether every fin has the same tip radius (a straight seal): then
    /// the §8–§10 rows hold as they are, and two fins take the closed form.
    pub fn is_straight(&self) -> bool {
        self.straight
    }

    /// Whether a rigid rotation's gap changes depend on the radius r_c of
    /// its centre (docs/theory.md §14): fins at different radii, or a fin
    /// whose land normal is not the radial one toward the land (a fin
    /// facing a step riser, δH_j = −u·n_j). Otherwise a rotation about z_c
    /// is §10's torsion, δH_j = z_c − ξ_j and δA_k = L(z_c − ξ̄_k), for
    /// every r_c, and a [`crate::Shape::Torsion`] mode holds.
    pub fn rotation_needs_centre_radius(&self) -> bool {
        !self.straight || (0..self.fins()).any(|j| self.faces_riser(j))
    }

    /// Whether fin `j` (0-based) faces anything but the cylinder toward its
    /// land: its land normal, when given, is not the radial one toward the
    /// land's side (+e_r for a land outside, −e_r inside; a riser has
    /// n = (±1, 0)).
    pub fn faces_riser(&self, j: usize) -> bool {
        self.land_normals.as_ref().and_then(|n| n.get(j)).is_some_and(|&n| normal_faces_riser(n, self.land))
    }

    /// The mean radius R̄_k of cavity `c` (0-based) that the rows use, m:
    /// the reference radius R itself for a straight seal (not the mean of
    /// equal tip radii re-added, which can differ from R in its last bit),
    /// [`Self::cavity_radius`] for a stepped one.
    #[inline]
    pub fn mean_radius(&self, c: usize) -> f64 {
        if self.straight { self.radius } else { self.cavity_radius(c) }
    }

    /// Mean radius R̄_k = (R_k + R_{k+1})/2 of cavity `c` (0-based), m.
    #[inline]
    pub fn cavity_radius(&self, c: usize) -> f64 {
        0.5 * (self.tip_radii[c] + self.tip_radii[c + 1])
    }

    /// The gap and area changes of a rigid motion of the fin carrier
    /// (docs/theory.md §14), per unit modal amplitude. With r measured
    /// toward the land (r → −r for a land inside) and u the displacement:
    /// fin j's gap changes by δH_j = −u(tip_j)·n_j (n_j = +e_r unless a
    /// land normal is given), and cavity k's cross-section by the chord
    /// rule δA_k = −ℓ_k u(m_k)·n_k = Δr_k u_z(m_k) − L u_r(m_k), the chord
    /// from tip k to tip k+1 (length ℓ_k, midpoint m_k, unit normal n_k =
    /// (−Δr_k, L)/ℓ_k toward the land, Δr_k = r_{k+1} − r_k). Exact to first
    /// order: a rigid motion is divergence free, so the flux through the
    /// carrier's wetted boundary is the flux through the chord, and u is
    /// linear along it.
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `motion` when an entry is not finite
    /// or the motion changes nothing.
    pub fn rigid_shape(&self, motion: &Motion) -> Result<GeneralShape, LinearError> {
        let Motion { axial, radial, rotation, centre: [zc, rc] } = *motion;
        for v in [axial, radial, rotation, zc, rc] {
            check::finite("motion", v)?;
        }
        let s = self.land.sign();
        let (u_r, r_c) = (s * radial, s * rc);
        let u = |z: f64, r: f64| (axial - rotation * (r - r_c), u_r + rotation * (z - zc));
        let tip = |j: usize| (self.fin_position(j + 1), s * self.tip_radii[j]);
        let gap: Vec<c64> = (0..self.fins())
            .map(|j| {
                let (z, r) = tip(j);
                let (nz, nr) = match &self.land_normals {
                    Some(n) => (n[j][0], s * n[j][1]),
                    None => (0.0, 1.0),
                };
                let (uz, ur) = u(z, r);
                c64::new(-(uz * nz + ur * nr) + 0.0, 0.0)
            })
            .collect();
        let area: Vec<c64> = (0..self.cavities())
            .map(|c| {
                let ((z0, r0), (z1, r1)) = (tip(c), tip(c + 1));
                let (uz, ur) = u(0.5 * (z0 + z1), 0.5 * (r0 + r1));
                c64::new((r1 - r0) * uz - (z1 - z0) * ur + 0.0, 0.0)
            })
            .collect();
        GeneralShape::new(gap, area).map_err(|_| {
            ParamError { name: "motion", value: 0.0, range: "a motion that moves a gap or a cavity wall" }.into()
        })
    }

    /// Number of fins N.
    pub fn fins(&self) -> usize {
        self.gaps.len()
    }

    /// Number of cavities N − 1.
    pub fn cavities(&self) -> usize {
        self.gaps.len() - 1
    }

    /// Position ξ_j of fin j (1-based) from the seal midpoint along the flow, m.
    pub fn fin_position(&self, j: usize) -> f64 {
        (j as f64 - 1.0 - 0.5 * (self.fins() as f64 - 1.0)) * self.pitch
    }

    /// Midpoint ξ̄_k of cavity k (1-based), m.
    pub fn cavity_midpoint(&self, k: usize) -> f64 {
        0.5 * (self.fin_position(k) + self.fin_position(k + 1))
    }

    /// Seal surface of one cavity S = 2πRL, m² (at the reference radius).
    pub fn surface(&self) -> f64 {
        2.0 * PI * self.radius * self.pitch
    }

    /// The gaps weighted by the tip radii, R_j H_j/R (m): the steady state of
    /// a stepped seal is §8's with these (one total flow through 2πR_j H_j).
    pub fn weighted_gaps(&self) -> Vec<f64> {
        self.gaps.iter().zip(&self.tip_radii).map(|(h, r)| h * r / self.radius).collect()
    }
}
