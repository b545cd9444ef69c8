//! Sample `n` designs (seed from the second argument, default the pilot's 2024), build,
//! position, settle and route each one for both lap-anchor positions on the embedded
//! solver, and print one row per variant: guides passed, fit measures, flags and time.
//! `ROUTE` takes TOML overrides of the routing settings; `ONLY=i` routes design `i` only.
//!
//! `cargo run --release --example route_probe -- 30 2024`
mod common;

use dag::scene::{RouteSettings, route};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(30);
    let seed: u64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(2024);
    let only: Option<usize> = std::env::var("ONLY").ok().and_then(|v| v.parse().ok());
    let rs: RouteSettings = toml::from_str(&std::env::var("ROUTE").unwrap_or_default()).unwrap();
    println!(
        "design type lap shoulder anchor | guides | asis thighs sternum neck angle | pre_N payout ke_mJ steps ms flags"
    );
    let (bench, model, prepared) = common::prepare(n, seed, only);
    for p in prepared {
        let p = match p {
            Ok(p) => p,
            Err(e) => {
                println!("failed: {e}");
                continue;
            }
        };
        let (i, d, b, s) = (p.index, p.design, p.booster, p.settled);
        for (name, anchors) in [
            ("forward", &bench.lap_anchors_forward),
            ("aft", &bench.lap_anchors_aft),
        ] {
            let t = std::time::Instant::now();
            match route(&model, &s, &b, &bench, anchors, &rs) {
                Ok(r) if only.is_some() => {
                    let svg = dag::export::route::route_svg(
                        &model,
                        &s,
                        &b,
                        &r,
                        &format!("design {i} {name}"),
                    );
                    std::fs::write(format!("/tmp/route-{i}-{name}.svg"), svg).unwrap();
                    let svg = dag::export::route::route_frames_svg(
                        &model,
                        &s,
                        &r,
                        &format!("design {i} {name}"),
                    );
                    std::fs::write(format!("/tmp/route-{i}-{name}-frames.svg"), svg).unwrap();
                    println!(
                        "{i} {name}: {:?} {:?} {:?} payout {:.0} flags {:?}",
                        r.sliprings,
                        r.fit,
                        r.points
                            .iter()
                            .map(|p| (p.name.clone(), p.wrap_deg.round()))
                            .collect::<Vec<_>>(),
                        r.retractor_payout_mm,
                        r.flags
                    );
                    for l in &s.landmarks {
                        let x = l.position_mm;
                        println!("  landmark {:?}: {:.0} {:.0} {:.0}", l.id, x[0], x[1], x[2]);
                    }
                    for pt in &r.points {
                        let x = pt.position_mm;
                        println!("  point {}: {:.0} {:.0} {:.0}", pt.name, x[0], x[1], x[2]);
                    }
                    for sp in &r.spans {
                        println!(
                            "  {} -> {}: {:.0} mm, T {:.1} N (max {:.1})",
                            sp.from,
                            sp.to,
                            sp.webbing_mm,
                            sp.tension_kn * 1e3,
                            sp.max_tension_kn * 1e3
                        );
                    }
                }
                Ok(r) => println!(
                    "{i:4} {:?} {:?} {:?} {name:7} | {} | {:6.1} {} {:6.1} {:6.1} {:5.1} | {:5.1} {:6.1} {:7.3} {} {:.1} {:?}",
                    d.booster.booster_type,
                    d.booster.lap_guide_type,
                    d.booster.shoulder_guide_type,
                    r.sliprings.join(","),
                    r.fit.lap_belt_to_asis_mm,
                    r.fit.lap_belt_on_thighs,
                    r.fit.shoulder_belt_midsternum_mm,
                    r.fit.shoulder_belt_to_neck_mm,
                    r.fit.lap_belt_angle_deg,
                    r.pretension_kn * 1e3,
                    r.retractor_payout_mm,
                    r.residual_ke_mj,
                    r.steps,
                    t.elapsed().as_secs_f64() * 1e3,
                    r.flags.iter().map(|f| f.name()).collect::<Vec<_>>(),
                ),
                Err(e) => println!("{i:4} {name} route failed: {e}"),
            }
        }
    }
}
