//! SVG drawings and charts are well-formed XML: every tag closes in order, attributes are
//! quoted, text is escaped (checked by a small tag-balance checker written here; no XML
//! parser is among the dependencies).

use dag::export::plot::{Series, line_chart};
use dag::export::svg::{Anchor, Style, Svg};

use crate::readers;
use readers::svg::check_xml;

#[test]
fn drawing_with_every_primitive_is_well_formed() {
    let mut s = Svg::new([-50.0, -10.0], [600.0, 700.0], 10.0);
    s.group("bench <seat> & back");
    s.polyline(&[[0.0, 0.0], [500.0, 130.0]], &Style::line("black", 0.5));
    s.polygon(
        &[[0.0, 0.0], [-20.0, 600.0], [0.0, 610.0]],
        &Style::line("#333", 0.3).with_fill("#eee").dashed("2 1"),
    );
    s.group("booster");
    s.line([0.0, 50.0], [300.0, 50.0], &Style::default());
    s.circle([150.0, 300.0], 20.0, &Style::filled("red"));
    s.end_group();
    s.text(
        [10.0, 650.0],
        "depth \"A\" < 100 mm & 'B'",
        &Style::text(4.0, Anchor::Start),
    );
    s.dimension([0.0, 0.0], [300.0, 0.0], "300 mm");
    s.dimension_offset([0.0, 0.0], [0.0, 300.0], "h < 300", 15.0);
    s.angle_arc([0.0, 0.0], 0.0, 15.0, 80.0, "15°");
    s.legend(
        [400.0, 650.0],
        &[
            ("belt", Style::line("blue", 0.5)),
            ("a & b", Style::line("red", 0.5)),
        ],
    );
    let doc = s.finish(); // closes the still-open outer group
    let names = check_xml(&doc);
    assert_eq!(names.iter().filter(|n| *n == "g").count(), 3);
    assert!(doc.contains("depth &quot;A&quot; &lt; 100 mm &amp; &apos;B&apos;"));
}

#[test]
fn line_chart_is_well_formed_with_one_group_per_series() {
    let t: Vec<(f64, f64)> = (0..=120)
        .map(|i| (i as f64, (i as f64 / 10.0).sin() * 24.0))
        .collect();
    let doc = line_chart(
        &[
            Series::line("pulse <g>", t.clone()),
            Series::dots("samples", t.iter().step_by(10).copied().collect()),
            Series::line("empty", vec![]),
        ],
        "time (ms)",
        "acceleration (g)",
        "FMVSS 213 & friends",
    );
    let names = check_xml(&doc);
    for i in 0..3 {
        assert!(doc.contains(&format!("<g id=\"series-{i}\">")));
    }
    assert_eq!(names.iter().filter(|n| *n == "circle").count(), 13);
    assert!(doc.contains(">time (ms)</text>"));
    // no data: still a valid chart
    check_xml(&line_chart(&[], "x", "y", "nothing"));
}
