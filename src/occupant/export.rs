//! Exchange files of a placed occupant: a tessellated surface (for VTK), a sagittal drawing
//! over the seat like the paper's Fig. 12 (SVG), and the LS-DYNA deck that places a
//! user-supplied seed model with the positioning transform (`*INCLUDE_TRANSFORM`).
use super::landmarks::LandmarkId;
use super::model::{OccupantModel, OccupantState};
use super::position::{Placement, SeatGeometry};
use crate::export::keyword::{Deck, IdOffsets, TransformOp};
use crate::export::svg::{Anchor, Style, Svg};
use crate::export::vtk::{VtkError, VtkGrid};
use crate::geom::ShapeKind;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// Latitude and longitude divisions of a tessellated shape.
const LAT: usize = 10;
const LON: usize = 20;

fn uq(wxyz: [f64; 4]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(wxyz[0], wxyz[1], wxyz[2], wxyz[3]))
}

/// One tessellated shape: a (LAT+1) x LON grid of global points, and its segment index.
pub struct ShapeMesh {
    pub segment: usize,
    pub points: Vec<[f64; 3]>,
}

/// Every contact shape of the occupant in `state`, as global surface grids.
pub fn tessellate(model: &OccupantModel, state: &OccupantState) -> Vec<ShapeMesh> {
    let mut out = Vec::new();
    for (si, seg) in model.segments.iter().enumerate() {
        let pose = &state.poses[si];
        let qs = uq(pose.orientation_wxyz);
        let ps = Vector3::from(pose.position_mm);
        for sh in &seg.shapes {
            let ql = uq(sh.orientation_wxyz);
            let c = Vector3::from(sh.centre_mm);
            let mut points = Vec::with_capacity((LAT + 1) * LON);
            for i in 0..=LAT {
                let th = std::f64::consts::PI * i as f64 / LAT as f64; // 0 = +z pole
                for j in 0..LON {
                    let ph = 2.0 * std::f64::consts::PI * j as f64 / LON as f64;
                    let (s, co) = (th.sin(), th.cos());
                    let local = match sh.kind {
                        ShapeKind::Ellipsoid { semi_axes_mm: a } => {
                            Vector3::new(a[0] * s * ph.cos(), a[1] * s * ph.sin(), a[2] * co)
                        }
                        ShapeKind::Capsule {
                            half_length_mm: h,
                            radius_mm: r,
                        } => {
                            let z = if co >= 0.0 { h + r * co } else { -h + r * co };
                            Vector3::new(r * s * ph.cos(), r * s * ph.sin(), z)
                        }
                    };
                    let g = qs * (c + ql * local) + ps;
                    points.push([g.x, g.y, g.z]);
                }
            }
            out.push(ShapeMesh {
                segment: si,
                points,
            });
        }
    }
    out
}

/// VTK of the occupant's contact surfaces (quads), with the segment index per cell.
pub fn vtk(model: &OccupantModel, state: &OccupantState, title: &str) -> Result<String, VtkError> {
    let mut g = VtkGrid::new(title);
    let mut seg_of_cell = Vec::new();
    for m in tessellate(model, state) {
        let base = g.add_points(&m.points)?;
        let mut quads = Vec::with_capacity(LAT * LON);
        for i in 0..LAT {
            for j in 0..LON {
                let a = base + (i * LON + j) as u32;
                let b = base + (i * LON + (j + 1) % LON) as u32;
                let c = base + ((i + 1) * LON + (j + 1) % LON) as u32;
                let d = base + ((i + 1) * LON + j) as u32;
                quads.push([a, b, c, d]);
            }
        }
        seg_of_cell.extend(std::iter::repeat_n(m.segment as i32, quads.len()));
        g.add_quads(&quads)?;
    }
    g.add_cell_int("segment", &seg_of_cell)?;
    Ok(g.to_string())
}

/// Convex hull of 2-D points (Andrew's monotone chain), counter-clockwise.
fn hull(mut p: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut h: Vec<[f64; 2]> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = h.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    h
}

/// Outlines of every contact shape projected on the plane of global axes `u`, `v`: the
/// hull of its projected surface.
fn outlines(
    model: &OccupantModel,
    state: &OccupantState,
    u: usize,
    v: usize,
) -> Vec<(usize, Vec<[f64; 2]>)> {
    tessellate(model, state)
        .into_iter()
        .map(|m| {
            (
                m.segment,
                hull(m.points.iter().map(|p| [p[u], p[v]]).collect()),
            )
        })
        .collect()
}

/// Sagittal outlines (XZ) of every contact shape.
pub fn sagittal_outlines(
    model: &OccupantModel,
    state: &OccupantState,
) -> Vec<(usize, Vec<[f64; 2]>)> {
    outlines(model, state, 0, 2)
}

/// Frontal outlines (YZ) of every contact shape, as the paper's front views.
pub fn frontal_outlines(
    model: &OccupantModel,
    state: &OccupantState,
) -> Vec<(usize, Vec<[f64; 2]>)> {
    outlines(model, state, 1, 2)
}

/// The Fig. 12 style drawing: occupant outline over booster and bench, the PSIS target gap
/// marked. `outlines` are extra closed outlines (booster body, bench blocks) to draw.
pub fn svg_placement(
    model: &OccupantModel,
    placement: &Placement,
    seat: &SeatGeometry,
    outlines: &[(&str, Vec<[f64; 2]>)],
    title: &str,
) -> String {
    // The drawing shows X aft to the right, as the paper's side views.
    let shapes = sagittal_outlines(model, &placement.state);
    let mut lo = [f64::MAX, f64::MAX];
    let mut hi = [f64::MIN, f64::MIN];
    let mut grow = |p: [f64; 2]| {
        lo = [lo[0].min(p[0]), lo[1].min(p[1])];
        hi = [hi[0].max(p[0]), hi[1].max(p[1])];
    };
    shapes
        .iter()
        .flat_map(|(_, o)| o.iter())
        .for_each(|p| grow(*p));
    outlines
        .iter()
        .flat_map(|(_, o)| o.iter())
        .for_each(|p| grow(*p));
    let mut svg = Svg::new(lo, hi, 60.0);
    let bench_style = Style::line("#1f77b4", 1.5).with_fill("#dbe9f6");
    let booster_style = Style::line("#d62728", 1.5).with_fill("#f9dcdc");
    svg.group("seat");
    for (name, o) in outlines {
        let st = if name.starts_with("bench") {
            &bench_style
        } else {
            &booster_style
        };
        svg.polygon(o, st);
    }
    let surf = Style::line("#333333", 0.8).dashed("4 2");
    for s in [
        &seat.bench_cushion,
        &seat.bench_back,
        &seat.booster_cushion_1,
        &seat.booster_cushion_2,
    ] {
        svg.polyline(&s.points_xz_mm, &surf);
    }
    if let Some(b) = &seat.booster_seatback {
        svg.polyline(&b.points_xz_mm, &surf);
    }
    svg.end_group();
    svg.group("occupant");
    let occ = Style::line("#2ca02c", 1.0).with_fill("rgba(44,160,44,0.15)");
    for (_, o) in &shapes {
        svg.polygon(o, &occ);
    }
    for lm in &placement.state.landmarks {
        svg.circle(
            [lm.position_mm[0], lm.position_mm[2]],
            3.0,
            &Style::filled("#000000"),
        );
    }
    svg.end_group();
    // The target gap: PSIS midpoint to the seatback line along its normal.
    let psis = |id| placement.state.landmark(id).map(|p| [p[0], p[2]]);
    if let (Some(l), Some(r)) = (psis(LandmarkId::PsisL), psis(LandmarkId::PsisR)) {
        let m = [(l[0] + r[0]) / 2.0, (l[1] + r[1]) / 2.0];
        let f = &seat.seatback_frame;
        let n = (f.axis_xz[0].powi(2) + f.axis_xz[1].powi(2)).sqrt();
        let ax = [f.axis_xz[0] / n, f.axis_xz[1] / n];
        let rel = [m[0] - f.origin_xz_mm[0], m[1] - f.origin_xz_mm[1]];
        let along = rel[0] * ax[0] + rel[1] * ax[1];
        let foot = [
            f.origin_xz_mm[0] + along * ax[0],
            f.origin_xz_mm[1] + along * ax[1],
        ];
        svg.dimension_offset(
            m,
            foot,
            &format!(
                "PSIS gap {:.1} mm (target {:.0})",
                placement.psis_gap_mm, seat.psis_gap_target_mm
            ),
            -40.0,
        );
    }
    svg.text(
        [lo[0], hi[1] + 30.0],
        &format!(
            "{title}: seed recline {} / extension {}, extra rotation {:.0} deg",
            placement.recline_index, placement.extension_index, placement.extra_rotation_deg
        ),
        &Style::text(1.3 * svg.font_mm(), Anchor::Start),
    );
    svg.finish()
}

/// An LS-DYNA deck placing the seed model file with the positioning transform
/// (`x' = R x + t`: rotate about the global origin, then translate).
pub fn transform_deck(
    placement: &Placement,
    seed_model_file: &str,
    title: &str,
) -> Result<String, String> {
    // Rounded to what positioning resolves (its tolerance is 0.005 mm), so every value is
    // exact in 9 columns and the fixed-format fields keep a separating blank.
    let round = |x: f64, per_unit: f64| (x * per_unit).round() / per_unit;
    let q = uq(placement.transform.rotation_wxyz);
    let mut ops = Vec::new();
    if let Some((axis, angle)) = q.axis_angle() {
        ops.push(TransformOp::Rotate {
            axis: [round(axis.x, 1e6), round(axis.y, 1e6), round(axis.z, 1e6)],
            point: [0.0, 0.0, 0.0],
            angle_deg: round(angle.to_degrees(), 1e4),
        });
    }
    let t = placement.transform.translation_mm.map(|t| round(t, 1e4));
    ops.push(TransformOp::Translate(t));
    let mut d = Deck::new(title);
    d.comment(&format!(
        "dag: occupant seed recline {} extension {} placed per Appendix D (Table A2)",
        placement.recline_index, placement.extension_index
    ));
    d.define_transformation(1, &ops);
    d.include_transform(seed_model_file, IdOffsets::default(), 1);
    d.try_finish().map_err(|e| e.to_string())
}
