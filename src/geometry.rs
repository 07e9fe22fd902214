//! Attachment points of the semi-regular Stewart platform (docs/model.md, "Geometry"; after Bandyopadhyay & Ghosal 2006).

use nalgebra::Vector3;

/// The geometry of the SRSPM: two semi-regular hexagons.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    /// Base radius r_b (m).
    pub r_b: f64,
    /// Platform radius r_t (m).
    pub r_t: f64,
    /// Half the angular separation of a base pair, γ_b (rad).
    pub gamma_b: f64,
    /// Half the angular separation of a platform pair, γ_t (rad).
    pub gamma_t: f64,
}

impl Default for Geometry {
    fn default() -> Self {
        Self {
            r_b: 1.0,
            r_t: 0.5803,
            gamma_b: 0.2985,
            gamma_t: 0.6573,
        }
    }
}

/// Six points at radius `r` in the plane z = 0, at 60°∓γ, 180°∓γ, 300°∓γ (legs 1..6 in order).
pub fn ring(r: f64, gamma: f64) -> [Vector3<f64>; 6] {
    let third = 2.0 * std::f64::consts::FRAC_PI_3;
    std::array::from_fn(|i| {
        let centre = std::f64::consts::FRAC_PI_3 + third * (i / 2) as f64;
        let angle = if i % 2 == 0 {
            centre - gamma
        } else {
            centre + gamma
        };
        Vector3::new(r * angle.cos(), r * angle.sin(), 0.0)
    })
}

impl Geometry {
    /// b_i in the base frame.
    pub fn base_points(&self) -> [Vector3<f64>; 6] {
        ring(self.r_b, self.gamma_b)
    }

    /// a_i in the platform frame; their centroid is the platform centre p.
    pub fn platform_points(&self) -> [Vector3<f64>; 6] {
        ring(self.r_t, self.gamma_t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_points_match_reference() {
        let g = Geometry::default();
        let b1 = g.base_points()[0];
        let a1 = g.platform_points()[0];
        assert!((b1 - Vector3::new(0.732576, 0.680685, 0.0)).norm() < 1e-6);
        assert!((a1 - Vector3::new(0.536747, 0.220568, 0.0)).norm() < 1e-6);
    }

    #[test]
    fn platform_centre_is_centroid() {
        let a = Geometry::default().platform_points();
        let centroid: Vector3<f64> = a.iter().sum::<Vector3<f64>>() / 6.0;
        assert!(centroid.norm() < 1e-15);
    }
}
