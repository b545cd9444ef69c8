//! Mass properties of a solid capsule (cylinder of length `2 h` plus two hemispherical caps of
//! radius `r`, axis along local z), closed form.

use std::f64::consts::PI;

/// Volume (mm^3): pi r^2 (2h) + 4/3 pi r^3.
pub fn volume_mm3(half_length_mm: f64, radius_mm: f64) -> f64 {
    let (h, r) = (2.0 * half_length_mm, radius_mm);
    PI * r * r * h + 4.0 / 3.0 * PI * r * r * r
}

/// Principal moments (kg mm^2) about the centre, `[I_xx, I_yy, I_zz]` with z the axis, for
/// total mass `mass_kg` at uniform density.
///
/// Cylinder part m_c: I_z = m_c r^2/2, I_x = m_c (r^2/4 + H^2/12) with H the cylinder length.
/// Each cap m_h: I_z = 2/5 m_h r^2; about the capsule centre
/// I_x = m_h (2/5 r^2 + H^2/4 + 3 H r / 8) (cap centroid 3r/8 from its flat face).
pub fn principal_inertia_kg_mm2(half_length_mm: f64, radius_mm: f64, mass_kg: f64) -> [f64; 3] {
    let (hh, r) = (2.0 * half_length_mm, radius_mm);
    let v_cyl = PI * r * r * hh;
    let v_cap = 2.0 / 3.0 * PI * r * r * r;
    let rho = mass_kg / (v_cyl + 2.0 * v_cap);
    let (m_c, m_h) = (rho * v_cyl, rho * v_cap);
    let i_z = m_c * r * r / 2.0 + 2.0 * (2.0 / 5.0) * m_h * r * r;
    let i_x = m_c * (r * r / 4.0 + hh * hh / 12.0)
        + 2.0 * m_h * (2.0 / 5.0 * r * r + hh * hh / 4.0 + 3.0 * hh * r / 8.0);
    [i_x, i_x, i_z]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_length_capsule_is_a_sphere() {
        let i = principal_inertia_kg_mm2(0.0, 10.0, 3.0);
        for v in i {
            assert!((v - 0.4 * 3.0 * 100.0).abs() < 1e-9);
        }
    }
}
