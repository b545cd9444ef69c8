//! The belt VTK grid has the deck's nodes as points, one VTK_LINE per element joining
//! consecutive points then one VTK_VERTEX per belt point at its position, the `span` and
//! `point` cell arrays and the `tension_kn` point array: a span's tension on its interior
//! nodes, the mean of the two spans' on a slipring.

use crate::belt_fixture;
use crate::readers;
use dag::export::belt_deck::{belt_mesh, belt_vtk};

/// The values of the `SCALARS name` array (independent of the shared reader).
fn scalars(text: &str, name: &str) -> Vec<f64> {
    let head = format!("SCALARS {name} ");
    let mut lines = text.lines().skip_while(|l| !l.starts_with(&head));
    lines.next().expect("array present");
    assert_eq!(lines.next(), Some("LOOKUP_TABLE default"));
    lines.map_while(|l| l.parse::<f64>().ok()).collect()
}

#[test]
fn belt_vtk_counts_and_values_are_consistent() {
    let r = belt_fixture::routed();
    let m = belt_mesh(&r).unwrap();
    let text = belt_vtk(&r).unwrap();
    let g = readers::vtk::read(&text);
    let want = belt_fixture::expected_nodes(&r);
    assert_eq!(g.points.len(), want.len());
    for (a, b) in g.points.iter().zip(&want) {
        assert!((0..3).all(|k| (a[k] - b[k]).abs() < 1e-9));
    }
    let segments: usize = r.spans.iter().map(|s| s.path_mm.len() - 1).sum();
    assert_eq!(g.cells.len(), segments + r.points.len());
    assert!(g.types[..segments].iter().all(|&t| t == 3));
    assert!(g.types[segments..].iter().all(|&t| t == 1));
    for (i, c) in g.cells[..segments].iter().enumerate() {
        assert_eq!(c, &vec![i, i + 1]);
    }
    for (c, p) in g.cells[segments..].iter().zip(&r.points) {
        let q = g.points[c[0]];
        assert!(
            (0..3).all(|k| (q[k] - p.position_mm[k]).abs() < 1e-9),
            "{}",
            p.name
        );
    }
    assert_eq!(
        g.cell_arrays,
        vec![
            ("point".to_string(), g.cells.len()),
            ("span".to_string(), g.cells.len())
        ]
    );
    assert_eq!(
        g.point_arrays,
        vec![("tension_kn".to_string(), g.points.len())]
    );

    let span = scalars(&text, "span");
    for (i, e) in m.elements.iter().enumerate() {
        assert_eq!(span[i], e.span as f64);
    }
    assert!(span[segments..].iter().all(|&s| s == -1.0));
    let t = scalars(&text, "tension_kn");
    let tk = |k: usize| r.spans[k].tension_kn;
    // first interior node of span 4 (6 interior nodes in it, span tensions differ)
    let sr2 = m.point_nodes[4];
    assert_eq!(t[sr2 + 1], tk(4));
    assert!((t[sr2] - 0.5 * (tk(3) + tk(4))).abs() < 1e-12);
    assert_eq!(t[0], tk(0));
    assert_eq!(t[t.len() - 1], tk(6));
}
