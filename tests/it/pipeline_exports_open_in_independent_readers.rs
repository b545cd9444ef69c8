//! After a small study runs, `dag export` of the bench, every built booster and every
//! placement writes files that independent readers accept: keyword decks parsed by `dynars`
//! with references resolved and no duplicate ids (the placement deck with its included seed
//! model), legacy VTK with consistent counts, well-formed SVG; and the design table as CSV.
use crate::common;
use crate::pipeline;
use crate::readers;
use common::Env;
use dynars::deck::parse_deck;
use pipeline::study_graph;
use std::path::{Path, PathBuf};

fn export(env: &Env, node: &str, to: &Path) -> Vec<PathBuf> {
    let out = env
        .dag(&["export", node, "--to", to.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "export {node}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(PathBuf::from)
        .collect()
}

fn deck_errors(path: &Path) -> Vec<String> {
    let deck = parse_deck(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    readers::deck::errors(&deck)
}

fn check_file(p: &Path) {
    let text = std::fs::read_to_string(p).unwrap();
    match p.extension().and_then(|e| e.to_str()) {
        Some("k") => {
            let errors = deck_errors(p);
            assert!(errors.is_empty(), "{}:\n{}", p.display(), errors.join("\n"));
        }
        Some("vtk") => {
            let r = readers::vtk::read(&text);
            assert!(
                !r.points.is_empty() && r.cells.len() == r.types.len(),
                "{}",
                p.display()
            );
        }
        Some("svg") => {
            readers::svg::check_xml(&text);
        }
        Some("csv") => {
            let rows: Vec<&str> = text.lines().collect();
            assert_eq!(rows.len(), 1 + 3, "header + 3 designs");
            let cols = rows[0].split(',').count();
            assert!(rows.iter().all(|r| r.split(',').count() == cols));
        }
        other => panic!("unexpected export {other:?}"),
    }
}

#[test]
fn exports_of_a_study_are_accepted() {
    let env = Env::new(&study_graph(3, "[3]", ""));
    env.run_ok();
    let to = env.dir.path().join("out");
    let mut files = export(&env, "bench", &to);
    files.extend(export(&env, "sample", &to));
    let mut placed = 0;
    for d in 0..3 {
        let booster = format!("design-{d:04}/booster");
        let shown = env.dag(&["show", &booster]).output().unwrap();
        let v: serde_json::Value = serde_json::from_slice(&shown.stdout).unwrap();
        if v["booster"].get("rejected").is_some() {
            // A rejected design has nothing to export, and says so.
            let out = env
                .dag(&["export", &booster, "--to", to.to_str().unwrap()])
                .output()
                .unwrap();
            assert_eq!(out.status.code(), Some(2));
            assert!(String::from_utf8_lossy(&out.stderr).contains("rejected"));
            continue;
        }
        files.extend(export(&env, &booster, &to));
        let pos = export(&env, &format!("design-{d:04}/position"), &to);
        // The placement deck includes the user's seed model: give it one so the include resolves.
        let deck = pos
            .iter()
            .find(|p| p.to_string_lossy().ends_with(".transform.k"))
            .expect("transform deck");
        let text = std::fs::read_to_string(deck).unwrap();
        let seed_file = text
            .lines()
            .find(|l| l.starts_with("piper/"))
            .expect("include line")
            .trim()
            .to_string();
        std::fs::create_dir_all(to.join("piper")).unwrap();
        std::fs::write(
            to.join(&seed_file),
            "*KEYWORD\n*NODE\n       1             0.0             0.0             0.0\n*END\n",
        )
        .unwrap();
        files.extend(pos);
        placed += 1;
    }
    assert!(placed > 0, "no design of the sample was placed");
    for f in &files {
        check_file(f);
    }
}
