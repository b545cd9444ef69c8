//! The element count the booster checks before meshing (so an absurd `target_edge_mm` is
//! refused instead of allocating hundreds of GB) is exact: for each of 60 demonstration
//! boosters a cap equal to the built mesh's solid count passes and one less is refused, and
//! every count lies below the load-time bound for the largest Table II booster.
use dag::booster::body::check_element_count;
use dag::booster::{
    BenchSettings, BoosterError, BoosterSettings, build_bench, build_meshed, build_profile,
};
use dag::testkit::demo_specs;

#[test]
fn mesh_element_count_is_exact_and_bounded() {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let s = BoosterSettings::default();
    let bound = s.mesh_elements_bound();
    let mut checked = 0;
    for spec in demo_specs(7, 60) {
        let Ok(b) = build_meshed(&spec, &bench, &s) else {
            continue; // a fit-check rejection: nothing meshed
        };
        let n = b.mesh.solids.len() as u64;
        assert!((n as f64) <= bound, "{n} solids above the bound {bound}");
        let profile = build_profile(&spec, &bench, &s);
        let at = BoosterSettings {
            max_mesh_elements: n,
            ..s.clone()
        };
        check_element_count(&profile, &at).expect("a cap equal to the mesh passes");
        let below = BoosterSettings {
            max_mesh_elements: n - 1,
            ..s.clone()
        };
        match check_element_count(&profile, &below) {
            Err(BoosterError::Settings(e)) => assert_eq!(e.field, "max_mesh_elements"),
            other => panic!("a cap one below the mesh ({n}) was not refused: {other:?}"),
        }
        checked += 1;
    }
    assert!(checked >= 40, "only {checked} of 60 demo boosters built");
}
