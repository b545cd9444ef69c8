//! `dag graph --dot|--mermaid` and `dag stages`.
use super::args::GraphArgs;
use super::output::emit;
use super::{CliError, exit};
use crate::engine::Graph;

fn id(i: usize) -> String {
    format!("n{i}")
}

pub fn graph(a: GraphArgs) -> Result<i32, CliError> {
    let g = Graph::load(&a.graph, &crate::stages::registry())?;
    let mut s = String::new();
    if a.mermaid {
        s.push_str("flowchart LR\n");
        for (i, n) in g.nodes.iter().enumerate() {
            s.push_str(&format!(
                "  {}[\"{}<br/><i>{}</i>\"]\n",
                id(i),
                n.path,
                n.stage.name()
            ));
        }
        for (i, n) in g.nodes.iter().enumerate() {
            for b in &n.inputs {
                for &(p, _) in &b.sources {
                    s.push_str(&format!("  {} -->|{}| {}\n", id(p), b.name, id(i)));
                }
            }
        }
    } else {
        s.push_str(&format!(
            "digraph \"{}\" {{\n  rankdir=LR;\n  node [shape=box, fontname=\"monospace\"];\n",
            g.name
        ));
        for (i, n) in g.nodes.iter().enumerate() {
            s.push_str(&format!(
                "  {} [label=\"{}\\n({})\"];\n",
                id(i),
                n.path.replace('"', "\\\""),
                n.stage.name()
            ));
        }
        for (i, n) in g.nodes.iter().enumerate() {
            for b in &n.inputs {
                for &(p, _) in &b.sources {
                    s.push_str(&format!(
                        "  {} -> {} [label=\"{}\"];\n",
                        id(p),
                        id(i),
                        b.name
                    ));
                }
            }
        }
        s.push_str("}\n");
    }
    emit(&s);
    super::skip_drop((g, s));
    Ok(exit::OK)
}

pub fn stages() -> Result<i32, CliError> {
    let r = crate::stages::registry();
    let mut s = String::new();
    for st in r.iter() {
        s.push_str(&format!(
            "{:<16} v{:<3} {}\n",
            st.name(),
            st.version(),
            st.describe()
        ));
    }
    emit(&s);
    Ok(exit::OK)
}
