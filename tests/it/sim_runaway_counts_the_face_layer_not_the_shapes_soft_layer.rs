//! A sphere with a soft layer as compliant as the face's (`t / E` equal) rests with its
//! compression shared half and half: 15 mm in all, 7.5 mm of it in the 10 mm face layer.
//! The runaway check reads the face layer's own strain, 75 %, not 15 / 10 = 150 %, which
//! would reject a run where nothing went through anything (a head's scalp on the bench back
//! foam, a thigh's flesh on a booster cushion).

use std::f64::consts::PI;

use dag::geom::na::V3;
use dag::sim::{IntegrationParameters, SoftLayer};

use crate::block_fixture::{add_sphere, block_world};

#[test]
fn runaway_counts_the_face_layer_not_the_shapes_soft_layer() {
    let (e, h, r) = (1e-3, 10.0, 50.0);
    let soft = SoftLayer {
        modulus_gpa: e,
        thickness_mm: h,
    };
    // in series: stress = u / (h / E + t / E); at rest (E / 2h) V(15) = m g
    let depth = 15.0;
    let cap = PI * depth * depth * (r - depth / 3.0);
    let m = e / (2.0 * h) * cap / 9.81e-3;
    let (mut w, _) = block_world(e, h, 0.5, 1);
    add_sphere(&mut w, m, r, V3::new(100.0, 0.0, r - depth), Some(soft));
    let p = IntegrationParameters {
        end_time_ms: 50.0,
        dt_ms: Some(0.05),
        ..IntegrationParameters::default()
    };
    w.run(&p, |_| {})
        .expect("no runaway: the face layer is at 75 %");
    let top = w
        .pairs
        .iter()
        .find(|q| w.faces[q.face].name == "top")
        .unwrap();
    eprintln!(
        "depth {:.4} mm, face layer strain {:.4}",
        top.max_depth_mm, top.max_strain
    );
    assert!((top.max_depth_mm - depth).abs() < 1e-3 * depth);
    assert!(
        (top.max_strain - 0.75).abs() < 1e-3,
        "strain {}",
        top.max_strain
    );
}
