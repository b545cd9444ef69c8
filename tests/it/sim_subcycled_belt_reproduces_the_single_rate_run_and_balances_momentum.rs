//! Belt subcycling (`IntegrationParameters::subcycle_belts`): a 20 kg sphere driven at 10
//! mm/ms into a belt between two anchors, once with every step at the webbing's stable step
//! and once with the sphere at 0.1 ms steps and the belt taking its own substeps. The
//! subcycled run takes at least ten times fewer steps, reproduces the single-rate run's
//! deepest travel, peak tension and rebound, and conserves momentum exactly: the sphere and
//! the nodes change momentum by the impulse the anchors took (the averaged reactions are the
//! substeps' impulses, not an approximation of them).
use super::ball_belt_fixture::ball_and_belt;
use dag::geom::na::V3;
use dag::sim::IntegrationParameters;

#[derive(Debug)]
struct Outcome {
    steps: u64,
    dt_ms: f64,
    min_x: f64,
    peak_kn: f64,
    rebound: f64,
    momentum_residual: f64,
    impulse: f64,
}

fn run(subcycle: bool) -> Outcome {
    let (mut w, b) = ball_and_belt(25.0);
    let p = IntegrationParameters {
        end_time_ms: 40.0,
        gravity_mm_ms2: V3::zeros(),
        history_interval_ms: 0.1,
        subcycle_belts: subcycle,
        ..IntegrationParameters::default()
    };
    let p0 = w.momentum();
    let mut min_x = f64::INFINITY;
    let mut peak = 0.0f64;
    let summary = w
        .run(&p, |w| {
            min_x = min_x.min(w.bodies[b].com_mm.x);
            let t = w.belts[0].spans[0]
                .tension
                .iter()
                .copied()
                .fold(0.0, f64::max);
            peak = peak.max(t);
        })
        .unwrap();
    Outcome {
        steps: summary.steps,
        dt_ms: summary.dt_ms,
        min_x,
        peak_kn: peak,
        rebound: w.bodies[b].velocity.x,
        momentum_residual: (w.momentum() - p0 - w.external_impulse).norm(),
        impulse: w.external_impulse.norm(),
    }
}

#[test]
fn subcycled_belt_reproduces_the_single_rate_run_and_balances_momentum() {
    let single = run(false);
    let sub = run(true);
    for (name, o) in [("single-rate", &single), ("subcycled", &sub)] {
        eprintln!(
            "{name}: {} steps of {:.4} ms, deepest x {:.2} mm, peak {:.3} kN, rebound {:.4} mm/ms, \
             momentum residual {:.2e} of {:.1} N s",
            o.steps, o.dt_ms, o.min_x, o.peak_kn, o.rebound, o.momentum_residual, o.impulse
        );
    }
    assert!(
        sub.steps * 10 <= single.steps,
        "subcycled {} steps of {} ms against {} of {} ms",
        sub.steps,
        sub.dt_ms,
        single.steps,
        single.dt_ms
    );
    // the sphere is stopped and thrown back in both (the anchors took about 2 m v)
    assert!(single.impulse > 250.0, "impulse {} N s", single.impulse);
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    // travel past the belt line (from x = 100 mm to its deepest)
    let travel = |o: &Outcome| 100.0 - o.min_x;
    assert!(
        rel(travel(&sub), travel(&single)) < 0.02,
        "deepest travel {} against {} mm",
        travel(&sub),
        travel(&single)
    );
    assert!(
        rel(sub.peak_kn, single.peak_kn) < 0.03,
        "peak tension {} against {} kN",
        sub.peak_kn,
        single.peak_kn
    );
    assert!(
        rel(sub.rebound, single.rebound) < 0.03,
        "rebound {} against {} mm/ms",
        sub.rebound,
        single.rebound
    );
    for o in [&single, &sub] {
        assert!(
            o.momentum_residual < 1e-9 * o.impulse,
            "momentum residual {} of an impulse of {} N s",
            o.momentum_residual,
            o.impulse
        );
    }
}
