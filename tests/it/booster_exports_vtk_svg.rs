//! The VTK export declares exactly the booster + bench points and cells (read back by a small
//! independent reader), and the SVG drawing is balanced XML carrying the eight Fig. 7
//! parameter labels A-H with their values.

use dag::booster::export::{booster_vtk, profile_svg};
use dag::booster::*;
use dag::testkit;

#[test]
fn vtk_counts_match_the_meshes() {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let b = build_meshed(
        &testkit::reference_spec(),
        &bench,
        &BoosterSettings::default(),
    )
    .unwrap();
    let text = booster_vtk(&b, Some(&bench)).unwrap();
    let mut lines = text.lines();
    let find = |lines: &mut std::str::Lines, key: &str| -> Vec<usize> {
        let l = lines.find(|l| l.starts_with(key)).unwrap();
        l.split_whitespace()
            .skip(1)
            .filter_map(|t| t.parse().ok())
            .collect()
    };
    let pts = find(&mut lines, "POINTS")[0];
    assert_eq!(pts, b.mesh.nodes.len() + bench.mesh.nodes.len());
    let cells = find(&mut lines, "CELLS");
    let n_hex = b.mesh.solids.len() + bench.mesh.solids.len();
    let n_quad = b.mesh.shells.len();
    assert_eq!(cells[0], n_hex + n_quad);
    assert_eq!(cells[1], n_hex * 9 + n_quad * 5);
    let types: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.starts_with("CELL_TYPES"))
        .skip(1)
        .take(cells[0])
        .collect();
    assert_eq!(types.iter().filter(|t| t.trim() == "12").count(), n_hex);
    assert_eq!(types.iter().filter(|t| t.trim() == "9").count(), n_quad);
}

#[test]
fn svg_is_balanced_and_labelled() {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let spec = testkit::reference_spec();
    let b = build(&spec, &bench, &BoosterSettings::default()).unwrap();
    let svg = profile_svg(&b, &bench);
    // Tag balance: every opened element is closed in order (self-closing tags excluded).
    let mut stack: Vec<String> = Vec::new();
    let mut rest = svg.as_str();
    while let Some(i) = rest.find('<') {
        let j = rest[i..].find('>').unwrap() + i;
        let tag = &rest[i + 1..j];
        rest = &rest[j + 1..];
        if tag.starts_with('?') || tag.starts_with('!') || tag.ends_with('/') {
            continue;
        }
        if let Some(name) = tag.strip_prefix('/') {
            assert_eq!(stack.pop().as_deref(), Some(name.trim()));
        } else {
            stack.push(tag.split_whitespace().next().unwrap().to_string());
        }
    }
    assert!(stack.is_empty(), "unclosed {stack:?}");
    for label in [
        format!("A {:.1}", spec.seatback_depth_bight_mm),
        format!("B {:.1}", spec.total_cushion_length_mm),
        format!("C {:.1}", spec.cushion_angle_1_deg),
        format!("D {:.1}", spec.cushion_depth_bight_mm),
        format!("E {:.1}", spec.seatback_depth_300_mm),
        format!("F {:.1}", spec.cushion_length_1_mm),
        format!("G {:.1}", spec.cushion_length_2_mm),
        format!("H {:.1}", spec.cushion_angle_2_deg),
    ] {
        assert!(svg.contains(&format!(">{label}<")), "missing label {label}");
    }
}
