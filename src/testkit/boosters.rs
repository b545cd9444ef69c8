//! Deterministic demonstration designs for tests and benches: a reference booster and a
//! splitmix64-driven generator over the Table II ranges with simple linear Appendix B
//! dependencies. NOT the study sampler (that lives in `study`); estimates throughout.

use crate::rng;

use crate::booster::{BoosterSpec, BoosterType, LapGuide, ShoulderGuide, Stiffness};

/// A splitmix64 stream ([`crate::rng::splitmix64`]) with the draws the generator needs.
#[derive(Debug, Clone)]
struct Draws(u64);

impl Draws {
    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        rng::unit_f64(rng::splitmix64(&mut self.0))
    }
    /// Uniform in [lo, hi).
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// Uniform index below n.
    fn index(&mut self, n: usize) -> usize {
        (self.unit() * n as f64) as usize % n
    }
}

/// Linear map of `x` from [a0, a1] onto [b0, b1] (the Appendix B fit estimate).
fn map(x: f64, a: (f64, f64), b: (f64, f64)) -> f64 {
    b.0 + (x - a.0) / (a.1 - a.0) * (b.1 - b.0)
}

/// A mid-range full, high-stiffness booster with a wide lap guide (tests, benches).
pub fn reference_spec() -> BoosterSpec {
    BoosterSpec {
        booster_type: BoosterType::Full,
        seatback_depth_bight_mm: 80.0,
        total_cushion_length_mm: 300.0,
        cushion_angle_1_deg: 75.0,
        cushion_depth_bight_mm: 70.0,
        cushion_breadth_mm: 360.0,
        seatback_depth_300_mm: 90.0,
        cushion_length_1_mm: 200.0,
        cushion_length_2_mm: 100.0,
        cushion_angle_2_deg: 85.0,
        cushion_stiffness: Stiffness::High,
        isofix: false,
        lap_guide_type: LapGuide::Wide,
        lap_guide_angle_deg: 30.0,
        lap_guide_x_mm: 100.0,
        lap_guide_z_mm: 40.0,
        shoulder_guide_type: ShoulderGuide::Fixed,
        shoulder_guide_x_mm: 0.0,
        shoulder_guide_y_mm: 180.0,
    }
}

/// `n` designs from `seed`: Table II ranges, categorical levels uniform, dependent values on
/// linear maps of the independent ranges (estimate, like the study's rules), D with +-15 mm.
pub fn demo_specs(seed: u64, n: usize) -> Vec<BoosterSpec> {
    let mut r = Draws(seed);
    (0..n).map(|_| demo_spec(&mut r)).collect()
}

fn demo_spec(r: &mut Draws) -> BoosterSpec {
    // Table II ranges.
    let full = r.unit() < 0.5;
    let total = r.range(207.9, 405.7);
    let l1 = map(total, (207.9, 405.7), (107.1, 288.2));
    let c1 = r.range(55.8, 84.6);
    let (a, e, d) = if full {
        let a = r.range(26.4, 197.0);
        let d = (map(a, (26.4, 197.0), (31.6, 142.8)) + r.range(-15.0, 15.0)).clamp(31.6, 142.8);
        (a, map(a, (26.4, 197.0), (48.2, 141.3)), d)
    } else {
        (0.0, 0.0, r.range(31.6, 142.8))
    };
    let lap = [
        LapGuide::Wide,
        LapGuide::Narrow,
        LapGuide::Fixed,
        LapGuide::Flexible,
    ][r.index(4)];
    let shoulder = if full {
        ShoulderGuide::Fixed
    } else if r.unit() < 0.5 {
        ShoulderGuide::Flexible
    } else {
        ShoulderGuide::Free
    };
    let lap_angle = if lap.has_angle() {
        r.range(-8.7, 100.6)
    } else {
        0.0
    };
    let (sx, sy) = if full {
        (r.range(-71.0, 74.2), r.range(100.7, 264.0))
    } else {
        (0.0, 0.0)
    };
    BoosterSpec {
        booster_type: if full {
            BoosterType::Full
        } else {
            BoosterType::Backless
        },
        seatback_depth_bight_mm: a,
        total_cushion_length_mm: total,
        cushion_angle_1_deg: c1,
        cushion_depth_bight_mm: d,
        cushion_breadth_mm: r.range(293.2, 447.9),
        seatback_depth_300_mm: e,
        cushion_length_1_mm: l1,
        cushion_length_2_mm: total - l1,
        cushion_angle_2_deg: map(c1, (55.8, 84.6), (54.7, 105.2)),
        cushion_stiffness: if r.unit() < 0.5 {
            Stiffness::Low
        } else {
            Stiffness::High
        },
        isofix: r.unit() < 0.5,
        lap_guide_type: lap,
        lap_guide_angle_deg: lap_angle,
        lap_guide_x_mm: r.range(20.6, 206.4),
        lap_guide_z_mm: r.range(-3.9, 87.2),
        shoulder_guide_type: shoulder,
        shoulder_guide_x_mm: sx,
        shoulder_guide_y_mm: sy,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn demo_specs_are_valid_and_deterministic() {
        let a = demo_specs(7, 50);
        assert_eq!(a, demo_specs(7, 50));
        for s in &a {
            s.validate().unwrap();
        }
    }
}
