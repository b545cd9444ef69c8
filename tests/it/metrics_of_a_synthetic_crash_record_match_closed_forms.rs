//! The metrics of a synthetic crash record with known answers: excursions past the
//! references, HIC36 of a constant-acceleration plateau (`T a^2.5`, over the limit), the 3 ms clip of a
//! triangle (`P (1 - 3/D)`), the bench's deceleration added back (a body flying free reads
//! 0 g), the submarining time, belt peaks and pass/fail; a non-finite value is flagged.
use dag::crash::G_MM_PER_MS2;
use dag::metrics::{MetricsSettings, metrics};
use dag::scene::{Channel, Crashed};

const DT: f64 = 0.1;
const N: usize = 1201;

fn t(i: usize) -> f64 {
    i as f64 * DT
}

fn channel(name: &str, f: impl Fn(f64) -> f64) -> Channel {
    Channel {
        name: name.into(),
        unit: String::new(),
        values: (0..N).map(|i| f(t(i)) as f32).collect(),
    }
}

/// Velocity (mm/ms) of a body whose acceleration is `a_g` g on [t0, t1], from rest.
fn ramp(a_g: f64, t0: f64, t1: f64) -> impl Fn(f64) -> f64 {
    move |t| a_g * G_MM_PER_MS2 * (t.clamp(t0, t1) - t0)
}

fn record(sled_g: f64) -> Crashed {
    let zero = |_: f64| 0.0;
    let head_v = ramp(-100.0, 50.0, 62.0);
    // chest: triangle 0 -> 50 g -> 0 over 40..60 ms, as a velocity (integral)
    let chest_v = |t: f64| {
        let a = |s: f64| 50.0 * (1.0 - ((s - 50.0) / 10.0).abs()).max(0.0);
        let steps = 2000;
        let h = t.clamp(0.0, 120.0) / steps as f64;
        -(0..steps).map(|k| a((k as f64 + 0.5) * h) * h).sum::<f64>() * G_MM_PER_MS2
    };
    // the sled's deceleration seen as a relative acceleration of every body (-X)
    let sled = move |v: &dyn Fn(f64) -> f64, t: f64| v(t) - sled_g * G_MM_PER_MS2 * t;
    let channels = vec![
        channel("head_front_x", |t| 40.0 - 5.0 * t.min(100.0)),
        channel("knee_l_x", |t| -300.0 - 6.0 * t.min(90.0)),
        channel("knee_r_x", |t| -310.0 - 6.0 * t.min(90.0)),
        channel("hpoint_x", |t| -40.0 - 2.0 * t.min(80.0)),
        channel("head_vx", |t| sled(&head_v, t)),
        channel("head_vy", zero),
        channel("head_vz", zero),
        channel("chest_vx", |t| sled(&chest_v, t)),
        channel("chest_vy", zero),
        channel("chest_vz", zero),
        channel("pelvis_vx", zero),
        channel("pelvis_vy", zero),
        channel("pelvis_vz", zero),
        channel("chest_deflection_mm", |t| 30.0 * (t / 60.0).min(1.0)),
        channel("lap_asis_l_mm", |t| if t >= 70.0 { 40.0 } else { -10.0 }),
        channel("lap_asis_r_mm", |_| -10.0),
        channel("booster_x", |t| 20.0 - 0.5 * t.min(60.0)),
        channel("booster_z", |_| 80.0),
        channel("torso_angle_deg", |t| -20.0 + 0.5 * t.min(80.0)),
        channel("sled_g", move |_| sled_g),
        channel("belt_kn:lap-anchor-SR3", |t| 4.0 * (t / 60.0).min(1.0)),
        channel("belt_kn:SR3-d-ring", |t| 3.0 * (t / 60.0).min(1.0)),
    ];
    Crashed {
        lap_anchor: "aft".into(),
        time_ms: (0..N).map(t).collect(),
        channels,
        frames: Vec::new(),
        spans: vec!["lap-anchor-SR3".into(), "SR3-d-ring".into()],
        lap_spans: vec![0],
        shoulder_spans: vec![1],
        head_front_x0_mm: 40.0,
        flags: Vec::new(),
        tighten_takeup_mm: 40.0,
        tighten_residual_mm: 0.1,
        retractor_payout_mm: 0.0,
        retractor_locked: true,
        added_belt_mass_kg: 0.0,
        final_kinetic_j: 0.0,
        external_work_j: 0.0,
        dt_ms: 0.01,
        steps: 12000,
        dt_limited_by: String::new(),
    }
}

#[test]
fn synthetic_record_gives_the_closed_form_metrics() {
    let s = MetricsSettings::default();
    for sled_g in [0.0, 20.0] {
        let m = metrics(&record(sled_g), 0.0, 0.0, &s).unwrap();
        // head front from 40 to 40 - 500 = -460: 460 mm past the SRP at x = 0
        assert!((m.head_excursion_mm - 460.0).abs() < 1e-3, "{m:?}");
        assert!((m.knee_excursion_mm - 850.0).abs() < 1e-3, "{m:?}");
        assert!((m.pelvis_excursion_mm - 160.0).abs() < 1e-3, "{m:?}");
        // 100 g for 12 ms: HIC = 0.012 * 100^2.5 = 1200, CFC 1000 rounds the corners a little
        let hic = 0.012 * 100f64.powf(2.5);
        assert!(
            (m.hic36 - hic).abs() / hic < 0.03,
            "hic {} vs {hic}",
            m.hic36
        );
        // triangle 50 g over 20 ms: clip = 50 (1 - 3/20) = 42.5 g (CFC 180 smooths the peak)
        assert!((m.chest_3ms_g - 42.5).abs() < 1.5, "clip {}", m.chest_3ms_g);
        assert!((m.chest_deflection_mm - 30.0).abs() < 0.5, "{m:?}");
        assert!(m.submarined && (m.submarine_time_ms.unwrap() - 70.0).abs() < 1e-6);
        assert!(
            (m.lap_belt_peak_kn - 4.0).abs() < 0.05 && (m.shoulder_belt_peak_kn - 3.0).abs() < 0.05
        );
        assert!((m.torso_angle_change_deg - 40.0).abs() < 1e-3);
        assert!((m.booster_travel_mm - 30.0).abs() < 1e-3);
        assert_eq!(m.exceeded, vec!["hic36".to_string()], "{m:?}");
        assert!(!m.fmvss213_pass && m.flags.is_empty(), "{m:?}");
    }
}

#[test]
fn a_metric_outside_its_physical_bounds_is_flagged() {
    let mut c = record(0.0);
    for ch in &mut c.channels {
        if ch.name == "belt_kn:SR3-d-ring" {
            ch.values[600] = f32::INFINITY;
        }
    }
    let m = metrics(&c, 0.0, 0.0, &MetricsSettings::default()).unwrap();
    assert!(
        m.flags
            .iter()
            .any(|f| f == "metric-out-of-bounds:shoulder_belt_peak_kn"),
        "{m:?}"
    );
}
