//! A VTK legacy file read back by an independent little reader has consistent counts
//! (POINTS n, CELLS n size, CELL_TYPES n, data arrays of n values) and the geometry written.

use dag::export::vtk::VtkGrid;

use crate::readers;
use readers::vtk::read;

#[test]
fn vtk_counts_and_geometry_read_back() {
    let mut g = VtkGrid::new("booster mesh");
    let mut pts = Vec::new();
    for k in 0..2 {
        for j in 0..2 {
            for i in 0..3 {
                pts.push([10.0 * i as f64, 12.5 * j as f64, -3.25 * k as f64]);
            }
        }
    }
    pts.push([1e-7, 2.0e5, -0.1]);
    g.add_points(&pts).unwrap();
    let n = |i: u32, j: u32, k: u32| i + 3 * j + 6 * k;
    let hexes: Vec<[u32; 8]> = (0..2)
        .map(|i| {
            [
                n(i, 0, 0),
                n(i + 1, 0, 0),
                n(i + 1, 1, 0),
                n(i, 1, 0),
                n(i, 0, 1),
                n(i + 1, 0, 1),
                n(i + 1, 1, 1),
                n(i, 1, 1),
            ]
        })
        .collect();
    g.add_hexahedra(&hexes).unwrap();
    g.add_quads(&[[6, 7, 10, 9]]).unwrap();
    g.add_lines(&[[0, 12]]).unwrap();
    g.add_polyline(&[0, 1, 2, 5]).unwrap();
    g.add_vertices(&[12]).unwrap();
    g.add_cell_int("part_id", &[1, 1, 2, 3, 4, 5]).unwrap();
    g.add_cell_scalar("volume_mm3", &[1.0, 2.0, 0.0, 0.0, 0.0, 0.0])
        .unwrap();
    let disp: Vec<[f64; 3]> = (0..13).map(|i| [i as f64, 0.5, -1.0]).collect();
    g.add_point_vector("displacement_mm", &disp).unwrap();

    let r = read(&g.to_string());
    assert_eq!(r.points, pts);
    assert_eq!(r.cells.len(), 6);
    assert_eq!(r.types, [12, 12, 9, 3, 4, 1]);
    assert_eq!(r.cells[1], hexes[1].map(|v| v as usize));
    assert_eq!(r.cells[4], [0, 1, 2, 5]);
    assert!(r.cells.iter().flatten().all(|&p| p < r.points.len()));
    assert_eq!(
        r.cell_arrays,
        [("part_id".to_string(), 6), ("volume_mm3".to_string(), 6)]
    );
    assert_eq!(r.point_arrays, [("displacement_mm".to_string(), 13)]);
}
