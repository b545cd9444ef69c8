//! A VTK legacy file read back by an independent little reader has consistent counts
//! (POINTS n, CELLS n size, CELL_TYPES n, data arrays of n values) and the geometry written.

use dag::export::vtk::VtkGrid;

/// Minimal legacy-VTK reader: whitespace tokens, sections by keyword.
struct Read {
    points: Vec<[f64; 3]>,
    cells: Vec<Vec<usize>>,
    types: Vec<u8>,
    cell_arrays: Vec<(String, usize)>,
    point_arrays: Vec<(String, usize)>,
}

fn read(text: &str) -> Read {
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("# vtk DataFile Version 3.0"));
    let _title = lines.next().unwrap();
    assert_eq!(lines.next(), Some("ASCII"));
    assert_eq!(lines.next(), Some("DATASET UNSTRUCTURED_GRID"));
    let rest: Vec<&str> = lines.flat_map(str::split_whitespace).collect();
    let mut i = 0;
    let mut r = Read {
        points: vec![],
        cells: vec![],
        types: vec![],
        cell_arrays: vec![],
        point_arrays: vec![],
    };
    let mut section = "";
    let mut n_section = 0;
    while i < rest.len() {
        match rest[i] {
            "POINTS" => {
                let n: usize = rest[i + 1].parse().unwrap();
                i += 3;
                for _ in 0..n {
                    let p = [0, 1, 2].map(|k| rest[i + k].parse::<f64>().unwrap());
                    r.points.push(p);
                    i += 3;
                }
            }
            "CELLS" => {
                let n: usize = rest[i + 1].parse().unwrap();
                let size: usize = rest[i + 2].parse().unwrap();
                i += 3;
                let start = i;
                for _ in 0..n {
                    let k: usize = rest[i].parse().unwrap();
                    r.cells
                        .push((1..=k).map(|j| rest[i + j].parse().unwrap()).collect());
                    i += k + 1;
                }
                assert_eq!(
                    i - start,
                    size,
                    "CELLS size = number of integers that follow"
                );
            }
            "CELL_TYPES" => {
                let n: usize = rest[i + 1].parse().unwrap();
                r.types = rest[i + 2..i + 2 + n]
                    .iter()
                    .map(|t| t.parse().unwrap())
                    .collect();
                i += 2 + n;
            }
            "CELL_DATA" | "POINT_DATA" => {
                section = rest[i];
                n_section = rest[i + 1].parse().unwrap();
                i += 2;
            }
            "SCALARS" => {
                let name = rest[i + 1].to_string();
                assert_eq!(rest[i + 3..i + 6], ["1", "LOOKUP_TABLE", "default"]);
                i += 6;
                let vals = &rest[i..i + n_section];
                assert!(vals.iter().all(|v| v.parse::<f64>().is_ok()));
                i += n_section;
                let list = if section == "CELL_DATA" {
                    &mut r.cell_arrays
                } else {
                    &mut r.point_arrays
                };
                list.push((name, n_section));
            }
            "VECTORS" => {
                let name = rest[i + 1].to_string();
                i += 3;
                assert!(
                    rest[i..i + 3 * n_section]
                        .iter()
                        .all(|v| v.parse::<f64>().is_ok())
                );
                i += 3 * n_section;
                r.point_arrays.push((name, n_section));
            }
            other => panic!("unexpected token {other:?}"),
        }
    }
    r
}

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
