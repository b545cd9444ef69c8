//! Normal contact laws as Winkler layers: the face is a layer of local thickness `h`
//! whose columns follow a nominal stress-strain law `sigma(eps)` (linear elastic, or a
//! low-density-foam loading curve with hysteretic unloading), optionally in series with a
//! soft layer on the shape (soft tissue). The force on a shape sunk `delta` into the face is
//! `F = integral over the patch of sigma(u(x))`, `u` the local compression; with a
//! piecewise-linear law in compression (knots `u_k`, slopes `m_k`) that is exactly
//! `F = sum_k m_k [V(delta - u_k) - V(delta - u_k+1)]`, `V` the shape's cap volume.
//!
//! Assumptions: columns do not shear-couple (no spreading of the indentation beyond the
//! geometric patch), and the thickness is taken at the patch centre.

use super::cap::Cap;
use crate::sim::curve::{Curve, CurveError};

/// Stress-strain law of a face layer.
#[derive(Debug, Clone, PartialEq)]
pub enum NormalLaw {
    /// `sigma = E eps` (GPa).
    Linear { modulus_gpa: f64 },
    /// Nominal stress (GPa) vs nominal strain loading curve (LS-DYNA
    /// `*MAT_LOW_DENSITY_FOAM`), extrapolated at its last slope; unloading follows
    /// `sigma = (1 - (1 - HU)(1 - (delta/delta_max)^SHAPE)) sigma_loading`.
    Foam {
        loading: Curve,
        hysteresis_unloading: f64,
        shape_factor: f64,
    },
}

impl NormalLaw {
    /// A foam law from `[strain, stress_gpa]` points.
    pub fn foam(points: Vec<[f64; 2]>, hu: f64, shape: f64) -> Result<Self, CurveError> {
        Ok(NormalLaw::Foam {
            loading: Curve::new(points)?,
            hysteresis_unloading: hu,
            shape_factor: shape,
        })
    }
}

/// A soft layer on the shape side: modulus (GPa) and thickness (mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SoftLayer {
    pub modulus_gpa: f64,
    pub thickness_mm: f64,
}

/// The law of one contact in compression `u` (mm): knots `(u_k, sigma_k)` from `(0, 0)`,
/// extrapolated at the last slope.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Knots {
    pub u: Vec<f64>,
    pub sigma: Vec<f64>,
    /// Compliance of the shape's soft layer in series (mm per GPa; 0 without one).
    pub c_soft: f64,
}

impl Knots {
    /// The face law at local thickness `h` (mm) in series with an optional soft layer.
    pub fn new(law: &NormalLaw, h: f64, soft: Option<SoftLayer>) -> Self {
        let c_soft = soft.map_or(0.0, |s| s.thickness_mm / s.modulus_gpa);
        match law {
            NormalLaw::Linear { modulus_gpa } => {
                let compliance = h / modulus_gpa + c_soft; // mm per GPa
                Knots {
                    u: vec![0.0, 1.0],
                    sigma: vec![0.0, 1.0 / compliance],
                    c_soft,
                }
            }
            NormalLaw::Foam { loading, .. } => {
                let mut u = Vec::with_capacity(loading.points().len() + 1);
                let mut sigma = Vec::with_capacity(u.capacity());
                if loading.points()[0] != [0.0, 0.0] {
                    u.push(0.0);
                    sigma.push(0.0);
                }
                for p in loading.points() {
                    u.push(h * p[0] + c_soft * p[1]);
                    sigma.push(p[1]);
                }
                Knots { u, sigma, c_soft }
            }
        }
    }

    /// Stress (GPa) of the column compressed `u` (mm), face layer and soft layer together.
    pub fn stress(&self, u: f64) -> f64 {
        if u <= 0.0 {
            return 0.0;
        }
        let n = self.u.len();
        let k = self.u[..n - 1]
            .partition_point(|&uk| uk <= u)
            .saturating_sub(1);
        self.sigma[k] + self.slope(k) * (u - self.u[k])
    }

    /// Strain of the face's own layer (its compression over thickness `h`) when the column
    /// is compressed `u` in all: the soft layer in series takes `c_soft sigma` of it.
    pub fn layer_strain(&self, u: f64, h: f64) -> f64 {
        (u - self.c_soft * self.stress(u)) / h
    }

    fn slope(&self, k: usize) -> f64 {
        let n = self.u.len();
        let k = k.min(n - 2);
        (self.sigma[k + 1] - self.sigma[k]) / (self.u[k + 1] - self.u[k])
    }

    /// Loading force (kN) and tangent stiffness (kN/mm) of a cap sunk `delta` (mm).
    pub fn force(&self, cap: &Cap, delta: f64) -> (f64, f64) {
        if delta <= 0.0 {
            return (0.0, 0.0);
        }
        let n = self.u.len();
        let (mut f, mut k) = (0.0, 0.0);
        for i in 0..n - 1 {
            let lo = self.u[i];
            if lo >= delta {
                break;
            }
            let m = self.slope(i);
            let hi_t = if i + 1 < n - 1 {
                delta - self.u[i + 1]
            } else {
                0.0
            };
            let hi_t = hi_t.max(0.0);
            f += m * (cap.volume(delta - lo) - cap.volume(hi_t));
            k += m * (cap.area(delta - lo) - cap.area(hi_t));
        }
        (f, k)
    }
}

/// Hysteresis factor on unloading (1 while loading).
pub(crate) fn unloading_factor(law: &NormalLaw, delta: f64, delta_max: f64) -> f64 {
    match law {
        NormalLaw::Foam {
            hysteresis_unloading,
            shape_factor,
            ..
        } if delta < delta_max && delta_max > 0.0 => {
            1.0 - (1.0 - hysteresis_unloading) * (1.0 - (delta / delta_max).powf(*shape_factor))
        }
        _ => 1.0,
    }
}

/// Coulomb friction with a stick spring (elastic-slip regularisation): static and dynamic
/// coefficients, and the tangential spring as a fraction of the normal tangent stiffness.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Friction {
    pub static_coef: f64,
    pub dynamic_coef: f64,
    pub tangential_stiffness_ratio: f64,
}

impl Friction {
    /// Frictionless.
    pub fn none() -> Self {
        Friction {
            static_coef: 0.0,
            dynamic_coef: 0.0,
            tangential_stiffness_ratio: 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_node_on_a_linear_layer_is_a_spring_of_e_a_over_h() {
        let k = Knots::new(&NormalLaw::Linear { modulus_gpa: 0.002 }, 50.0, None);
        let (f, s) = k.force(&Cap::Column { area: 100.0 }, 2.0);
        assert!((f - 0.002 * 2.0 / 50.0 * 100.0).abs() < 1e-15);
        assert!((s - 0.002 / 50.0 * 100.0).abs() < 1e-15);
    }

    #[test]
    fn a_node_on_a_foam_follows_the_loading_curve_and_series_layers_add_compliance() {
        let law = NormalLaw::foam(vec![[0.0, 0.0], [0.1, 1e-5], [0.5, 2e-5]], 0.2, 5.0).unwrap();
        let k = Knots::new(&law, 100.0, None);
        let cap = Cap::Column { area: 1.0 };
        assert!((k.force(&cap, 10.0).0 - 1e-5).abs() < 1e-18);
        assert!((k.force(&cap, 30.0).0 - 1.5e-5).abs() < 1e-18);
        assert!(
            (k.force(&cap, 60.0).0 - 2.25e-5).abs() < 1e-18,
            "extrapolated"
        );
        let soft = SoftLayer {
            modulus_gpa: 1e-4,
            thickness_mm: 10.0,
        };
        let ks = Knots::new(&law, 100.0, Some(soft));
        // at stress 1e-5 the foam is compressed 10 mm and the tissue 1 mm
        assert!((ks.force(&cap, 11.0).0 - 1e-5).abs() < 1e-18);
        // the foam's own strain: 10 % there, and past the last knot at its slope
        assert!((ks.layer_strain(11.0, 100.0) - 0.1).abs() < 1e-12);
        assert!((ks.layer_strain(30.0 + 1.5, 100.0) - 0.3).abs() < 1e-12);
        let at = |e: f64| 100.0 * e + 1e5 * (2e-5 + (e - 0.5) * 2.5e-5);
        assert!((ks.layer_strain(at(0.7), 100.0) - 0.7).abs() < 1e-12);
        assert!(
            (k.layer_strain(30.0, 100.0) - 0.3).abs() < 1e-12,
            "no soft layer"
        );
    }

    #[test]
    fn a_sphere_sunk_past_its_equator_into_a_plateau_foam_stiffens_and_loads_more() {
        // a 10 mm sphere 15.5 mm into 100 mm of foam that yields at 5 % strain: the layer
        // under its silhouette goes on compressing, force and stiffness keep rising
        let law = NormalLaw::foam(vec![[0.0, 0.0], [0.05, 1e-4], [0.6, 1.2e-4]], 0.2, 5.0).unwrap();
        let k = Knots::new(&law, 100.0, None);
        let cap = Cap::Ellipsoid {
            abc: 1000.0,
            r_n: 10.0,
        };
        let (f0, k0) = k.force(&cap, 9.0);
        let (f1, k1) = k.force(&cap, 15.5);
        assert!(k1 > 0.0 && k0 > 0.0, "tangent stiffness {k0} {k1}");
        assert!(f1 > f0);
        // past the equator the force grows at the plateau slope over the silhouette
        let (f2, _) = k.force(&cap, 16.5);
        let plateau = 0.2e-4 / 55.0; // GPa per mm of compression, second segment
        assert!(((f2 - f1) - plateau * std::f64::consts::PI * 100.0).abs() < 1e-12);
    }
}
