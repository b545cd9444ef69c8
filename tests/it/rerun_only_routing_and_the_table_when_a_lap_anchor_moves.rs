//! Moving one variant's lap anchor reruns exactly that variant's routing in every design and
//! the study table: never settling, positioning, the booster or the seeds (the two anchor
//! variants share one settled state).
use crate::common;
use crate::pipeline;
use common::{Env, executed, set};
use pipeline::study_graph;

fn routes(forward_params: &str) -> String {
    format!(
        r#"
[[node]]
path = "design-{{d:04}}/route-forward"
stage = "route"
for = ["d"]
params = {{ lap_anchor = "forward", routing_ms = 10.0{forward_params} }}
inputs = {{ settled = "design-{{d:04}}/settle", booster = "design-{{d:04}}/booster", bench = "bench", occupant = "occupant" }}

[[node]]
path = "design-{{d:04}}/route-aft"
stage = "route"
for = ["d"]
params = {{ lap_anchor = "aft", routing_ms = 10.0 }}
inputs = {{ settled = "design-{{d:04}}/settle", booster = "design-{{d:04}}/booster", bench = "bench", occupant = "occupant" }}

[[node]]
path = "study-table"
stage = "study-table"
inputs = {{ designs = "design-*/design:design", boosters = "design-*/booster", positions = "design-*/position", settles = "design-*/settle", routes_forward = "design-*/route-forward", routes_aft = "design-*/route-aft" }}
"#
    )
}

#[test]
fn lap_anchor_move_reruns_the_forward_routes_and_the_table_only() {
    let env = Env::new(&study_graph(2, "[2]", &routes("")));
    let first = env.run_ok();
    assert!(first.contains("design-0001/route-aft"), "{first:?}");
    env.write(&study_graph(
        2,
        "[2]",
        &routes(
            ", lap_anchors_mm = { outboard_mm = [-60.0, -250.0, -90.0], inboard_mm = [-60.0, 250.0, -90.0] }",
        ),
    ));
    let (code, v) = env.run_json(&["-v"]);
    assert_eq!(code, 0, "{v}");
    assert_eq!(
        executed(&v),
        set(&[
            "design-0000/route-forward",
            "design-0001/route-forward",
            "study-table"
        ])
    );
}
