//! `dag worker JOB_DIR`: runs one job directory (see [`crate::engine::exec::worker`]), so a
//! process or cluster executor only has to start this command. The stage is resolved in
//! [`crate::stages::registry`]; the engine itself knows no domain stage.
use super::CliError;
use super::args::WorkerArgs;
use crate::engine::exec::worker::run_job_dir;
use std::sync::atomic::AtomicBool;

static CANCEL: AtomicBool = AtomicBool::new(false);

pub fn worker(a: WorkerArgs) -> Result<i32, CliError> {
    super::signals::install(&CANCEL, "");
    let exit = run_job_dir(&a.job_dir, &crate::stages::registry(), &CANCEL)
        .map_err(|e| CliError::Usage(e.to_string()))?;
    Ok(exit.code())
}
