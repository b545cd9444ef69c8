//! A belt between two anchors stops a 20 kg sphere driven into it at 10 mm/ms (a 6-year-old's
//! mass at the crash's delta-V order): the sphere never passes the belt line by more than its
//! radius, it is thrown back, and the elastic webbing returns no more energy than it took.
use super::ball_belt_fixture::ball_and_belt;
use dag::geom::na::V3;
use dag::sim::IntegrationParameters;

#[test]
fn belt_between_anchors_stops_a_sphere_and_throws_it_back() {
    for le in [12.0, 25.0] {
        let (mut w, b) = ball_and_belt(le);
        let p = IntegrationParameters {
            end_time_ms: 50.0,
            gravity_mm_ms2: V3::zeros(),
            history_interval_ms: 0.5,
            ..IntegrationParameters::default()
        };
        let mut min_x = f64::INFINITY;
        let mut peak = 0.0f64;
        w.run(&p, |w| {
            min_x = min_x.min(w.bodies[b].com_mm.x);
            let t = w.belts[0].spans[0]
                .tension
                .iter()
                .copied()
                .fold(0.0, f64::max);
            peak = peak.max(t);
        })
        .unwrap();
        let v = w.bodies[b].velocity.x;
        // the sphere's centre stops short of the belt line minus its radius (it did not go
        // through), the webbing carried the load, and it came back no faster than it went in
        assert!(
            min_x > -80.0,
            "le {le}: the sphere went through to x = {min_x}"
        );
        assert!(peak > 5.0, "le {le}: peak tension {peak} kN");
        assert!(v > 0.0 && v <= 10.0, "le {le}: rebound {v} mm/ms");
    }
}
