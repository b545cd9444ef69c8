//! `dag export NODE --to DIR`: the stage writes its exchange files (decks, VTK, CSV, SVG).
use super::args::ExportArgs;
use super::output::emit;
use super::show::{inputs_of, outputs_of};
use super::{CliError, exit};
use crate::engine::Store;

pub fn export(a: ExportArgs) -> Result<i32, CliError> {
    let store = Store::open_reader(&a.store.store)?;
    let (rec, outs) = outputs_of(&store, &a.node)?;
    let inputs = inputs_of(&store, &rec)?;
    let registry = crate::stages::registry();
    let stage = registry.get(&rec.stage).ok_or_else(|| {
        CliError::Usage(format!(
            "stage `{}` is not known to this dag build",
            rec.stage
        ))
    })?;
    std::fs::create_dir_all(&a.to)
        .map_err(|e| CliError::Usage(format!("{}: {e}", a.to.display())))?;
    let written = stage
        .export(&rec.node, &rec.params, &outs, &inputs, &a.to)
        .map_err(|e| CliError::Usage(format!("export of {}: {e}", a.node)))?;
    let mut s = String::new();
    for p in written {
        s.push_str(&format!("{}\n", p.display()));
    }
    emit(&s);
    Ok(exit::OK)
}
