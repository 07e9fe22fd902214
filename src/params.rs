//! Mass data (REFERENCE.md stand-ins for Lopes 2009) and the assembled mechanism.

use crate::geometry::Geometry;
use nalgebra::Vector3;

/// A rigid body with a diagonal inertia about its centre of mass, in its own frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// Mass (kg).
    pub mass: f64,
    /// (Ixx, Iyy, Izz) about the centre of mass (kg·m²); z is the leg axis for a leg part.
    pub inertia: Vector3<f64>,
}

/// A leg part; `com` is measured from the base joint (lower part) or down from the top joint (upper part).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegPart {
    pub body: Body,
    /// Distance of the centre of mass along the leg (m).
    pub com: f64,
}

/// Inertia of the moving bodies, and gravity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassData {
    pub platform: Body,
    /// Moves with the U-joint; its centre of mass is `com` from b_i along u_i.
    pub lower: LegPart,
    /// Slides with the platform joint; its centre of mass is at l_i − `com` from b_i.
    pub upper: LegPart,
    /// Gravity (m/s²) along −z of the base frame.
    pub gravity: f64,
}

impl Default for MassData {
    fn default() -> Self {
        Self {
            platform: Body {
                mass: 24.5846,
                inertia: Vector3::new(1.7249, 1.7249, 3.4494),
            },
            lower: LegPart {
                body: Body {
                    mass: 1.15719,
                    inertia: Vector3::new(0.024313, 0.024313, 0.00040863),
                },
                com: 0.25,
            },
            upper: LegPart {
                body: Body {
                    mass: 11.3404,
                    inertia: Vector3::new(2.12719, 2.12719, 0.0017365),
                },
                com: 0.75,
            },
            gravity: 9.81,
        }
    }
}

impl MassData {
    /// The same with massless legs: the statics check Jᵀ f = (0, 0, m_p g, 0, 0, 0).
    pub fn massless_legs(mut self) -> Self {
        let zero = Body {
            mass: 0.0,
            inertia: Vector3::zeros(),
        };
        self.lower.body = zero;
        self.upper.body = zero;
        self
    }
}

/// The physical platform: geometry and mass data, with the attachment points precomputed.
#[derive(Clone, Debug, PartialEq)]
pub struct Mechanism {
    pub geometry: Geometry,
    pub mass: MassData,
    /// b_i in the base frame.
    pub b: [Vector3<f64>; 6],
    /// a_i in the platform frame.
    pub a: [Vector3<f64>; 6],
}

impl Mechanism {
    pub fn new(geometry: Geometry, mass: MassData) -> Self {
        Self {
            b: geometry.base_points(),
            a: geometry.platform_points(),
            geometry,
            mass,
        }
    }
}

impl Default for Mechanism {
    fn default() -> Self {
        Self::new(Geometry::default(), MassData::default())
    }
}

/// A parameter that cannot be used, named as the user sees it (e.g. `platform.mass`).
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    pub name: &'static str,
    pub message: String,
}

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.name, self.message)
    }
}

impl std::error::Error for ParamError {}

/// `Ok` if `value` is finite and > 0, else an error naming it.
pub fn positive(name: &'static str, value: f64) -> Result<(), ParamError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ParamError {
            name,
            message: format!("must be finite and > 0, got {value}"),
        })
    }
}

/// `Ok` if `value` is finite and ≥ 0, else an error naming it.
pub fn non_negative(name: &'static str, value: f64) -> Result<(), ParamError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(ParamError {
            name,
            message: format!("must be finite and >= 0, got {value}"),
        })
    }
}

impl Mechanism {
    /// Checks every value: masses and radii must be positive, the legs' inertias and offsets non-negative.
    pub fn validate(&self) -> Result<(), ParamError> {
        let g = &self.geometry;
        positive("geometry.r_b", g.r_b)?;
        positive("geometry.r_t", g.r_t)?;
        positive("geometry.gamma_b", g.gamma_b)?;
        positive("geometry.gamma_t", g.gamma_t)?;
        for (name, v) in [
            ("geometry.gamma_b", g.gamma_b),
            ("geometry.gamma_t", g.gamma_t),
        ] {
            if v >= std::f64::consts::FRAC_PI_3 {
                return Err(ParamError {
                    name,
                    message: format!("must be < π/3 so that the six points stay distinct, got {v}"),
                });
            }
        }
        let m = &self.mass;
        positive("platform.mass", m.platform.mass)?;
        positive("platform.Ixx", m.platform.inertia.x)?;
        positive("platform.Iyy", m.platform.inertia.y)?;
        positive("platform.Izz", m.platform.inertia.z)?;
        positive("leg.lower.mass", m.lower.body.mass)?;
        non_negative("leg.lower.com", m.lower.com)?;
        non_negative("leg.lower.Ixx", m.lower.body.inertia.x)?;
        non_negative("leg.lower.Iyy", m.lower.body.inertia.y)?;
        non_negative("leg.lower.Izz", m.lower.body.inertia.z)?;
        positive("leg.upper.mass", m.upper.body.mass)?;
        non_negative("leg.upper.com", m.upper.com)?;
        non_negative("leg.upper.Ixx", m.upper.body.inertia.x)?;
        non_negative("leg.upper.Iyy", m.upper.body.inertia.y)?;
        non_negative("leg.upper.Izz", m.upper.body.inertia.z)?;
        if !m.gravity.is_finite() {
            return Err(ParamError {
                name: "gravity",
                message: format!("must be finite, got {}", m.gravity),
            });
        }
        Ok(())
    }
}
