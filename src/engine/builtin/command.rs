//! The generic command stage: an external program run in a scratch directory.
//!
//! Params: `run` (a shell command, run with `sh -c`) or `argv` (a list), `outputs` (file
//! names the program must create, relative to the scratch directory; each becomes an output
//! of type `file`), optional `env` (table of strings), `pass_env` (names of variables
//! whose values are taken from `dag`'s own environment when the graph is loaded) and
//! `version` (bump it when the tool changes: it is a param, so it is in the key). The
//! timeout is a run resource (`resources = { timeout_s = 60 }`), not a param.
//!
//! **The environment is an allow-list, all of it keyed.** The program starts with an empty
//! environment plus exactly: `PATH` ([`DEFAULT_PATH`] unless `env` sets it), the `env`
//! table, and the `pass_env` variables with the values they had when the graph was loaded,
//! recorded in the effective settings as `env_captured.<NAME>` (so `WHO=alice` then
//! `WHO=bob` reruns the node instead of serving alice's output). Nothing per node path is
//! passed (no `DAG_NODE`): two paths doing the same work share one key and one result.
//! The program itself (`argv[0]`, or `sh` for `run`) is resolved on that PATH when the
//! graph is loaded and its path and BLAKE3 digest are keyed as `program.path` /
//! `program.blake3`, so an upgraded binary reruns its nodes. Commands run in a scratch dir
//! outside the store, get SIGKILL if `dag` dies (Linux parent-death signal), lose their
//! background children when they end, and may not declare a symlink as an output.
//! Inputs: any names; an input bound to one artifact is materialised as the file `<name>`,
//! one bound to several as the directory `<name>/` holding `0000`, `0001`, ….
//! stdout and stderr go to one log kept with the record; a non-zero exit fails the node and
//! the error shows the log's last lines.
use crate::engine::params::{ParamValue, Params};
use crate::engine::settings::ENV_CAPTURED;
use crate::engine::stage::{
    InputSpec, Inputs, OutputSpec, Outputs, ParamError, Stage, StageCtx, StageError, export_stem,
    write_export,
};
use std::process::{Command as Proc, Stdio};
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

/// `PATH` of a command whose `env` does not set one: fixed, so the key does not depend on
/// the PATH of whoever ran `dag` (a code default, shown by `dag explain`).
pub const DEFAULT_PATH: &str = "/usr/local/bin:/usr/bin:/bin";

/// Setting holding the resolved program: `{ path, blake3 }` (see [`program_identity`]).
pub const PROGRAM: &str = "program";

/// The program `name` as the command will find it on `path_var`: its absolute path and the
/// BLAKE3 of its bytes (cached per file, size and mtime, so a 7,000-node study hashes each
/// binary once). A relative name with a `/` is resolved at run time in the scratch dir and
/// is not identified here (`None`); a name found nowhere on the PATH is refused now.
pub fn program_identity(name: &str, path_var: &str) -> Result<Option<ParamValue>, ParamError> {
    use std::collections::{BTreeMap, HashMap};
    use std::path::PathBuf;
    use std::sync::Mutex;
    /// (path, size, mtime ns) -> BLAKE3 hex.
    type Digests = HashMap<(PathBuf, u64, i64), String>;
    static CACHE: Mutex<Option<Digests>> = Mutex::new(None);
    if name.is_empty() || (name.contains('/') && !name.starts_with('/')) {
        return Ok(None);
    }
    let found = if name.starts_with('/') {
        Some(PathBuf::from(name))
    } else {
        path_var
            .split(':')
            .filter(|d| !d.is_empty())
            .map(|d| std::path::Path::new(d).join(name))
            .find(|p| p.is_file())
    };
    let field = if name == "sh" { "run" } else { "argv" };
    let Some(path) = found else {
        return Err(ParamError::new(
            field,
            format!("program `{name}` is not on the command's PATH ({path_var})"),
        ));
    };
    let meta = std::fs::metadata(&path)
        .map_err(|e| ParamError::new(field, format!("{}: {e}", path.display())))?;
    #[cfg(unix)]
    let mtime = std::os::unix::fs::MetadataExt::mtime_nsec(&meta)
        + 1_000_000_000 * std::os::unix::fs::MetadataExt::mtime(&meta);
    #[cfg(not(unix))]
    let mtime = 0i64;
    let id = (path.clone(), meta.len(), mtime);
    let mut cache = CACHE.lock().unwrap_or_else(|p| p.into_inner());
    let digest = match cache.get_or_insert_with(HashMap::new).get(&id) {
        Some(d) => d.clone(),
        None => {
            let bytes = std::fs::read(&path)
                .map_err(|e| ParamError::new(field, format!("{}: {e}", path.display())))?;
            let d = blake3::hash(&bytes).to_hex().to_string();
            cache.get_or_insert_with(HashMap::new).insert(id, d.clone());
            d
        }
    };
    let mut t = BTreeMap::new();
    t.insert("path".into(), ParamValue::Str(path.display().to_string()));
    t.insert("blake3".into(), ParamValue::Str(digest));
    Ok(Some(ParamValue::Table(t)))
}

/// Lines of log shown in a failure message.
const TAIL_LINES: usize = 20;

pub struct Command;

fn outputs_of(params: &Params) -> Vec<String> {
    match params.get("outputs") {
        Some(ParamValue::List(v)) => v
            .iter()
            .filter_map(|x| {
                if let ParamValue::Str(s) = x {
                    Some(s.clone())
                } else {
                    None
                }
            })
            .collect(),
        _ => Vec::new(),
    }
}

/// SIGKILLs the process group `pgid` (the command and everything it started).
fn kill_group(pgid: u32) {
    #[cfg(unix)]
    // SAFETY: kill(2) with a negative pid signals a process group; no memory is touched.
    unsafe {
        libc::kill(-(pgid as libc::pid_t), libc::SIGKILL);
    }
    #[cfg(not(unix))]
    let _ = pgid;
}

/// Last `n` lines of a log.
pub fn tail(log: &[u8], n: usize) -> String {
    let text = String::from_utf8_lossy(log);
    let lines: Vec<&str> = text.lines().collect();
    lines[lines.len().saturating_sub(n)..].join("\n")
}

impl Stage for Command {
    fn name(&self) -> &str {
        "command"
    }
    fn version(&self) -> u32 {
        1
    }
    fn describe(&self) -> &str {
        "external program in a scratch dir: inputs as files, declared outputs collected"
    }
    fn open_inputs(&self) -> bool {
        true
    }
    fn inputs(&self, _: &Params) -> Vec<InputSpec> {
        Vec::new()
    }
    fn outputs(&self, params: &Params) -> Vec<OutputSpec> {
        outputs_of(params)
            .iter()
            .map(|o| OutputSpec::new(o, "file"))
            .collect()
    }
    fn check(&self, params: &Params) -> Result<(), ParamError> {
        for (k, v) in &params.0 {
            let ok = match (k.as_str(), v) {
                ("run", ParamValue::Str(_)) => true,
                ("argv", ParamValue::List(l)) => {
                    !l.is_empty() && l.iter().all(|x| matches!(x, ParamValue::Str(_)))
                }
                ("outputs", ParamValue::List(l)) => l.iter().all(|x| match x {
                    ParamValue::Str(s) => {
                        !s.is_empty() && !s.starts_with('/') && !s.split('/').any(|c| c == "..")
                    }
                    _ => false,
                }),
                ("env", ParamValue::Table(t)) => {
                    t.values().all(|x| matches!(x, ParamValue::Str(_)))
                }
                ("pass_env", ParamValue::List(l)) => l
                    .iter()
                    .all(|x| matches!(x, ParamValue::Str(s) if !s.is_empty() && !s.contains('='))),
                (ENV_CAPTURED | PROGRAM, ParamValue::Table(t)) => {
                    t.values().all(|x| matches!(x, ParamValue::Str(_)))
                }
                ("version", ParamValue::Int(_)) => true,
                ("timeout_s", _) => {
                    return Err(ParamError::new(
                        "timeout_s",
                        "is a run resource now, not a param (it must not change the key): \
                         write `resources = { timeout_s = ... }` on the node or \
                         `[resources.command]`",
                    ));
                }
                ("run" | "argv" | "outputs" | "env" | "pass_env" | "version", _) => false,
                (other, _) => {
                    return Err(ParamError::new(
                        other,
                        "unknown parameter (command takes run, argv, outputs, env, pass_env, version)",
                    ));
                }
            };
            if !ok {
                let want = match k.as_str() {
                    "run" => "a string (shell command)",
                    "argv" => "a non-empty list of strings",
                    "outputs" => "a list of relative file names",
                    "env" | ENV_CAPTURED => "a table of strings",
                    "pass_env" => "a list of variable names",
                    _ => "an integer",
                };
                return Err(ParamError::new(k, format!("must be {want}, got {v}")));
            }
        }
        match (params.get("run"), params.get("argv")) {
            (None, None) => Err(ParamError::new(
                "run",
                "a command stage needs `run` or `argv`",
            )),
            (Some(_), Some(_)) => Err(ParamError::new("argv", "give `run` or `argv`, not both")),
            _ => Ok(()),
        }
    }
    /// Effective settings: `env.PATH` filled with [`DEFAULT_PATH`] when not given, and the
    /// `pass_env` variables captured from this process's environment (an unset variable is
    /// captured as unset: absent from `env_captured`).
    fn resolve(&self, given: &Params) -> Result<Params, ParamError> {
        self.check(given)?;
        let mut eff = given.clone();
        // Filled in below, whatever the graph says (so resolving is idempotent).
        eff.0.remove(ENV_CAPTURED);
        eff.0.remove(PROGRAM);
        let mut env = match eff.0.remove("env") {
            Some(ParamValue::Table(t)) => t,
            _ => Default::default(),
        };
        env.entry("PATH".into())
            .or_insert_with(|| ParamValue::Str(DEFAULT_PATH.into()));
        eff.0.insert("env".into(), ParamValue::Table(env));
        // The program that will run, resolved on the command's PATH, with its digest: a
        // changed binary (an upgraded solver, another `sh`) reruns the node.
        let path_var = match eff.get("env") {
            Some(ParamValue::Table(t)) => match t.get("PATH") {
                Some(ParamValue::Str(p)) => p.clone(),
                _ => DEFAULT_PATH.to_string(),
            },
            _ => DEFAULT_PATH.to_string(),
        };
        let program = match given.get("argv") {
            Some(ParamValue::List(argv)) => match argv.first() {
                Some(ParamValue::Str(p)) => p.clone(),
                _ => String::new(),
            },
            _ => "sh".to_string(),
        };
        if let Some(resolved) = program_identity(&program, &path_var)? {
            eff.0.insert(PROGRAM.into(), resolved);
        }
        if let Some(ParamValue::List(names)) = given.get("pass_env") {
            let captured: std::collections::BTreeMap<String, ParamValue> = names
                .iter()
                .filter_map(|n| match n {
                    ParamValue::Str(n) => std::env::var(n)
                        .ok()
                        .map(|v| (n.clone(), ParamValue::Str(v))),
                    _ => None,
                })
                .collect();
            eff.0
                .insert(ENV_CAPTURED.into(), ParamValue::Table(captured));
        }
        Ok(eff)
    }
    /// The declared output files themselves, under their own names in `<node>/`.
    fn export(
        &self,
        node: &str,
        _: &Params,
        outputs: &[(String, Vec<u8>)],
        _: &Inputs,
        dir: &std::path::Path,
    ) -> Result<Vec<std::path::PathBuf>, StageError> {
        let base = dir.join(export_stem(node));
        outputs
            .iter()
            .map(|(name, bytes)| write_export(&base, name, bytes))
            .collect()
    }
    fn run(
        &self,
        ctx: &StageCtx<'_>,
        params: &Params,
        inputs: &Inputs,
    ) -> Result<Outputs, StageError> {
        let io = |what: &str, e: std::io::Error| StageError::msg(format!("{what}: {e}"));
        let dir = tempfile::Builder::new()
            .prefix("cmd-")
            .tempdir_in(ctx.scratch_root)
            .map_err(|e| io("scratch dir", e))?;
        for (name, items) in &inputs.items {
            // Input names become file names in the scratch dir: keep them inside it.
            if name.is_empty() || name.contains(['/', '\\']) || name.starts_with('.') {
                return Err(StageError::msg(format!(
                    "input name `{name}` must be a plain file name (no `/`, no leading `.`)"
                )));
            }
            if items.len() == 1 {
                std::fs::write(dir.path().join(name), items[0].as_slice())
                    .map_err(|e| io(name, e))?;
            } else {
                let d = dir.path().join(name);
                std::fs::create_dir_all(&d).map_err(|e| io(name, e))?;
                for (i, b) in items.iter().enumerate() {
                    std::fs::write(d.join(format!("{i:04}")), b.as_slice())
                        .map_err(|e| io(name, e))?;
                }
            }
        }
        let mut cmd = match (params.str("run"), params.get("argv")) {
            (Some(run), _) => {
                let mut c = Proc::new("sh");
                c.arg("-c").arg(run);
                c
            }
            (None, Some(ParamValue::List(argv))) => {
                let argv: Vec<String> = argv
                    .iter()
                    .map(|v| {
                        if let ParamValue::Str(s) = v {
                            s.clone()
                        } else {
                            String::new()
                        }
                    })
                    .collect();
                let mut c = Proc::new(&argv[0]);
                c.args(&argv[1..]);
                c
            }
            _ => return Err(StageError::msg("no command")),
        };
        let log_path = dir.path().join(".dag-log");
        let log_file = std::fs::File::create(&log_path).map_err(|e| io("log", e))?;
        let log_err = log_file.try_clone().map_err(|e| io("log", e))?;
        // The allow-list of the module docs, and nothing else.
        cmd.current_dir(dir.path())
            .env_clear()
            .env("PATH", DEFAULT_PATH)
            .stdin(Stdio::null())
            .stdout(Stdio::from(log_file))
            .stderr(Stdio::from(log_err));
        for table in [ENV_CAPTURED, "env"] {
            if let Some(ParamValue::Table(env)) = params.get(table) {
                for (k, v) in env {
                    if let ParamValue::Str(s) = v {
                        cmd.env(k, s);
                    }
                }
            }
        }
        let timeout = ctx.resources.timeout();
        // Its own process group, so that a timeout or an interrupt kills everything the
        // command started, not only the shell running it.
        #[cfg(unix)]
        {
            use std::os::unix::process::CommandExt;
            cmd.process_group(0);
            // SAFETY: between fork and exec only async-signal-safe calls: prctl(2) asks the
            // kernel to SIGKILL the command when the thread that started it dies (a
            // SIGKILLed `dag` leaves no solver running).
            unsafe {
                cmd.pre_exec(|| {
                    #[cfg(target_os = "linux")]
                    libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL as libc::c_ulong);
                    Ok(())
                });
            }
        }
        let started = Instant::now();
        let mut child = cmd.spawn().map_err(|e| io("cannot start the command", e))?;
        let mut wait = Duration::from_micros(200);
        let status = loop {
            if let Some(s) = child.try_wait().map_err(|e| io("wait", e))? {
                break s;
            }
            let kill_reason = if ctx.cancel.load(Ordering::Relaxed) {
                Some("interrupted".to_string())
            } else if timeout.is_some_and(|t| started.elapsed() > t) {
                Some(format!("timed out after {:?}", timeout.unwrap()))
            } else {
                None
            };
            if let Some(why) = kill_reason {
                kill_group(child.id());
                let _ = child.kill();
                let _ = child.wait();
                let log = std::fs::read(&log_path).unwrap_or_default();
                return Err(StageError {
                    message: format!("command {why}"),
                    log_tail: Some(tail(&log, TAIL_LINES)),
                });
            }
            std::thread::sleep(wait);
            wait = (wait * 2).min(Duration::from_millis(20));
        };
        // Background children the command left behind die with it.
        kill_group(child.id());
        let log = std::fs::read(&log_path).unwrap_or_default();
        if !status.success() {
            let code = status
                .code()
                .map(|c| c.to_string())
                .unwrap_or_else(|| "a signal".into());
            return Err(StageError {
                message: format!("command exited with {code}"),
                log_tail: Some(tail(&log, TAIL_LINES)),
            });
        }
        let mut payloads = Vec::new();
        for o in outputs_of(params) {
            // Only regular files: a symlink could hand over anything outside the scratch dir.
            match std::fs::symlink_metadata(dir.path().join(&o)) {
                Ok(m) if m.file_type().is_symlink() => {
                    return Err(StageError {
                        message: format!(
                            "declared output `{o}` is a symlink (refused: outputs must be regular files in the scratch dir)"
                        ),
                        log_tail: Some(tail(&log, TAIL_LINES)),
                    });
                }
                Ok(m) if !m.is_file() => {
                    return Err(StageError {
                        message: format!("declared output `{o}` is not a regular file"),
                        log_tail: Some(tail(&log, TAIL_LINES)),
                    });
                }
                _ => {}
            }
            match std::fs::read(dir.path().join(&o)) {
                Ok(b) => payloads.push(b),
                Err(e) => {
                    return Err(StageError {
                        message: format!("declared output `{o}` was not produced: {e}"),
                        log_tail: Some(tail(&log, TAIL_LINES)),
                    });
                }
            }
        }
        Ok(Outputs {
            payloads,
            log: (!log.is_empty()).then_some(log),
            flags: Vec::new(),
        })
    }
}
