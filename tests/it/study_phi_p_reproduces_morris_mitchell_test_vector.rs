//! phi_p and the minimum distance reproduce the six reference numbers of facts.md
//! (Morris & Mitchell 1995 criterion on X = [[.1,.3],[.3,.9],[.5,.1],[.7,.7],[.9,.5]]).

use dag::study::{Metric, UnitPoint, min_distance, phi_p};

fn design() -> Vec<UnitPoint> {
    [[0.1, 0.3], [0.3, 0.9], [0.5, 0.1], [0.7, 0.7], [0.9, 0.5]]
        .iter()
        .map(|c| UnitPoint {
            continuous: c.to_vec(),
            levels: vec![],
        })
        .collect()
}

fn close(got: f64, want: f64) {
    assert!((got - want).abs() < 1e-9, "got {got:.12}, want {want:.12}");
}

#[test]
fn euclidean_phi_p_for_p_1_2_10_50() {
    let x = design();
    close(phi_p(&x, 1.0, Metric::Euclidean), 18.1365717056);
    close(phi_p(&x, 2.0, Metric::Euclidean), 6.11656196868);
    close(phi_p(&x, 10.0, Metric::Euclidean), 3.54334498308);
    close(phi_p(&x, 50.0, Metric::Euclidean), 3.53553390595);
}

#[test]
fn minimum_distance() {
    close(min_distance(&design(), Metric::Euclidean), 0.282842712475);
}

#[test]
fn city_block_phi_p_for_p_10() {
    close(phi_p(&design(), 10.0, Metric::CityBlock), 2.5093491338);
}
