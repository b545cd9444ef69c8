//! The CI flow's fixture refuses to re-execute what the seed pack should cover: when a node
//! the pack holds would run again (here a bench setting changed; a
//! stage version bump or a changed code default does the same), it fails, naming the node and
//! saying to run `scripts/refresh-seed-pack`, before anything runs.
use crate::common::{seeded_smoke, smoke_graph};

#[test]
fn stale_seed_pack_fails_saying_to_run_the_refresh_script() {
    let edited = smoke_graph(Some(("bench", "back_angle_deg = 21.0")));
    let err = std::panic::catch_unwind(|| seeded_smoke(&edited))
        .err()
        .expect("a stale pack must fail the fixture");
    let msg = err.downcast_ref::<String>().cloned().unwrap_or_default();
    assert!(
        msg.contains("is stale")
            && msg.contains("\"bench\"")
            && msg.contains("run scripts/refresh-seed-pack"),
        "{msg}"
    );
}
