//! Writing speed of the keyword deck and VTK writers on a 20 x 20 x 25 hex block
//! (10,000 hexes, 11,466 nodes): about a booster mesh.

use criterion::{Criterion, criterion_group, criterion_main};
use dag::export::keyword::Deck;
use dag::export::vtk::VtkGrid;
use std::hint::black_box;

fn mesh() -> (Vec<[f64; 3]>, Vec<[u32; 8]>) {
    let (nx, ny, nz) = (20u32, 20u32, 25u32);
    let id = |i: u32, j: u32, k: u32| i + (nx + 1) * (j + (ny + 1) * k);
    let mut pts = Vec::new();
    for k in 0..=nz {
        for j in 0..=ny {
            for i in 0..=nx {
                pts.push([
                    10.0 * i as f64 + 0.123,
                    10.0 * j as f64 - 0.456,
                    4.0 * k as f64,
                ]);
            }
        }
    }
    let mut hex = Vec::new();
    for k in 0..nz {
        for j in 0..ny {
            for i in 0..nx {
                hex.push([
                    id(i, j, k),
                    id(i + 1, j, k),
                    id(i + 1, j + 1, k),
                    id(i, j + 1, k),
                    id(i, j, k + 1),
                    id(i + 1, j, k + 1),
                    id(i + 1, j + 1, k + 1),
                    id(i, j + 1, k + 1),
                ]);
            }
        }
    }
    (pts, hex)
}

fn bench(c: &mut Criterion) {
    let (pts, hex) = mesh();
    c.bench_function("keyword_deck_10k_hex", |b| {
        b.iter(|| {
            let mut d = Deck::new("bench");
            for (i, p) in pts.iter().enumerate() {
                d.node(i as u32 + 1, *p);
            }
            for (e, h) in hex.iter().enumerate() {
                d.solid(e as u32 + 1, 1, h.map(|n| n + 1));
            }
            black_box(d.finish())
        })
    });
    c.bench_function("vtk_10k_hex", |b| {
        b.iter(|| {
            let mut g = VtkGrid::new("bench");
            g.add_points(&pts).unwrap();
            g.add_hexahedra(&hex).unwrap();
            black_box(g.to_string())
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
