//! A routed belt built by hand for the belt export tests: the eight points of a full
//! booster's belt (outboard lap anchor, SR5, SR4 on a strap, the buckle SR3 on its strap,
//! SR2, SR1, D-ring, retractor) with 3 interior nodes on every span but one (5 on the
//! shoulder span), awkward coordinates, the webbing of every span slightly shorter than its
//! path (taut) except span 3 (SR3 -> SR2), which is 4 mm slack.
#![allow(dead_code)]

use dag::booster::Retractor;
use dag::scene::{BeltFit, RouteSettings, Routed, RoutedPoint, RoutedSpan};

/// Points: (name, kind, held by, position mm, strap base, friction).
type PointRow = (
    &'static str,
    &'static str,
    &'static str,
    [f64; 3],
    Option<[f64; 3]>,
    f64,
);

pub const POINTS: [PointRow; 8] = [
    (
        "lap-anchor",
        "anchor",
        "bench",
        [101.25, -231.5, 12.125],
        None,
        0.0,
    ),
    (
        "SR5",
        "slipring",
        "booster",
        [20.5, -180.25, 110.75],
        None,
        0.1,
    ),
    (
        "SR4",
        "slipring",
        "strap",
        [15.125, 170.5, 112.0],
        Some([60.0, 175.0, 60.0]),
        0.12,
    ),
    (
        "SR3",
        "slipring",
        "strap",
        [40.0, 130.375, 140.5],
        Some([101.25, 231.5, 12.125]),
        0.1,
    ),
    (
        "SR2",
        "slipring",
        "booster",
        [-20.0, 60.0, 300.0],
        None,
        0.1,
    ),
    (
        "SR1",
        "slipring",
        "booster",
        [130.0, -140.0, 520.0],
        None,
        0.08,
    ),
    (
        "d-ring",
        "slipring",
        "bench",
        [260.0, -255.5, 610.25],
        None,
        0.15,
    ),
    (
        "retractor",
        "retractor",
        "bench",
        [300.0, -250.0, 300.0],
        None,
        0.0,
    ),
];

/// Interior node count of each span.
pub const INTERIOR: [usize; 7] = [3, 3, 3, 3, 5, 3, 3];
/// The slack span and its slack (mm).
pub const SLACK_SPAN: usize = 3;
pub const SLACK_MM: f64 = 4.0;
/// Taut spans: webbing shorter than the path by this fraction.
pub const STRETCH: f64 = 1e-4;

fn length(p: &[[f64; 3]]) -> f64 {
    p.windows(2)
        .map(|w| {
            ((w[1][0] - w[0][0]).powi(2)
                + (w[1][1] - w[0][1]).powi(2)
                + (w[1][2] - w[0][2]).powi(2))
            .sqrt()
        })
        .sum()
}

/// The routed belt.
pub fn routed() -> Routed {
    let points: Vec<RoutedPoint> = POINTS
        .iter()
        .map(|&(name, kind, held_by, p, base, friction)| RoutedPoint {
            name: name.into(),
            kind: kind.into(),
            held_by: held_by.into(),
            position_mm: p,
            base_mm: base,
            strap_mm: base.map(|b| {
                ((p[0] - b[0]).powi(2) + (p[1] - b[1]).powi(2) + (p[2] - b[2]).powi(2)).sqrt() + 1.5
            }),
            friction,
            wrap_deg: 30.0,
        })
        .collect();
    let spans: Vec<RoutedSpan> = (0..7)
        .map(|k| {
            let (a, b) = (POINTS[k].3, POINTS[k + 1].3);
            let n = INTERIOR[k] + 1;
            // nodes along the chord, bowed off it by a sine so the chords differ
            let path: Vec<[f64; 3]> = (0..=n)
                .map(|i| {
                    let t = i as f64 / n as f64;
                    let bow = 25.0 * (std::f64::consts::PI * t).sin() * (1.0 + 0.3 * t);
                    [
                        a[0] + (b[0] - a[0]) * t + bow,
                        a[1] + (b[1] - a[1]) * t + 0.37 * bow,
                        a[2] + (b[2] - a[2]) * t - 0.11 * bow,
                    ]
                })
                .collect();
            let l = length(&path);
            let webbing = if k == SLACK_SPAN {
                l + SLACK_MM
            } else {
                l * (1.0 - STRETCH)
            };
            RoutedSpan {
                from: POINTS[k].0.into(),
                to: POINTS[k + 1].0.into(),
                path_mm: path,
                webbing_mm: webbing,
                tension_kn: if k == SLACK_SPAN {
                    0.0
                } else {
                    0.014 * (1.0 + k as f64)
                },
                max_tension_kn: 0.1,
            }
        })
        .collect();
    let webbing = spans.iter().map(|s| s.webbing_mm).sum();
    Routed {
        lap_anchor: "forward".into(),
        points,
        spans,
        sliprings: vec![
            "SR1".into(),
            "SR2".into(),
            "SR3".into(),
            "SR4".into(),
            "SR5".into(),
        ],
        fit: BeltFit {
            lap_belt_to_asis_mm: 10.0,
            lap_belt_on_thighs: true,
            shoulder_belt_midsternum_mm: 5.0,
            shoulder_belt_to_neck_mm: 30.0,
            lap_belt_angle_deg: 60.0,
        },
        flags: vec![],
        webbing_mm: webbing,
        retractor_payout_mm: -12.0,
        pretension_kn: 0.014,
        residual_ke_mj: 0.01,
        dt_ms: 0.03,
        steps: 1000,
        dt_limited_by: "belt".into(),
        frames: vec![],
        crease_fill: RouteSettings::default().crease_fill,
    }
}

/// The expected belt nodes in order: first point, then per span its interior path nodes and
/// its end point.
pub fn expected_nodes(r: &Routed) -> Vec<[f64; 3]> {
    let mut v = vec![r.points[0].position_mm];
    for (k, s) in r.spans.iter().enumerate() {
        v.extend_from_slice(&s.path_mm[1..s.path_mm.len() - 1]);
        v.push(r.points[k + 1].position_mm);
    }
    v
}

pub fn settings() -> RouteSettings {
    RouteSettings::default()
}

/// The routing's (elastic) webbing as the belt deck describes it.
pub fn webbing() -> dag::export::belt_deck::Webbing {
    (&settings()).into()
}

pub fn retractor() -> Retractor {
    Retractor::default()
}

/// The standalone deck written to a temp dir and parsed by dynars.
pub fn parsed(text: &str) -> (tempfile::TempDir, dynars::deck::Deck) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("belt.k");
    std::fs::write(&path, text).unwrap();
    let deck = dynars::deck::parse_deck(&path).unwrap();
    (dir, deck)
}
