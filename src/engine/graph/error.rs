//! Graph-file errors: every one names the file, the line, and where it applies the node and
//! parameter, and is raised before anything runs.
use std::fmt;
use std::path::PathBuf;

/// What is wrong with a graph file.
#[derive(Debug, Clone, PartialEq)]
pub enum GraphErrorKind {
    Io(String),
    /// TOML syntax or shape error.
    Parse(String),
    /// A cycle; every node on it, in order.
    Cycle(Vec<String>),
    UnknownStage {
        stage: String,
        known: Vec<String>,
    },
    /// A required input is not bound, or is bound to a node that does not exist.
    MissingInput {
        input: String,
        detail: String,
    },
    /// An input name the stage does not declare.
    UnknownInput {
        input: String,
        declared: Vec<String>,
    },
    /// Producer's output type differs from what the input expects.
    WrongType {
        input: String,
        expected: String,
        found: String,
        producer: String,
    },
    /// A parameter value the stage refuses.
    BadParam {
        reason: String,
    },
    /// Two nodes expand to the same path.
    DuplicatePath {
        first_line: usize,
    },
    /// A template placeholder or fan-out list is wrong.
    BadTemplate(String),
    /// An `[[override]]` whose pattern matches no node (almost always a typo).
    OverrideMatchesNothing {
        pattern: String,
    },
    /// A node path that is empty, holds a NUL or control character, is absolute, or has an
    /// empty, `.` or `..` component (an export would write outside its target).
    BadPath(String),
    /// More nodes (or a longer list) than `[graph] max_nodes`, or a count that overflows:
    /// refused before anything is allocated.
    TooLarge(String),
    /// The file declares no `[[node]]` (empty or whitespace only, say).
    NoNodes,
    /// The file is not UTF-8 text.
    NotUtf8 {
        /// Byte offset of the first invalid byte.
        offset: usize,
    },
}

/// A refused graph.
#[derive(Debug, Clone, PartialEq)]
pub struct GraphError {
    pub file: PathBuf,
    /// 1-based line, 0 when unknown.
    pub line: usize,
    pub node: Option<String>,
    pub param: Option<String>,
    pub kind: GraphErrorKind,
}

impl std::error::Error for GraphError {}

impl fmt::Display for GraphError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if self.line > 0 {
            write!(f, ":{}", self.line)?;
        }
        f.write_str(": ")?;
        if let Some(n) = &self.node {
            write!(f, "node {n}: ")?;
        }
        if let Some(p) = &self.param {
            write!(f, "param {p}: ")?;
        }
        match &self.kind {
            GraphErrorKind::Io(e) => write!(f, "cannot read graph file: {e}"),
            GraphErrorKind::Parse(e) => write!(f, "{e}"),
            GraphErrorKind::Cycle(nodes) => {
                write!(
                    f,
                    "cycle through {} nodes: {}",
                    nodes.len(),
                    nodes.join(" -> ")
                )?;
                if let Some(first) = nodes.first() {
                    write!(f, " -> {first}")?;
                }
                Ok(())
            }
            GraphErrorKind::UnknownStage { stage, known } => {
                write!(
                    f,
                    "unknown stage kind `{stage}` (known: {})",
                    known.join(", ")
                )
            }
            GraphErrorKind::MissingInput { input, detail } => {
                write!(f, "missing input `{input}`: {detail}")
            }
            GraphErrorKind::UnknownInput { input, declared } => write!(
                f,
                "the stage has no input `{input}` (declared: {})",
                if declared.is_empty() {
                    "none".to_string()
                } else {
                    declared.join(", ")
                }
            ),
            GraphErrorKind::WrongType {
                input,
                expected,
                found,
                producer,
            } => write!(
                f,
                "wrong artifact type for input `{input}`: expects `{expected}`, but {producer} produces `{found}`"
            ),
            GraphErrorKind::BadParam { reason } => write!(f, "{reason}"),
            GraphErrorKind::DuplicatePath { first_line } => {
                write!(
                    f,
                    "duplicate node path (first defined on line {first_line})"
                )
            }
            GraphErrorKind::BadTemplate(e) => write!(f, "{e}"),
            GraphErrorKind::OverrideMatchesNothing { pattern } => {
                write!(f, "override pattern `{pattern}` matches no node")
            }
            GraphErrorKind::BadPath(e) => write!(f, "{e}"),
            GraphErrorKind::TooLarge(e) => write!(f, "{e}"),
            GraphErrorKind::NoNodes => write!(
                f,
                "the graph declares no nodes (add a [[node]] table with a path and a stage)"
            ),
            GraphErrorKind::NotUtf8 { offset } => write!(
                f,
                "not UTF-8 text (invalid byte at offset {offset}); graph files are UTF-8 TOML"
            ),
        }
    }
}

/// 1-based line of a byte offset.
pub fn line_of(src: &str, offset: usize) -> usize {
    src.as_bytes()[..offset.min(src.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// 1-based line of a byte offset of raw bytes (a file that is not UTF-8).
pub fn line_of_bytes(src: &[u8], offset: usize) -> usize {
    src[..offset.min(src.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// Newline offsets of a source text: [`line_of`] in O(log n), for per-instance lookups.
pub struct LineIndex(Vec<usize>);

impl LineIndex {
    pub fn new(src: &str) -> LineIndex {
        LineIndex(
            src.bytes()
                .enumerate()
                .filter(|&(_, b)| b == b'\n')
                .map(|(i, _)| i)
                .collect(),
        )
    }

    /// 1-based line of a byte offset (same as [`line_of`]).
    pub fn of(&self, offset: usize) -> usize {
        self.0.partition_point(|&nl| nl < offset) + 1
    }
}
