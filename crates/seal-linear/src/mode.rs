//! A vibration mode as the seal sees it (docs/theory.md §2, §10): its
//! frequency, signed nodal diameter and amplitude, and its shape, a rigid
//! rotation about a torsion centre or a general complex gap and area change
//! per unit modal amplitude, as a finite-element model gives it.

use crate::error::LinearError;
use faer::c64;
use seal_flow::ParamError;
use seal_flow::param::check;
use serde::Serialize;
use std::f64::consts::PI;

/// A mode shape per unit modal amplitude (docs/theory.md §10).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Shape {
    /// A rigid rotation about a torsion centre at `r` (m, from the cavity
    /// midpoint for two fins or the seal midpoint for N fins, + toward the
    /// low-pressure side); the modal amplitude is the rotation in radians.
    Torsion {
        /// The torsion-centre offset r, m.
        centre: f64,
    },
    /// A general shape as the finite-element model gives it.
    General(GeneralShape),
}

/// A general mode shape (docs/theory.md §10): per unit modal amplitude, the
/// complex change δH_j of every fin's effective gap (m, + opening) and δA_k of
/// every cavity's cross-section (m²/m, + the cavity grows), with the
/// convention q = Im(Q e^{iη}).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GeneralShape {
    gap_change: Vec<c64>,
    area_change: Vec<c64>,
}

impl GeneralShape {
    /// Validates a shape: at least two fins, one cavity fewer, finite entries,
    /// not all zero.
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `gap_change` or `area_change`.
    pub fn new(gap_change: Vec<c64>, area_change: Vec<c64>) -> Result<Self, LinearError> {
        if gap_change.len() < 2 {
            return Err(ParamError {
                name: "gap_change",
                value: gap_change.len() as f64,
                range: "one complex value per fin (at least 2)",
            }
            .into());
        }
        let cavities = gap_change.len() - 1;
        check::count(
            "area_change",
            area_change.len(),
            cavities,
            "one complex value per cavity (one fewer than gap_change)",
        )?;
        for z in &gap_change {
            check::finite("gap_change", z.re)?;
            check::finite("gap_change", z.im)?;
        }
        for z in &area_change {
            check::finite("area_change", z.re)?;
            check::finite("area_change", z.im)?;
        }
        if gap_change.iter().chain(&area_change).all(|z| z.re == 0.0 && z.im == 0.0) {
            return Err(ParamError { name: "gap_change", value: 0.0, range: "a shape that is not all zero" }.into());
        }
        Ok(Self { gap_change, area_change })
    }

    /// δH_j per fin, m per unit modal amplitude.
    pub fn gap_change(&self) -> &[c64] {
        &self.gap_change
    }

    /// δA_k per cavity, m²/m per unit modal amplitude.
    pub fn area_change(&self) -> &[c64] {
        &self.area_change
    }

    /// The shape multiplied by the phase factor e^{iφ} (it leaves W unchanged).
    pub fn rotated(&self, phi: f64) -> Self {
        let e = c64::new(phi.cos(), phi.sin());
        Self {
            gap_change: self.gap_change.iter().map(|z| z * e).collect(),
            area_change: self.area_change.iter().map(|z| z * e).collect(),
        }
    }
}

/// A validated vibration mode: θ = Δq sin(ωt − ND z/R) of a shape, with
/// ND signed (ND > 0 travels toward +z; docs/theory.md §9, §11).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    frequency: f64,
    nodal_diameter: i32,
    shape: Shape,
    amplitude: f64,
    modal_inertia: Option<f64>,
}

impl Mode {
    /// A rigid rotation about a torsion centre.
    ///
    /// - `frequency`: Hz (ω = 2πf), finite and > 0;
    /// - `nodal_diameter`: signed, ND > 0 travels toward +z;
    /// - `torsion_centre`: r, m, + toward the low-pressure side;
    /// - `amplitude`: Δθ, rad, > 0;
    /// - `modal_inertia`: I about the torsion centre, kg·m² (the whole ring's
    ///   ∫ i dz, so that E = ½ I ω² Δθ² for every ND and ζ = −W/(4πE)).
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `frequency` (finite, > 0),
    /// `torsion_centre` (finite), `amplitude` (finite, > 0) or
    /// `modal_inertia` (finite, > 0).
    ///
    /// # Examples
    /// ```
    /// let m = seal_linear::Mode::new(2450.0, -3, 3.95e-3, 1e-3, None).unwrap();
    /// assert_eq!(m.nodal_diameter(), -3);
    /// assert_eq!(m.torsion_centre(), Some(3.95e-3));
    /// assert!(seal_linear::Mode::new(0.0, 1, 0.0, 1e-3, None).is_err());
    /// ```
    pub fn new(
        frequency: f64,
        nodal_diameter: i32,
        torsion_centre: f64,
        amplitude: f64,
        modal_inertia: Option<f64>,
    ) -> Result<Self, LinearError> {
        let centre = check::finite("torsion_centre", torsion_centre).map_err(LinearError::from);
        Self::checked(
            frequency,
            nodal_diameter,
            centre.map(|centre| Shape::Torsion { centre }),
            amplitude,
            (modal_inertia, "modal_inertia"),
        )
    }

    /// A general shape (docs/theory.md §10) with modal amplitude Δq and an
    /// optional generalised modal mass m_q (E = ½ m_q ω² Δq²).
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `frequency`, `amplitude` or `modal_mass`.
    pub fn general(
        frequency: f64,
        nodal_diameter: i32,
        shape: GeneralShape,
        amplitude: f64,
        modal_mass: Option<f64>,
    ) -> Result<Self, LinearError> {
        Self::checked(frequency, nodal_diameter, Ok(Shape::General(shape)), amplitude, (modal_mass, "modal_mass"))
    }

    /// Both constructors' checks, in the order their errors are reported:
    /// frequency, the shape, amplitude, the modal inertia or mass (`inertia`
    /// with its field's name).
    fn checked(
        frequency: f64,
        nodal_diameter: i32,
        shape: Result<Shape, LinearError>,
        amplitude: f64,
        inertia: (Option<f64>, &'static str),
    ) -> Result<Self, LinearError> {
        Ok(Self {
            frequency: check::positive("frequency", frequency)?,
            nodal_diameter,
            shape: shape?,
            amplitude: check::positive("amplitude", amplitude)?,
            modal_inertia: inertia.0.map(|i| check::positive(inertia.1, i)).transpose()?,
        })
    }

    /// Frequency f, Hz.
    pub fn frequency(&self) -> f64 {
        self.frequency
    }

    /// Angular frequency ω = 2πf, rad/s.
    pub fn omega(&self) -> f64 {
        2.0 * PI * self.frequency
    }

    /// The signed nodal diameter.
    pub fn nodal_diameter(&self) -> i32 {
        self.nodal_diameter
    }

    /// The shape.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// The torsion centre r (m) of a rigid rotation; `None` for a general shape.
    pub fn torsion_centre(&self) -> Option<f64> {
        match self.shape {
            Shape::Torsion { centre } => Some(centre),
            Shape::General(_) => None,
        }
    }

    /// Whether `other` has this mode's shape bit for bit: the same torsion
    /// centre (−0 is not +0), or the same gap and area changes. What a run
    /// of modes that share their shape forms once (the forcing of
    /// [`crate::Labyrinth::scalars_each`]).
    ///
    /// # Examples
    /// ```
    /// let m = seal_linear::Mode::new(2450.0, 3, 3.95e-3, 1e-3, None).unwrap();
    /// assert!(m.same_shape(&m.with_nodal_diameter(4)));
    /// assert!(!m.same_shape(&m.with_torsion_centre(4e-3).unwrap()));
    /// let (plus, minus) = (m.with_torsion_centre(0.0).unwrap(), m.with_torsion_centre(-0.0).unwrap());
    /// assert!(plus.shape() == minus.shape() && !plus.same_shape(&minus));
    /// ```
    pub fn same_shape(&self, other: &Mode) -> bool {
        let same = |a: &[c64], b: &[c64]| {
            a.len() == b.len()
                && a.iter().zip(b).all(|(x, y)| x.re.to_bits() == y.re.to_bits() && x.im.to_bits() == y.im.to_bits())
        };
        match (&self.shape, &other.shape) {
            (Shape::Torsion { centre: a }, Shape::Torsion { centre: b }) => a.to_bits() == b.to_bits(),
            (Shape::General(a), Shape::General(b)) => {
                same(a.gap_change(), b.gap_change()) && same(a.area_change(), b.area_change())
            }
            _ => false,
        }
    }

    /// The modal amplitude (Δθ in rad for torsion, Δq for a general shape).
    pub fn amplitude(&self) -> f64 {
        self.amplitude
    }

    /// The modal inertia (torsion, kg·m²) or generalised modal mass (general
    /// shape), when known.
    pub fn modal_inertia(&self) -> Option<f64> {
        self.modal_inertia
    }

    /// The same mode at another frequency (Hz).
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `frequency`.
    pub fn with_frequency(&self, frequency: f64) -> Result<Self, LinearError> {
        Ok(Self { frequency: check::positive("frequency", frequency)?, ..self.clone() })
    }

    /// The same mode at another nodal diameter.
    pub fn with_nodal_diameter(&self, nodal_diameter: i32) -> Self {
        Self { nodal_diameter, ..self.clone() }
    }

    /// The same mode as a rigid rotation about another torsion centre (m).
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `torsion_centre`.
    pub fn with_torsion_centre(&self, centre: f64) -> Result<Self, LinearError> {
        Ok(Self { shape: Shape::Torsion { centre: check::finite("torsion_centre", centre)? }, ..self.clone() })
    }

    /// The same mode at another amplitude.
    ///
    /// # Errors
    /// [`LinearError::Param`] naming `amplitude`.
    pub fn with_amplitude(&self, amplitude: f64) -> Result<Self, LinearError> {
        Ok(Self { amplitude: check::positive("amplitude", amplitude)?, ..self.clone() })
    }
}
