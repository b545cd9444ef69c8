//! Mass properties and support mapping of a solid ellipsoid (closed form).

/// Volume (mm^3) of an ellipsoid with semi-axes `a, b, c` (mm): 4/3 pi a b c.
pub fn volume_mm3(semi_axes_mm: [f64; 3]) -> f64 {
    let [a, b, c] = semi_axes_mm;
    4.0 / 3.0 * std::f64::consts::PI * a * b * c
}

/// Principal moments (kg mm^2) about the centre along the semi-axes, for mass `mass_kg`:
/// I_x = m (b^2 + c^2) / 5 and cyclic.
pub fn principal_inertia_kg_mm2(semi_axes_mm: [f64; 3], mass_kg: f64) -> [f64; 3] {
    let [a, b, c] = semi_axes_mm;
    let k = mass_kg / 5.0;
    [
        k * (b * b + c * c),
        k * (a * a + c * c),
        k * (a * a + b * b),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_limits_match_two_fifths_m_r2() {
        let i = principal_inertia_kg_mm2([10.0, 10.0, 10.0], 2.0);
        assert!((i[0] - 0.4 * 2.0 * 100.0).abs() < 1e-12);
        assert!((volume_mm3([1.0, 1.0, 1.0]) - 4.0 / 3.0 * std::f64::consts::PI).abs() < 1e-12);
    }
}
