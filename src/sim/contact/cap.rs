//! How much of a Winkler layer a shape compresses: the shadow volume `V(t)` between the
//! plane and the shape's lower surface and its silhouette area `A(t) = V'(t)` when the plane
//! sits `t` above the shape's deepest point (closed form per shape). A Winkler-layer force
//! is an integral of the stress-strain law against `A` (see `law.rs`).
//!
//! Up to the equator (`t <= r`) the shadow is the cap below the plane. Past it the layer's
//! columns under the whole silhouette go on compressing, so `A` stays at the silhouette's
//! area: the volume below the plane would instead shrink `A` again, and a foam whose slope
//! drops (a plateau) would then give a negative tangent stiffness (seen as a NaN in a
//! pelvis sphere sunk 15 mm into the bench cushion).

use std::f64::consts::PI;

/// The part of a shape that can sink into a face.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Cap {
    /// Ellipsoid with semi-axes product `abc` (mm^3) and support radius `r_n` along the
    /// plane normal (mm): an affine image of a sphere cap.
    Ellipsoid { abc: f64, r_n: f64 },
    /// A length `length` (mm) of a cylinder of radius `radius` lying parallel to the plane.
    Strip { length: f64, radius: f64 },
    /// Half a sphere of radius `radius` (a capsule end).
    HalfSphere { radius: f64 },
    /// A prism of cross-section `area` (mm^2) (a surface node's tributary area).
    Column { area: f64 },
}

impl Cap {
    /// Shadow volume (mm^3) at depth `t` (mm) of the deepest point.
    pub fn volume(&self, t: f64) -> f64 {
        if t <= 0.0 {
            return 0.0;
        }
        match *self {
            Cap::Ellipsoid { abc, r_n } => {
                let h = (t / r_n).min(1.0);
                let beyond = (t / r_n - 1.0).max(0.0);
                PI * abc * (h * h * (1.0 - h / 3.0) + beyond)
            }
            Cap::Strip { length, radius: r } => {
                let s = t.min(r);
                let c = r - s;
                let cap = r * r * (c / r).clamp(-1.0, 1.0).acos()
                    - c * (2.0 * r * s - s * s).max(0.0).sqrt();
                length * (cap + 2.0 * r * (t - s))
            }
            Cap::HalfSphere { radius: r } => {
                let s = t.min(r);
                0.5 * PI * (s * s * (r - s / 3.0) + r * r * (t - s))
            }
            Cap::Column { area } => area * t,
        }
    }

    /// Silhouette area compressed at depth `t` (mm^2), the derivative of [`Cap::volume`].
    pub fn area(&self, t: f64) -> f64 {
        if t <= 0.0 {
            return 0.0;
        }
        match *self {
            Cap::Ellipsoid { abc, r_n } => {
                let h = (t / r_n).min(1.0);
                PI * abc / r_n * (2.0 * h - h * h)
            }
            Cap::Strip { length, radius: r } => {
                let t = t.min(r);
                length * 2.0 * (2.0 * r * t - t * t).max(0.0).sqrt()
            }
            Cap::HalfSphere { radius: r } => {
                let t = t.min(r);
                0.5 * PI * (2.0 * r * t - t * t)
            }
            Cap::Column { area } => area,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn volumes_are_the_integrals_of_the_areas_and_shadows_at_full_depth() {
        let caps = [
            Cap::Ellipsoid {
                abc: 60.0 * 80.0 * 100.0,
                r_n: 70.0,
            },
            Cap::Strip {
                length: 30.0,
                radius: 40.0,
            },
            Cap::HalfSphere { radius: 25.0 },
            Cap::Column { area: 400.0 },
        ];
        for c in caps {
            // below, at and past the equator of each
            for t in [20.0, 37.0, 90.0] {
                let n = 20_000;
                let mut v = 0.0;
                for i in 0..n {
                    v += c.area((i as f64 + 0.5) * t / n as f64) * t / n as f64;
                }
                assert!((v - c.volume(t)).abs() < 1e-6 * c.volume(t), "{c:?} at {t}");
            }
        }
        // sunk its full height: a cylinder over the silhouette less the air under the lower
        // half (sphere: 2 pi r^3 - (pi r^3 - 2/3 pi r^3) = 5/3 pi r^3)
        let e = Cap::Ellipsoid { abc: 6.0, r_n: 2.0 };
        assert!((e.volume(4.0) - 5.0 / 3.0 * PI * 6.0).abs() < 1e-9);
        let s = Cap::Strip {
            length: 2.0,
            radius: 3.0,
        };
        assert!((s.volume(6.0) - 2.0 * (PI / 2.0 + 2.0) * 9.0).abs() < 1e-9);
        let h = Cap::HalfSphere { radius: 3.0 };
        assert!((h.volume(6.0) - 0.5 * 5.0 / 3.0 * PI * 27.0).abs() < 1e-9);
    }

    #[test]
    fn the_compressed_area_never_shrinks_as_a_shape_sinks() {
        // a plateau foam's tangent stiffness `m0 A(t) - (m0 - m1) A(t - u1)` stays >= 0 only
        // if `A` is non-decreasing; the cap below the plane shrinks past its equator
        let caps = [
            Cap::Ellipsoid {
                abc: 1000.0,
                r_n: 10.0,
            },
            Cap::Strip {
                length: 5.0,
                radius: 10.0,
            },
            Cap::HalfSphere { radius: 10.0 },
        ];
        for c in caps {
            let mut last = 0.0;
            for i in 0..=400 {
                let a = c.area(i as f64 * 0.05);
                assert!(a >= last, "{c:?} at {} mm", i as f64 * 0.05);
                last = a;
            }
        }
    }
}
