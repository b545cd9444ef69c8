//! `dag`: thin entry point; all logic lives in the library (`dag::cli`).
fn main() {
    std::process::exit(dag::cli::main());
}
