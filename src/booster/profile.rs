//! The booster's 2-D sagittal profile (Table I points, Fig. 4 frames) built from the Table II
//! geometry parameters and placed on the bench with the paper's 2 mm gap.
//!
//! Convention (DESIGN.md section 4, our reading of Fig. 7, which is not in the text):
//! * seatback depth = horizontal distance from the bench seatback surface forward to the
//!   booster seatback surface, at the booster bight height (#2) and 300 mm above it (#7);
//! * cushion depth at bight (#5) = vertical thickness of the booster cushion from its bottom
//!   (resting on the bench cushion surface) to the booster bight;
//! * cushion angles (#4, #10) from the upward vertical to the forward segment direction
//!   (90 = level, below 90 rising forward); segment lengths along the segments, total =
//!   length 1 + length 2 (Appendix B);
//! * the booster bottom follows the bench cushion surface, its aft face the bench back
//!   surface; under the seatback the cushion top runs parallel to the bench cushion from the
//!   bight back to the aft face; the seatback top is horizontal at `seatback_height_mm`;
//! * the profile is first built resting on the bench (gap 0, the booster bottom-rear corner at
//!   the bench bight), then translated so that it clears both bench surfaces by
//!   `placement_gap_mm` measured normal to each surface (paper: 2 mm). A backless booster
//!   is placed the same way (its aft face 2 mm in front of the bench back).

use serde::{Deserialize, Serialize};

use super::bench::SeatBlocks;
use super::estimates::BoosterSettings;
use super::spec::{BoosterSpec, BoosterType};
use crate::geom::p2::{P2, add, foot, intersect, scale, sub};

/// A right-handed orthonormal frame in the global frame (plain data).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Frame {
    /// Origin, global, mm.
    pub origin_mm: [f64; 3],
    /// Unit x axis (global components).
    pub x_axis: [f64; 3],
    /// Unit y axis.
    pub y_axis: [f64; 3],
    /// Unit z axis.
    pub z_axis: [f64; 3],
}

impl Frame {
    /// Global coordinates of a point given in this frame, mm.
    pub fn to_global(&self, local_mm: [f64; 3]) -> [f64; 3] {
        let [x, y, z] = local_mm;
        std::array::from_fn(|d| {
            self.origin_mm[d] + self.x_axis[d] * x + self.y_axis[d] * y + self.z_axis[d] * z
        })
    }

    /// A frame with origin `o` (sagittal), x along `x` (sagittal unit) and z the in-plane
    /// normal obtained by rotating x by +90 deg toward "up/forward"; y = z x x (global +-Y).
    fn sagittal(o: P2, x: P2, z: P2) -> Frame {
        let xa = [x[0], 0.0, x[1]];
        let za = [z[0], 0.0, z[1]];
        // y = z x x
        let ya = [
            za[1] * xa[2] - za[2] * xa[1],
            za[2] * xa[0] - za[0] * xa[2],
            za[0] * xa[1] - za[1] * xa[0],
        ];
        Frame {
            origin_mm: [o[0], 0.0, o[1]],
            x_axis: xa,
            y_axis: ya,
            z_axis: za,
        }
    }
}

/// The placed booster profile in the global sagittal plane (`[x_mm, z_mm]`, Y = 0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Profile {
    /// Booster type.
    pub booster_type: BoosterType,
    /// Table I point 1: on the seatback surface 300 mm above the bight (full only).
    pub seatback_point_mm: Option<P2>,
    /// Table I point 2: the booster bight (seatback line meets the seatpan).
    pub bight_mm: P2,
    /// Table I point 3: seatpan inflection (end of segment 1).
    pub seatpan_inflection_mm: P2,
    /// Table I point 4: seatpan end (end of segment 2, where the seatpan turns down).
    pub seatpan_end_mm: P2,
    /// Cushion bottom, aft corner (on the bench cushion surface + gap).
    pub cushion_bottom_rear_mm: P2,
    /// Cushion bottom, front corner (below the seatpan end, normal to the bench cushion).
    pub cushion_bottom_front_mm: P2,
    /// Top of the cushion's aft face (where the cushion top under the seatback meets it).
    pub cushion_rear_top_mm: P2,
    /// Cushion outline, closed polygon (bottom rear, bottom front, end, inflection, bight,
    /// rear top; the rear top equals the bight for backless boosters and is then omitted).
    pub cushion_outline_mm: Vec<P2>,
    /// Seatback outline (rear bottom, bight, front top, rear top); empty for backless.
    pub seatback_outline_mm: Vec<P2>,
    /// Cushion meshing patches, aft to front, corners (bottom-aft, bottom-front, top-front,
    /// top-aft); their shared side edges are the dividers normal to the bottom.
    pub cushion_patches_mm: Vec<[P2; 4]>,
    /// Seatback meshing patch (rear-bottom, front-bottom = bight, front-top, rear-top).
    pub seatback_patch_mm: Option<[P2; 4]>,
    /// Seatpan frame (Fig. 4): origin at the bight, x along cushion segment 1 (forward), z
    /// its upward normal, y = z x x (toward the occupant's left, global -Y).
    pub seatpan_frame: Frame,
    /// Seatback frame (Fig. 4, Table A3): origin at the bight, x up along the seatback
    /// surface, z its forward normal (fore/aft), y = z x x (global +Y). For backless boosters
    /// x follows the bench back direction (used to place a flexible shoulder guide).
    pub seatback_frame: Frame,
    /// Translation applied from the resting to the placed position, `[x_mm, z_mm]`.
    pub placement_offset_mm: P2,
    /// Cushion lateral width (= cushion breadth #6), mm.
    pub cushion_width_mm: f64,
    /// Seatback lateral width (= 2 x shoulder guide half-spacing #20; 0 backless), mm.
    pub seatback_width_mm: f64,
}

/// Builds and places the profile. Pure geometry: the fit checks live in `checks`.
pub fn build_profile<B: SeatBlocks + ?Sized>(
    spec: &BoosterSpec,
    bench: &B,
    s: &BoosterSettings,
) -> Profile {
    let uc = bench.cushion().along; // forward along the bench cushion
    let nc = bench.cushion().outward_normal; // up from the bench cushion
    let ub = bench.back().along; // up along the bench back
    let nb = bench.back().outward_normal; // forward from the bench back
    let origin = bench.cushion().surface_start_mm;
    let full = spec.booster_type == BoosterType::Full;

    // Resting configuration: bottom on the bench cushion line, aft face on the bench back line.
    // Bight: horizontal distance A ahead of the back line, vertical height D above the
    // cushion line. Back line: x = z tan(b) (through the origin along ub); cushion line:
    // z = x * (uc.z / uc.x).
    let tb = ub[0] / ub[1];
    let kc = uc[1] / uc[0];
    let (a, d) = (spec.seatback_depth_bight_mm, spec.cushion_depth_bight_mm);
    // x = z tb - A, z = kc x + D  =>  x (1 - kc tb) = D tb - A
    let x2 = (d * tb - a) / (1.0 - kc * tb);
    let bight = [x2, kc * x2 + d];
    let dir1 = forward_dir_from_vertical(spec.cushion_angle_1_deg);
    let dir2 = forward_dir_from_vertical(spec.cushion_angle_2_deg);
    let infl = add(bight, scale(dir1, spec.cushion_length_1_mm));
    let end = add(infl, scale(dir2, spec.cushion_length_2_mm));
    let bottom_rear = origin;
    let bottom_front = foot(end, origin, uc);
    let d_infl = foot(infl, origin, uc);
    let d_bight = foot(bight, origin, uc);
    let rear_top = if full {
        intersect(bight, uc, origin, ub).unwrap_or(bight)
    } else {
        bight
    };

    let mut patches = Vec::new();
    if full {
        patches.push([bottom_rear, d_bight, bight, rear_top]);
        patches.push([d_bight, d_infl, infl, bight]);
    } else {
        patches.push([bottom_rear, d_infl, infl, bight]);
    }
    patches.push([d_infl, bottom_front, end, infl]);

    let (seatback_point, seatback_patch, sb_x) = if full {
        let z1 = bight[1] + 300.0;
        let p1 = [z1 * tb - spec.seatback_depth_300_mm, z1];
        let sdir = unit(sub(p1, bight));
        let ztop = bight[1] + s.seatback_height_mm;
        let front_top = intersect(bight, sdir, [0.0, ztop], [1.0, 0.0]).unwrap_or(p1);
        let rear_top_sb = [ztop * tb, ztop];
        (
            Some(p1),
            Some([rear_top, bight, front_top, rear_top_sb]),
            sdir,
        )
    } else {
        (None, None, ub)
    };

    // Placement: t . nc = gap and t . nb = gap.
    let g = s.placement_gap_mm;
    let det = nc[0] * nb[1] - nc[1] * nb[0];
    let t = [(g * nb[1] - nc[1] * g) / det, (nc[0] * g - g * nb[0]) / det];
    let mv = |p: P2| add(p, t);
    let patches: Vec<[P2; 4]> = patches.into_iter().map(|q| q.map(mv)).collect();
    let seatback_patch = seatback_patch.map(|q| q.map(mv));
    let (bight, infl, end) = (mv(bight), mv(infl), mv(end));
    let (bottom_rear, bottom_front, rear_top) = (mv(bottom_rear), mv(bottom_front), mv(rear_top));

    let mut cushion_outline = vec![bottom_rear, bottom_front, end, infl, bight];
    if full {
        cushion_outline.push(rear_top);
    }
    let seatback_outline = seatback_patch.map(|q| q.to_vec()).unwrap_or_default();
    // Seatpan frame: x along segment 1, z = x rotated toward up: for x = (-sin c, cos c),
    // the upward normal is (cos c, sin c) ... computed generically as the normal with +z.
    let zp = up_normal(dir1);
    let zb = [-sb_x[1], sb_x[0]]; // forward normal of an upward direction (x aft => -z comp)
    let zb = if zb[0] < 0.0 { zb } else { scale(zb, -1.0) };
    Profile {
        booster_type: spec.booster_type,
        seatback_point_mm: seatback_point.map(mv),
        bight_mm: bight,
        seatpan_inflection_mm: infl,
        seatpan_end_mm: end,
        cushion_bottom_rear_mm: bottom_rear,
        cushion_bottom_front_mm: bottom_front,
        cushion_rear_top_mm: rear_top,
        cushion_outline_mm: cushion_outline,
        seatback_outline_mm: seatback_outline,
        cushion_patches_mm: patches,
        seatback_patch_mm: seatback_patch,
        seatpan_frame: Frame::sagittal(bight, dir1, zp),
        seatback_frame: Frame::sagittal(bight, sb_x, zb),
        placement_offset_mm: t,
        cushion_width_mm: spec.cushion_breadth_mm,
        seatback_width_mm: if full {
            spec.shoulder_guide_y_mm + 2.0 * s.seatback_wing_mm
        } else {
            0.0
        },
    }
}

fn unit(v: P2) -> P2 {
    let n = (v[0] * v[0] + v[1] * v[1]).sqrt();
    [v[0] / n, v[1] / n]
}

/// In-plane normal of `v` with a non-negative vertical component.
fn up_normal(v: P2) -> P2 {
    let n = [v[1], -v[0]];
    if n[1] >= 0.0 { n } else { scale(n, -1.0) }
}

/// Unit direction pointing forward (global -X) at `angle_deg` from the upward vertical:
/// 90 deg is level, below 90 rises forward (DESIGN.md section 4 cushion-angle convention).
fn forward_dir_from_vertical(angle_deg: f64) -> P2 {
    let a = angle_deg.to_radians();
    [-a.sin(), a.cos()]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::booster::bench::build_bench;
    use crate::booster::bench_settings::BenchSettings;
    use crate::testkit::reference_spec;

    #[test]
    fn fig7_parameters_are_recovered_from_the_resting_profile() {
        let bench = build_bench(&BenchSettings::default()).unwrap();
        let s = BoosterSettings {
            placement_gap_mm: 0.0,
            ..Default::default()
        };
        let spec = reference_spec();
        let p = build_profile(&spec, &bench, &s);
        let tb = 20f64.to_radians().tan();
        let b = p.bight_mm;
        // Seatback depth at the bight: horizontal distance to the bench back line.
        assert!((b[1] * tb - b[0] - spec.seatback_depth_bight_mm).abs() < 1e-9);
        // Cushion depth: vertical height above the bench cushion line.
        let zc = -b[0] * 15f64.to_radians().tan();
        assert!((b[1] - zc - spec.cushion_depth_bight_mm).abs() < 1e-9);
        // Seatback depth 300 mm above the bight.
        let p1 = p.seatback_point_mm.unwrap();
        assert!((p1[1] - b[1] - 300.0).abs() < 1e-9);
        assert!((p1[1] * tb - p1[0] - spec.seatback_depth_300_mm).abs() < 1e-9);
        // Segment lengths and the angle of segment 1 from the vertical.
        let s1 = sub(p.seatpan_inflection_mm, b);
        assert!((s1[0].hypot(s1[1]) - spec.cushion_length_1_mm).abs() < 1e-9);
        let ang = (-s1[0]).atan2(s1[1]).to_degrees();
        assert!((ang - spec.cushion_angle_1_deg).abs() < 1e-9);
        // Frames: seatpan x is the segment direction, both frames right-handed.
        for f in [&p.seatpan_frame, &p.seatback_frame] {
            let c = crate::booster::mesh::det3(f.x_axis, f.y_axis, f.z_axis);
            assert!((c - 1.0).abs() < 1e-12);
        }
        assert!(
            p.seatback_frame.z_axis[0] < 0.0,
            "seatback z points forward"
        );
        assert!(p.seatpan_frame.z_axis[2] > 0.0, "seatpan z points up");
    }

    #[test]
    fn placement_clears_both_bench_surfaces_by_the_gap() {
        let bench = build_bench(&BenchSettings::default()).unwrap();
        let s = BoosterSettings::default();
        let p = build_profile(&reference_spec(), &bench, &s);
        let r = p.cushion_bottom_rear_mm;
        assert!((bench.cushion.height_above_mm(r) - 2.0).abs() < 1e-9);
        assert!((bench.back.height_above_mm(r) - 2.0).abs() < 1e-9);
        assert!((bench.cushion.height_above_mm(p.cushion_bottom_front_mm) - 2.0).abs() < 1e-9);
    }
}
