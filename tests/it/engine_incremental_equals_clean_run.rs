//! Incremental = clean (property test, library API): on a random DAG of `fold` nodes, after
//! every random param edit applied to one long-lived store, every node's key and output
//! digest equal those of a clean run of the same graph into a fresh store; and the
//! incremental run executed only nodes downstream of the edited one.
use dag::engine::{Graph, Quiet, RunOptions, Store};
use proptest::prelude::*;
use std::path::Path;
use std::sync::atomic::AtomicBool;

#[derive(Debug, Clone)]
struct NodeSpec {
    /// Roots: a `text` node with this text. Others: `fold`.
    text: Option<u8>,
    pass: bool,
    salt: u8,
    /// Producers (earlier nodes), in binding order.
    inputs: Vec<usize>,
}

fn to_toml(nodes: &[NodeSpec]) -> String {
    let mut s = String::new();
    for (i, n) in nodes.iter().enumerate() {
        s.push_str(&format!("[[node]]\npath = \"n{i}\"\n"));
        match n.text {
            Some(t) => s.push_str(&format!(
                "stage = \"text\"\nparams = {{ text = \"t{t}\" }}\n"
            )),
            None => {
                let ins: Vec<String> = n.inputs.iter().map(|p| format!("\"n{p}\"")).collect();
                s.push_str(&format!(
                    "stage = \"fold\"\nparams = {{ mode = \"{}\", salt = {} }}\ninputs = {{ in = [{}] }}\n",
                    if n.pass { "pass" } else { "hash" },
                    n.salt,
                    ins.join(", ")
                ));
            }
        }
        s.push('\n');
    }
    s
}

/// Runs `src` on `store`; returns (graph, executed paths).
fn run(src: &str, store: &mut Store) -> (Graph, Vec<String>) {
    let reg = dag::engine::builtin::registry();
    let graph = Graph::parse(Path::new("prop.toml"), src, &reg).expect("generated graph parses");
    let opts = RunOptions {
        jobs: 2,
        force: Vec::new(),
    };
    let report = dag::engine::run(&graph, store, &opts, &AtomicBool::new(false), &Quiet);
    assert!(
        report.record.failed.is_empty(),
        "{:?}",
        report.record.failed
    );
    let executed = report.executed_paths(&graph);
    (graph, executed)
}

/// (key, output digest) of every node, by path order.
fn results(graph: &Graph, store: &Store) -> Vec<(String, String, String)> {
    graph
        .nodes
        .iter()
        .map(|n| {
            let key = store
                .actions
                .key_for_path(&n.path)
                .expect("node has a record");
            let e = store.actions.get(&key).expect("live entry");
            (n.path.clone(), key.hex(), e.outputs[0].digest.hex())
        })
        .collect()
}

fn graph_strategy() -> impl Strategy<Value = Vec<NodeSpec>> {
    (1usize..=2, 2usize..=8).prop_flat_map(|(roots, rest)| {
        let n = roots + rest;
        prop::collection::vec((0u8..4, any::<bool>(), 0u8..3, any::<u16>()), n).prop_map(
            move |raw| {
                raw.into_iter()
                    .enumerate()
                    .map(|(i, (t, pass, salt, mask))| {
                        if i < roots {
                            return NodeSpec {
                                text: Some(t),
                                pass,
                                salt,
                                inputs: Vec::new(),
                            };
                        }
                        let mut inputs: Vec<usize> =
                            (0..i).filter(|&p| mask & (1 << p) != 0).collect();
                        if inputs.is_empty() {
                            inputs.push(i - 1);
                        }
                        if mask & 0x8000 != 0 {
                            inputs.reverse(); // binding order matters to `pass`
                        }
                        NodeSpec {
                            text: None,
                            pass,
                            salt,
                            inputs,
                        }
                    })
                    .collect()
            },
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 16, ..ProptestConfig::default() })]

    #[test]
    fn incremental_equals_clean_run(
        nodes in graph_strategy(),
        edits in prop::collection::vec((any::<usize>(), any::<bool>(), 0u8..4), 1..=5),
    ) {
        let mut nodes = nodes;
        let dir = tempfile::TempDir::new().unwrap();
        let mut store = Store::open_writer(dir.path(), false, false).unwrap();
        run(&to_toml(&nodes), &mut store);
        for (who, kind, v) in edits {
            let i = who % nodes.len();
            let n = &mut nodes[i];
            match n.text {
                Some(_) => n.text = Some(v),
                None if kind => n.salt = v,
                None => n.pass = !n.pass,
            }
            let src = to_toml(&nodes);
            let (graph, executed) = run(&src, &mut store);
            let fresh = tempfile::TempDir::new().unwrap();
            let mut clean = Store::open_writer(fresh.path(), false, false).unwrap();
            // (Two nodes doing identical work share one entry, so a clean run may execute
            // fewer nodes than it has.)
            let (cgraph, _) = run(&src, &mut clean);
            prop_assert_eq!(results(&graph, &store), results(&cgraph, &clean), "graph:\n{}", src);
            let edited = graph.node(&format!("n{i}")).unwrap();
            let down: Vec<String> = graph
                .downstream(&[edited])
                .into_iter()
                .map(|d| graph.nodes[d].path.clone())
                .collect();
            for p in &executed {
                prop_assert!(down.contains(p), "{} ran but is not downstream of n{}", p, i);
            }
        }
    }
}
