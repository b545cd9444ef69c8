//! The store keeps a booster without its hexahedral mesh (a few KB, not 2-3 MB); `dag export
//! design-NNNN/booster` regenerates the mesh from what the node's key holds (spec, bench,
//! settings) and writes exactly the files a fresh generation from the spec writes, and a
//! regeneration that does not give the stored booster back is refused.
use crate::common::Env;
use dag::booster::export::{booster_deck, booster_vtk, profile_svg};
use dag::booster::{Bench, Booster, BoosterSettings, build_meshed};
use dag::engine::store::Store;
use dag::stages::booster::regenerate;
use dag::stages::typed::Artifact;
use dag::stages::verdict::Verdict;

const GRAPH: &str = r#"
[vars]
d = { range = [0, 2] }

[[node]]
path = "sample"
stage = "sample"
params = { n = [2], sampler = { seed = 11, iterations = 2000 } }
inputs = { seat = "bench-seat" }

[[node]]
path = "bench"
stage = "bench"

[[node]]
path = "bench-seat"
stage = "bench-seat"
inputs = { bench = "bench" }

[[node]]
path = "design-{d:04}/design"
stage = "design"
for = ["d"]
inputs = { sample = "sample:d{d:04}" }

[[node]]
path = "design-{d:04}/booster"
stage = "booster"
for = ["d"]
inputs = { spec = "design-{d:04}/design:spec", bench = "bench" }
"#;

/// The stored bytes of a node's first output.
fn stored(store: &Store, node: &str) -> Vec<u8> {
    let rec = store.actions.record_for_path(node).expect("a record");
    let e = store.actions.get(&rec.key).expect("a live entry");
    store.read_output(&e.outputs[0]).unwrap()
}

#[test]
fn export_writes_what_a_fresh_generation_from_the_spec_writes() {
    let env = Env::new(GRAPH);
    env.run_ok();
    let out = env.dir.path().join("out");
    for d in ["design-0000", "design-0001"] {
        let node = format!("{d}/booster");
        env.dag(&["export", &node, "--to", out.to_str().unwrap()])
            .assert()
            .success();
    }
    let store = Store::open_reader(&env.store).unwrap();
    let bench = Bench::decode(&stored(&store, "bench")).unwrap();
    for d in ["design-0000", "design-0001"] {
        let node = format!("{d}/booster");
        let bytes = stored(&store, &node);
        assert!(
            bytes.len() < 100_000,
            "{node}: the stored booster is {} bytes: the mesh is in it",
            bytes.len()
        );
        let Verdict::Ok(b) = Verdict::<Booster>::decode(&bytes).unwrap() else {
            panic!("{node} was rejected");
        };
        let fresh = build_meshed(&b.spec, &bench, &BoosterSettings::default()).unwrap();
        assert_eq!(
            fresh.booster, b,
            "{node}: a fresh build is the stored booster"
        );
        assert_eq!(fresh.mesh.solids.len() as u32, b.mesh_counts.solids);
        assert!(fresh.mesh.solids.len() > 1000, "a real mesh");
        let stem = format!("{d}_booster");
        let expect = [
            (
                "k",
                booster_deck(&fresh, &bench, &format!("dag {node}")).unwrap(),
            ),
            ("vtk", booster_vtk(&fresh, Some(&bench)).unwrap()),
            ("svg", profile_svg(&fresh.booster, &bench)),
        ];
        for (ext, text) in expect {
            let file = out.join(format!("{stem}.{ext}"));
            let written = std::fs::read_to_string(&file)
                .unwrap_or_else(|e| panic!("{}: {e}", file.display()));
            assert!(
                written == text,
                "{}: differs from a fresh generation ({} vs {} bytes)",
                file.display(),
                written.len(),
                text.len()
            );
        }
    }
}

#[test]
fn a_regeneration_that_differs_from_the_stored_booster_is_refused() {
    let env = Env::new(GRAPH);
    env.run_ok();
    let store = Store::open_reader(&env.store).unwrap();
    let bench = Bench::decode(&stored(&store, "bench")).unwrap();
    let node = "design-0000/booster";
    let bytes = stored(&store, node);
    let Verdict::Ok(b) = Verdict::<Booster>::decode(&bytes).unwrap() else {
        panic!("{node} was rejected");
    };
    let s = BoosterSettings::default();
    let same = regenerate(node, &b, &bench, &s, &bytes).unwrap();
    assert_eq!(same.booster, b);
    // Other settings than the run's (as a changed mesher would) give another booster.
    let other = BoosterSettings {
        target_edge_mm: s.target_edge_mm * 1.25,
        ..s
    };
    let err = regenerate(node, &b, &bench, &other, &bytes).unwrap_err();
    assert!(
        err.to_string().contains("differs from the stored one"),
        "{err}"
    );
    assert!(err.to_string().contains(node), "{err}");
}
