//! The belt routing step's (pipeline step 5) pictures: the routed belt over the settled
//! occupant and the booster in side and front view (like the paper's Figs. 13 and A14),
//! and the routing sweep at five instants (Fig. 13).

use crate::booster::Booster;
use crate::export::svg::{Anchor, Style, Svg};
use crate::occupant::export::{frontal_outlines, sagittal_outlines};
use crate::occupant::{OccupantModel, OccupantState, Pose};
use crate::scene::{ROUTING_SEGMENTS, Routed, Settled};

/// Horizontal gap between the side and the front view (mm of the drawing).
const GAP_MM: f64 = 150.0;

fn state(settled: &Settled, shift: [f64; 3]) -> OccupantState {
    let poses: Vec<Pose> = settled
        .poses
        .iter()
        .map(|p| Pose {
            position_mm: [
                p.position_mm[0] + shift[0],
                p.position_mm[1] + shift[1],
                p.position_mm[2] + shift[2],
            ],
            orientation_wxyz: p.orientation_wxyz,
        })
        .collect();
    OccupantState {
        poses,
        landmarks: settled.landmarks.clone(),
    }
}

fn bounds(points: impl Iterator<Item = [f64; 2]>) -> ([f64; 2], [f64; 2]) {
    let mut lo = [f64::MAX; 2];
    let mut hi = [f64::MIN; 2];
    for p in points {
        lo = [lo[0].min(p[0]), lo[1].min(p[1])];
        hi = [hi[0].max(p[0]), hi[1].max(p[1])];
    }
    if lo[0] > hi[0] {
        ([0.0; 2], [1.0; 2])
    } else {
        (lo, hi)
    }
}

/// Side view (X aft to the right, Z up) and, to its right, front view (Y, Z, seen from the
/// front: outboard to the left) of the routed belt, its points, the occupant's routing
/// surfaces and the booster; fit measures and flags in the caption.
pub fn route_svg(
    model: &OccupantModel,
    settled: &Settled,
    booster: &Booster,
    routed: &Routed,
    title: &str,
) -> String {
    let st = state(settled, [0.0; 3]);
    let used = |seg: usize| ROUTING_SEGMENTS.iter().any(|s| s.index() == seg);
    let side = sagittal_outlines(model, &st);
    let front = frontal_outlines(model, &st);
    let bt = &settled.booster_transform;
    let q = crate::geom::na::quat(bt.rotation_wxyz);
    let t = crate::geom::na::v3(bt.translation_mm);
    let booster_side: Vec<Vec<[f64; 2]>> = [
        &booster.profile.cushion_outline_mm,
        &booster.profile.seatback_outline_mm,
    ]
    .into_iter()
    .filter(|o| o.len() >= 3)
    .map(|o| {
        o.iter()
            .map(|p| {
                let w = q * crate::geom::na::V3::new(p[0], 0.0, p[1]) + t;
                [w.x, w.z]
            })
            .collect()
    })
    .collect();
    let (slo, shi) = bounds(
        side.iter()
            .flat_map(|(_, o)| o.iter().copied())
            .chain(booster_side.iter().flatten().copied())
            .chain(
                routed
                    .spans
                    .iter()
                    .flat_map(|s| s.path_mm.iter().map(|p| [p[0], p[2]])),
            ),
    );
    let (flo, fhi) = bounds(
        front.iter().flat_map(|(_, o)| o.iter().copied()).chain(
            routed
                .spans
                .iter()
                .flat_map(|s| s.path_mm.iter().map(|p| [p[1], p[2]])),
        ),
    );
    // front view: outboard (-Y) on the left as seen from the front is +Y on the right...
    // drawn as seen from in front of the occupant: screen x = -(Y), shifted right
    let dx = shi[0] + GAP_MM + fhi[0];
    let fmap = |p: [f64; 2]| [dx - p[0], p[1]];
    let lo = [slo[0], slo[1].min(flo[1])];
    let hi = [dx - flo[0], shi[1].max(fhi[1])];
    let mut svg = Svg::new(lo, hi, 60.0);
    let f = svg.font_mm();
    let occ = Style::line("#2ca02c", 0.1 * f).with_fill("rgba(44,160,44,0.15)");
    let occ_unused = Style::line("#9c9c9c", 0.06 * f).dashed("3 2");
    let boost = Style::line("#d62728", 0.12 * f).with_fill("rgba(214,39,40,0.10)");
    let belt = Style::line("#1f3fbf", 0.35 * f);
    let ring = Style::line("#000000", 0.1 * f).with_fill("#ffd700");
    let label = Style::text(0.7 * f, Anchor::Start);
    svg.group("side view");
    for o in &booster_side {
        svg.polygon(o, &boost);
    }
    for (seg, o) in &side {
        svg.polygon(o, if used(*seg) { &occ } else { &occ_unused });
    }
    for s in &routed.spans {
        let pts: Vec<[f64; 2]> = s.path_mm.iter().map(|p| [p[0], p[2]]).collect();
        svg.polyline(&pts, &belt);
    }
    for p in &routed.points {
        svg.circle([p.position_mm[0], p.position_mm[2]], 0.3 * f, &ring);
    }
    svg.end_group();
    svg.group("front view");
    for (seg, o) in &front {
        let o: Vec<[f64; 2]> = o.iter().map(|&p| fmap(p)).collect();
        svg.polygon(&o, if used(*seg) { &occ } else { &occ_unused });
    }
    for s in &routed.spans {
        let pts: Vec<[f64; 2]> = s.path_mm.iter().map(|p| fmap([p[1], p[2]])).collect();
        svg.polyline(&pts, &belt);
    }
    for p in &routed.points {
        let at = fmap([p.position_mm[1], p.position_mm[2]]);
        svg.circle(at, 0.3 * f, &ring);
        svg.text([at[0] + 0.5 * f, at[1]], &p.name, &label);
    }
    svg.end_group();
    let fit = &routed.fit;
    let caption = format!(
        "{title}: guides {}; lap belt {:+.0} mm from ASIS{}, angle {:.0} deg; shoulder belt {:+.0} mm at mid-sternum, {:.0} mm from the neck; flags: {}",
        routed.sliprings.join(" "),
        fit.lap_belt_to_asis_mm,
        if fit.lap_belt_on_thighs {
            " on the thighs"
        } else {
            ""
        },
        fit.lap_belt_angle_deg,
        fit.shoulder_belt_midsternum_mm,
        fit.shoulder_belt_to_neck_mm,
        if routed.flags.is_empty() {
            "none".to_string()
        } else {
            routed
                .flags
                .iter()
                .map(|f| f.name())
                .collect::<Vec<_>>()
                .join(", ")
        }
    );
    svg.text(
        [lo[0], hi[1] + 1.5 * f],
        &caption,
        &Style::text(0.8 * f, Anchor::Start),
    );
    svg.finish()
}

/// One frame of the sweep: occupant outlines, belt polyline, time (ms).
type View = (Vec<Vec<[f64; 2]>>, Vec<[f64; 2]>, f64);

/// The routing sweep (paper Fig. 13): side views of the returning occupant and the belt at
/// each recorded instant, left to right.
pub fn route_frames_svg(
    model: &OccupantModel,
    settled: &Settled,
    routed: &Routed,
    title: &str,
) -> String {
    let frames = &routed.frames;
    let views: Vec<View> = frames
        .iter()
        .map(|fr| {
            let st = state(settled, fr.occupant_offset_mm);
            let outlines = sagittal_outlines(model, &st)
                .into_iter()
                .filter(|(seg, _)| ROUTING_SEGMENTS.iter().any(|s| s.index() == *seg))
                .map(|(_, o)| o)
                .collect();
            let belt = fr.belt_mm.iter().map(|p| [p[0], p[2]]).collect();
            (outlines, belt, fr.time_ms)
        })
        .collect();
    let (lo, hi) = bounds(
        views
            .iter()
            .flat_map(|(o, b, _)| o.iter().flatten().copied().chain(b.iter().copied())),
    );
    let width = hi[0] - lo[0] + GAP_MM;
    let n = views.len().max(1) as f64;
    let mut svg = Svg::new(lo, [lo[0] + width * n - GAP_MM, hi[1]], 60.0);
    let f = svg.font_mm();
    let occ = Style::line("#2ca02c", 0.1 * f).with_fill("rgba(44,160,44,0.15)");
    let belt = Style::line("#1f3fbf", 0.35 * f);
    for (i, (outlines, b, t)) in views.iter().enumerate() {
        let shift = width * i as f64;
        svg.group(&format!("t = {t:.0} ms"));
        for o in outlines {
            let o: Vec<[f64; 2]> = o.iter().map(|p| [p[0] + shift, p[1]]).collect();
            svg.polygon(&o, &occ);
        }
        let b: Vec<[f64; 2]> = b.iter().map(|p| [p[0] + shift, p[1]]).collect();
        svg.polyline(&b, &belt);
        svg.text(
            [lo[0] + shift, lo[1] - 1.5 * f],
            &format!("{t:.0} ms"),
            &Style::text(0.9 * f, Anchor::Start),
        );
        svg.end_group();
    }
    svg.text(
        [lo[0], hi[1] + 1.5 * f],
        title,
        &Style::text(0.9 * f, Anchor::Start),
    );
    svg.finish()
}
