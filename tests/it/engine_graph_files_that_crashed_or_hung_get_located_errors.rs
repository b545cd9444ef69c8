//! Graph files that used to panic, abort, hang or silently drop nodes are refused before
//! anything runs (exit 2) with a located error naming the file, the line and, where it
//! applies, the node and the param. One test per case (issue 8 items 4 and 8).
use crate::common::Env;
use std::time::Duration;

/// `dag status` on raw bytes: asserts exit 2 within 20 s and no store; returns stderr.
fn refused_bytes(src: &[u8]) -> String {
    let env = Env::new("");
    std::fs::write(&env.graph, src).unwrap();
    let out = env
        .dag(&["status", "graph.toml"])
        .timeout(Duration::from_secs(20))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(!env.store.exists(), "a refused graph touched the store");
    stderr.trim_end().to_string()
}

fn refused(src: &str) -> String {
    refused_bytes(src.as_bytes())
}

#[test]
fn range_up_to_i64_max_is_refused_not_a_capacity_overflow() {
    let e = refused(
        "[[node]]\npath = \"n{d}\"\nstage = \"text\"\nfor = { d = { range = [0, 9223372036854775807] } }\n",
    );
    assert_eq!(
        e,
        "dag: error: graph.toml:1: node n{d}: for.d: range [0, 9223372036854775807] has \
         9223372036854775807 values, more than [graph] max_nodes = 2000000"
    );
}

#[test]
fn ten_million_range_is_refused_before_allocating() {
    let e = refused(
        "[vars]\nd = { range = [0, 10000000] }\n[[node]]\npath = \"n{d}\"\nstage = \"text\"\nfor = [\"d\"]\n",
    );
    assert_eq!(
        e,
        "dag: error: graph.toml:2: var d: range [0, 10000000] has 10000000 values, more than \
         [graph] max_nodes = 2000000"
    );
    // The cap is configurable, both ways.
    let e = refused(
        "[graph]\nmax_nodes = 3\n[[node]]\npath = \"n{d}\"\nstage = \"text\"\nfor = { d = [1, 2] }\n\n[[node]]\npath = \"m{d}\"\nstage = \"text\"\nfor = { d = [1, 2] }\n",
    );
    assert_eq!(
        e,
        "dag: error: graph.toml:8: node m{d}: the graph expands to more than [graph] max_nodes \
         = 3 nodes (this declaration: 2 = d: 2)"
    );
    let env = Env::new(
        "[graph]\nmax_nodes = 4\n[[node]]\npath = \"n{d}\"\nstage = \"text\"\nfor = { d = [1, 2] }\nparams = { text = \"n{d}\" }\n\n[[node]]\npath = \"m{d}\"\nstage = \"text\"\nfor = { d = [1, 2] }\nparams = { text = \"m{d}\" }\n",
    );
    assert_eq!(env.run_ok().len(), 4);
}

#[test]
fn huge_placeholder_width_is_refused_not_a_format_panic() {
    let e = refused("[[node]]\npath = \"n{d:1000000000}\"\nstage = \"text\"\nfor = { d = [1] }\n");
    assert_eq!(
        e,
        "dag: error: graph.toml:1: node n{d:1000000000}: width 1000000000 in `{d:1000000000}` \
         of `n{d:1000000000}` is too large (at most 255)"
    );
}

#[test]
fn cross_product_whose_count_wraps_is_refused_not_empty() {
    // 65536^4 = 2^64: the unchecked product wrapped to 0 in release builds and the
    // declaration made no nodes at all.
    let e = refused(
        "[vars]\na = { range = [0, 65536] }\nb = { range = [0, 65536] }\nc = { range = [0, 65536] }\ne = { range = [0, 65536] }\n\n[[node]]\npath = \"t\"\nstage = \"text\"\n\n[[node]]\npath = \"n{a}-{b}-{c}-{e}\"\nstage = \"text\"\nfor = [\"a\", \"b\", \"c\", \"e\"]\n",
    );
    assert_eq!(
        e,
        "dag: error: graph.toml:11: node n{a}-{b}-{c}-{e}: the cross product of its `for` lists \
         (a: 65536 x b: 65536 x c: 65536 x e: 65536) overflows a node count"
    );
}

#[test]
fn tiny_booster_mesh_edge_is_refused_before_allocating() {
    let e = refused(
        "[[node]]\npath = \"b\"\nstage = \"booster\"\nparams = { target_edge_mm = 0.001,\n  min_edge_mm = 0.001 }\n",
    );
    assert!(
        e.starts_with(
            "dag: error: graph.toml:4: node b: param target_edge_mm: 0.001 is refused: the \
             largest booster would mesh into about 7.446e16 elements, more than \
             max_mesh_elements = 2000000"
        ),
        "{e}"
    );
    // The cap is a booster setting: a lower one refuses the default edge too.
    let e = refused(
        "[[node]]\npath = \"b\"\nstage = \"booster\"\nparams = { max_mesh_elements = 1000 }\n",
    );
    assert!(
        e.contains("graph.toml:1: node b: param target_edge_mm: 10 is refused"),
        "{e}"
    );
}

#[test]
fn exponential_glob_matches_in_linear_time() {
    // `**a` x 14 + `**b` against a 40-character path that does not match: the backtracking
    // matcher tried ~C(40, 14) splits (hours); the automaton reads the path once.
    let long = "a".repeat(40);
    let pattern = format!("{}**b", "**a".repeat(14));
    let env = Env::new(&format!(
        "[[node]]\npath = \"{long}\"\nstage = \"text\"\n\n[[node]]\npath = \"{long}b\"\nstage = \"text\"\n\n[[override]]\nmatch = \"{pattern}\"\nparams = {{ text = \"x\" }}\n"
    ));
    let out = env
        .dag(&["status", "graph.toml", "--json"])
        .timeout(Duration::from_secs(20))
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = env
        .dag(&["run", "graph.toml", "-q", "--force", &pattern])
        .timeout(Duration::from_secs(20))
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn infinite_or_nan_float_setting_is_refused_naming_the_param() {
    let e =
        refused("[[node]]\npath = \"b\"\nstage = \"bench\"\nparams = { element_size_mm = inf }\n");
    assert_eq!(
        e,
        "dag: error: graph.toml:4: node b: param element_size_mm: must be a finite number, got inf"
    );
    // Nested, in a list, from an override: the dotted leaf and the override's line.
    let e = refused(
        "[[node]]\npath = \"b\"\nstage = \"bench\"\n\n[[override]]\nmatch = \"b\"\nparams = { foam = { loading_curve = [[0.0, 0.0], [0.5, nan]] } }\n",
    );
    assert_eq!(
        e,
        "dag: error: graph.toml:7: node b: param foam.loading_curve: must be a finite number, got NaN"
    );
    let e = refused(
        "[[node]]\npath = \"b\"\nstage = \"booster\"\nparams = { density_kg_mm3 = -inf }\n",
    );
    assert!(
        e.contains("node b: param density_kg_mm3: must be a finite number, got -inf"),
        "{e}"
    );
}

#[test]
fn empty_and_whitespace_only_graph_files_are_refused() {
    for src in [
        "",
        "  \n\n\t \n",
        "# only a comment\n",
        "[graph]\nname = \"x\"\n",
    ] {
        assert_eq!(
            refused(src),
            "dag: error: graph.toml:1: the graph declares no nodes (add a [[node]] table with \
             a path and a stage)",
            "{src:?}"
        );
    }
}

#[test]
fn empty_nul_and_escaping_node_paths_are_refused() {
    let cases = [
        ("", "node path \"\" is empty"),
        ("a\\u0000b", "node path \"a\\0b\" contains a NUL character"),
        (
            "..",
            "node path \"..\" has a `.` or `..` component (an export would leave its directory)",
        ),
        (
            "a/../b",
            "node path \"a/../b\" has a `.` or `..` component (an export would leave its directory)",
        ),
        (
            "./a",
            "node path \"./a\" has a `.` or `..` component (an export would leave its directory)",
        ),
        (
            "/x",
            "node path \"/x\" is absolute (node paths are relative, such as `design-0007/booster`)",
        ),
        (
            "a//b",
            "node path \"a//b\" has an empty component (`//` or a trailing `/`)",
        ),
    ];
    for (path, why) in cases {
        let e = refused(&format!(
            "[[node]]\npath = \"t\"\nstage = \"text\"\n\n[[node]]\npath = \"{path}\"\nstage = \"text\"\n"
        ));
        assert_eq!(e, format!("dag: error: graph.toml:5: {why}"), "{path:?}");
    }
    // A template that expands to `..` is caught per instance too.
    let e = refused("[[node]]\npath = \"{d}\"\nstage = \"text\"\nfor = { d = [\"ok\", \"..\"] }\n");
    assert!(
        e.contains("graph.toml:1: node path \"..\" has a `.` or `..`"),
        "{e}"
    );
}

#[test]
fn seed_error_names_the_parameter_not_its_value() {
    let e = refused(
        "[[node]]\npath = \"occ\"\nstage = \"occupant\"\n\n[[node]]\npath = \"s\"\nstage = \"seed\"\nparams = { extension = 0,\n  recline = -1 }\ninputs = { occupant = \"occ\" }\n",
    );
    assert_eq!(
        e,
        "dag: error: graph.toml:9: node s: param recline: invalid value: integer `-1`, expected u32"
    );
    // A nested wrong type names the dotted leaf, at its line.
    let e = refused(
        "[[node]]\npath = \"b\"\nstage = \"bench\"\nparams = { foam = { density_kg_mm3 = \"x\" } }\n",
    );
    assert_eq!(
        e,
        "dag: error: graph.toml:4: node b: param foam.density_kg_mm3: invalid type: string \"x\", expected f64"
    );
}

#[test]
fn non_utf8_graph_file_gets_a_line_number() {
    let e =
        refused_bytes(b"[[node]]\npath = \"a\"\nstage = \"text\"\nparams = { text = \"\xff\" }\n");
    assert_eq!(
        e,
        "dag: error: graph.toml:4: not UTF-8 text (invalid byte at offset 54); graph files are UTF-8 TOML"
    );
}
