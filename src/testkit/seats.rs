//! Deterministic generator of plausible seat geometries (bench + booster) spanning the
//! Table II ranges, for tests and benches of the positioning (the main session fills real
//! `SeatGeometry` values from the booster module).
//!
//! Independent uniform draws inside Table II ranges (the Appendix B dependencies are the
//! booster module's business); every 8th sample draws its seatback depths from the Table II
//! corner that gives the most upright seatbacks (about -1 to 5 deg), which is where Table A2
//! step 2b acts. Fig. 7 reading of DESIGN.md section 4.

use serde::{Deserialize, Serialize};

use crate::rng;

use crate::occupant::position::{SagittalFrame, SeatGeometry};
use crate::occupant::surfaces::Surface;

/// Bench seat pan angle above horizontal, rising forward (deg). facts.md: about 15 deg.
pub const BENCH_PAN_DEG: f64 = 15.0;
/// Bench back angle from vertical (deg). facts.md: about 20 deg.
pub const BENCH_BACK_DEG: f64 = 20.0;
/// Bench pan length from the bight (mm). facts.md: IIHS rig 51 cm (FMVSS 213 unverified).
pub const BENCH_PAN_MM: f64 = 510.0;
/// Bench back length from the bight (mm). facts.md: IIHS rig 61 cm.
pub const BENCH_BACK_MM: f64 = 610.0;
/// Bench width (mm). facts.md: IIHS rig 42 cm.
pub const BENCH_WIDTH_MM: f64 = 420.0;
/// Booster seatback height above the bench bight (mm). Estimate.
pub const BOOSTER_BACK_TOP_MM: f64 = 650.0;
/// Height above the booster bight where a forward head-wing kink starts (mm). Estimate.
pub const BOOSTER_WING_HEIGHT_MM: f64 = 330.0;
/// Largest forward tilt of the head wing relative to the lower seatback (deg). Estimate.
pub const BOOSTER_WING_MAX_DEG: f64 = 12.0;

/// The drawn parameters of one sample (Table II numbering in the docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeatSample {
    /// Parameter 1: full (true) or backless.
    pub full: bool,
    /// Parameter 2 (mm; 0 for backless).
    pub seatback_depth_bight_mm: f64,
    /// Parameter 7 (mm; 0 for backless).
    pub seatback_depth_300_mm: f64,
    /// Parameter 4 (deg from the upward vertical).
    pub cushion_angle_1_deg: f64,
    /// Parameter 10 (deg).
    pub cushion_angle_2_deg: f64,
    /// Parameter 8 (mm).
    pub cushion_length_1_mm: f64,
    /// Parameter 9 (mm).
    pub cushion_length_2_mm: f64,
    /// Parameter 5 (mm).
    pub cushion_depth_bight_mm: f64,
    /// Parameter 6 (mm).
    pub cushion_breadth_mm: f64,
    /// Head wing forward tilt (deg, estimate).
    pub wing_tilt_deg: f64,
    /// Posture: PSIS gap target (mm): 19, 44 or 69 (paper, Fig. 8).
    pub psis_gap_target_mm: f64,
    /// The geometry.
    pub seat: SeatGeometry,
}

fn uniform(state: &mut u64, lo: f64, hi: f64) -> f64 {
    let u = rng::unit_f64(rng::splitmix64(state));
    lo + (hi - lo) * u
}

/// Bench cushion height (mm) at `x` (mm, forward is negative).
fn bench_z(x: f64) -> f64 {
    -x * BENCH_PAN_DEG.to_radians().tan()
}

/// Sample number `index` (deterministic): redraws internally until the booster fits the bench.
pub fn sample_seat(index: u64) -> SeatSample {
    let mut st = index.wrapping_mul(0xD1B5_4A32_D192_ED03) ^ 0x5EA7;
    loop {
        if let Some(s) = try_sample(&mut st, index) {
            return s;
        }
    }
}

fn try_sample(st: &mut u64, index: u64) -> Option<SeatSample> {
    let full = index.is_multiple_of(2);
    let posture = [19.0, 44.0, 69.0][(index / 2 % 3) as usize]; // paper: 19 mm, +25, +50
    let mut d_b = uniform(st, 26.4, 197.0); // Table II #2
    let mut d_300 = uniform(st, 48.2, 141.3); // Table II #7
    if index.is_multiple_of(8) {
        // corner of Table II: shallow at the bight, deep at 300 mm = most upright seatback
        d_b = uniform(st, 26.4, 45.0);
        d_300 = uniform(st, 120.0, 141.3);
    }
    let total = uniform(st, 207.9, 405.7); // Table II #3
    let l1 = uniform(
        st,
        107.1_f64.max(total - 210.0),
        288.2_f64.min(total - 34.3),
    ); // #8
    let l2 = total - l1; // #9 = #3 - #8
    let a1 = uniform(st, 55.8, 84.6); // Table II #4
    let a2 = uniform(st, 54.7, 105.2); // Table II #10
    let c_d = uniform(st, 31.6, 142.8); // Table II #5
    let breadth = uniform(st, 293.2, 447.9); // Table II #6
    let wing = uniform(st, 0.0, BOOSTER_WING_MAX_DEG);
    if l1 <= 0.0 || l2 <= 0.0 {
        return None;
    }
    let tb = BENCH_BACK_DEG.to_radians();
    let (b, axis, booster_seatback) = if full {
        let p0 = [-d_b, 0.0];
        let p300 = [300.0 * tb.tan() - d_300, 300.0];
        let dir = [(p300[0] - p0[0]) / 300.0, 1.0];
        let n = (dir[0] * dir[0] + 1.0).sqrt();
        let axis = [dir[0] / n, 1.0 / n];
        let b = [p0[0] + dir[0] * c_d, c_d];
        let kink = [
            b[0] + axis[0] / axis[1] * BOOSTER_WING_HEIGHT_MM,
            b[1] + BOOSTER_WING_HEIGHT_MM,
        ];
        let ang = axis[0].atan2(axis[1]) - wing.to_radians();
        let rise = BOOSTER_BACK_TOP_MM - kink[1];
        let top = [kink[0] + rise * ang.tan(), BOOSTER_BACK_TOP_MM];
        let back = Surface {
            points_xz_mm: vec![top, kink, b],
            width_mm: breadth,
        };
        (b, axis, Some(back))
    } else {
        ([c_d * tb.tan(), c_d], [tb.sin(), tb.cos()], None)
    };
    let dir1 = [-a1.to_radians().sin(), a1.to_radians().cos()];
    let e1 = [b[0] + l1 * dir1[0], b[1] + l1 * dir1[1]];
    let dir2 = [-a2.to_radians().sin(), a2.to_radians().cos()];
    let e2 = [e1[0] + l2 * dir2[0], e1[1] + l2 * dir2[1]];
    // the cushion must end above the bench and before its front edge
    let pan_end_x = -BENCH_PAN_MM * BENCH_PAN_DEG.to_radians().cos();
    if e2[0] < pan_end_x || e2[1] < bench_z(e2[0]) + 10.0 || e1[1] < bench_z(e1[0]) + 10.0 {
        return None;
    }
    let front = [e2[0], bench_z(e2[0]) + 2.0];
    let tp = BENCH_PAN_DEG.to_radians();
    let seat = SeatGeometry {
        bench_cushion: Surface {
            points_xz_mm: vec![
                [0.0, 0.0],
                [-BENCH_PAN_MM * tp.cos(), BENCH_PAN_MM * tp.sin()],
            ],
            width_mm: BENCH_WIDTH_MM,
        },
        bench_back: Surface {
            points_xz_mm: vec![
                [BENCH_BACK_MM * tb.sin(), BENCH_BACK_MM * tb.cos()],
                [0.0, 0.0],
            ],
            width_mm: BENCH_WIDTH_MM,
        },
        booster_cushion_1: Surface {
            points_xz_mm: vec![b, e1],
            width_mm: breadth,
        },
        booster_cushion_2: Surface {
            points_xz_mm: vec![e1, e2, front],
            width_mm: breadth,
        },
        booster_seatback,
        seatback_frame: SagittalFrame {
            origin_xz_mm: b,
            axis_xz: axis,
        },
        psis_gap_target_mm: posture,
    };
    Some(SeatSample {
        full,
        seatback_depth_bight_mm: if full { d_b } else { 0.0 },
        seatback_depth_300_mm: if full { d_300 } else { 0.0 },
        cushion_angle_1_deg: a1,
        cushion_angle_2_deg: a2,
        cushion_length_1_mm: l1,
        cushion_length_2_mm: l2,
        cushion_depth_bight_mm: c_d,
        cushion_breadth_mm: breadth,
        wing_tilt_deg: if full { wing } else { 0.0 },
        psis_gap_target_mm: posture,
        seat,
    })
}
