//! Writing to stdout where a closed pipe (`dag explain … | head`) is not an error.
use std::io::Write;

/// Writes `text` to stdout; exits quietly with status 0 if the reader went away.
pub fn emit(text: &str) {
    let mut out = std::io::stdout().lock();
    let r = out.write_all(text.as_bytes()).and_then(|_| out.flush());
    if let Err(e) = r {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("dag: cannot write to stdout: {e}");
        std::process::exit(1);
    }
}

/// Pretty JSON to stdout.
pub fn emit_json(v: &serde_json::Value) {
    emit(&(serde_json::to_string_pretty(v).unwrap_or_default() + "\n"));
}
