//! A sphere sunk 1.5 radii into a block's top, its centre 0.8 radii behind the front edge:
//! its point farthest into the block is 1.8 radii behind the front face and inside its
//! outline, deeper than it is in the top. The faces of one solid (`Face::block`) give a
//! shape to the face it sinks least into: the top holds it at the closed-form
//! shadow-volume sink (its deepest point is over the top, which takes the whole cap) and
//! the front never pushes it; as two unrelated faces the front throws it forward.

use std::f64::consts::PI;

use dag::geom::na::V3;
use dag::sim::IntegrationParameters;

use crate::block_fixture::{add_sphere, block_world};

const H: f64 = 50.0;
const M: f64 = 1.0;
const G: f64 = 9.81e-3;
const R: f64 = 2.5;

fn shadow(d: f64) -> f64 {
    if d <= R {
        PI * d * d * (R - d / 3.0)
    } else {
        PI * R.powi(3) * (2.0 / 3.0 + d / R - 1.0)
    }
}

/// Rest depth in the top and the sphere's horizontal travel (mm).
fn rest(block: u32) -> Result<(f64, f64), String> {
    let e = M * G * H / shadow(1.5 * R);
    let (mut w, _) = block_world(e, H, 0.5, block);
    let x0 = 0.8 * R;
    // placed at its rest depth
    let body = add_sphere(&mut w, M, R, V3::new(x0, 0.0, R - 1.5 * R), None);
    let p = IntegrationParameters {
        end_time_ms: 100.0,
        dt_ms: Some(0.02),
        ..IntegrationParameters::default()
    };
    w.run(&p, |_| {}).map_err(|e| e.to_string())?;
    let top = w
        .pairs
        .iter()
        .find(|q| w.faces[q.face].name == "top")
        .unwrap();
    Ok((top.max_depth_mm, w.bodies[body].com_mm.x - x0))
}

#[test]
fn sphere_sunk_at_a_block_edge_is_held_by_the_top_not_thrown_out_of_the_front() {
    let (depth, dx) = rest(1).expect("rests");
    eprintln!(
        "one solid: depth {depth:.6} mm (closed form {}), moved {dx:.2e} mm",
        1.5 * R
    );
    assert!((depth - 1.5 * R).abs() < 1e-6, "depth {depth}");
    assert!(dx.abs() < 1e-9, "the front pushed it {dx} mm");
    // two unrelated faces: the front sees it 40 mm deep and throws it out (or is refused
    // as a runaway)
    match rest(0) {
        Ok((_, dx)) => assert!(dx < -1.0, "front face ignored: moved {dx} mm"),
        Err(e) => eprintln!("two faces: {e}"),
    }
}
