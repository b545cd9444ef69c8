//! `dag export`: a command stage's outputs come out as the files it wrote, byte for byte,
//! under their own names; a stage without its own exporter writes each output as the JSON
//! `dag show` prints.
use crate::common;
use common::Env;

const GRAPH: &str = r#"
[[node]]
path = "make"
stage = "command"
params = { run = "printf 'a,b\n1,2\n' > table.csv", outputs = ["table.csv"] }

[[node]]
path = "t"
stage = "text"
params = { text = "hello" }
"#;

#[test]
fn export_writes_command_files_and_json() {
    let env = Env::new(GRAPH);
    env.run_ok();
    let to = env.dir.path().join("out");
    let out = env
        .dag(&["export", "make", "--to", to.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.status.success());
    assert_eq!(
        std::fs::read(to.join("make").join("table.csv")).unwrap(),
        b"a,b\n1,2\n"
    );
    let out = env
        .dag(&["export", "t", "--to", to.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(to.join("t.out.json")).unwrap()).unwrap();
    assert_eq!(v, serde_json::json!("hello"));
}
