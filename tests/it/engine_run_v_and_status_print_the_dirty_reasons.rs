//! The human-readable `dag status` and `dag run -v` print each dirty node with its rendered
//! reasons (old and new values), joined in one place; `-j` beyond the cap is capped with a
//! message.
use crate::common::Env;

const GRAPH: &str = r#"
[[node]]
path = "a"
stage = "text"
params = { text = "one" }

[[node]]
path = "b"
stage = "fold"
inputs = { in = "a" }
params = { salt = 1 }
"#;

fn text(env: &Env, args: &[&str]) -> (String, String) {
    let out = env.dag(args).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (
        String::from_utf8_lossy(&out.stdout).to_string(),
        String::from_utf8_lossy(&out.stderr).to_string(),
    )
}

#[test]
fn run_v_and_status_print_the_dirty_reasons() {
    let env = Env::new(GRAPH);
    let g = env.graph.to_str().unwrap().to_string();
    let (st, _) = text(&env, &["status", &g]);
    assert!(st.contains("dirty    a: new node"), "{st}");
    env.run_ok();
    env.write(
        &GRAPH
            .replace("salt = 1", "salt = 2")
            .replace("\"one\"", "\"two\""),
    );
    let (st, _) = text(&env, &["status", &g]);
    assert!(
        st.contains("dirty    a: param text changed \"one\" -> \"two\""),
        "{st}"
    );
    let (out, _) = text(&env, &["run", &g, "-v", "-q"]);
    // b has two reasons, rendered on one line joined by "; ".
    let line = out
        .lines()
        .find(|l| l.starts_with("run   b: "))
        .unwrap_or_else(|| panic!("no run line for b in:\n{out}"));
    assert!(line.contains("param salt changed 1 -> 2"), "{line}");
    assert!(line.contains("; input in changed "), "{line}");
    assert!(line.contains("(from a)"), "{line}");
}

#[test]
fn jobs_beyond_the_cap_are_capped_with_a_message() {
    let env = Env::new(GRAPH);
    let g = env.graph.to_str().unwrap().to_string();
    let (_, err) = text(&env, &["run", &g, "-j", "100000", "-q"]);
    assert!(err.contains("--jobs 100000 is capped to 256"), "{err}");
}
