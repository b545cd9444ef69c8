//! Run resources: what a node needs to run (a timeout, and the cpus, memory and time a
//! cluster executor asks for), as opposed to what it computes.
//!
//! Resources are **not** in the key: they decide whether and where a node runs, never what
//! it produces (a node that hits its timeout fails and caches nothing). So raising a timeout
//! or asking for more memory reruns nothing. Graph files give them apart from params:
//!
//! ```toml
//! [resources.command]             # beneath every node of stage `command`
//! timeout_s = 600
//!
//! [[node]]
//! path = "dyna"
//! stage = "command"
//! resources = { cpus = 8, memory_mb = 16000, time = "04:00:00" }
//! ```
//! and `[[override]]` may carry a `resources` table too (applied last).
use serde::{Deserialize, Serialize};

/// One node's run resources (every field optional; absent = the executor's default).
#[derive(Debug, Clone, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Resources {
    /// Wall-clock limit of one attempt, ms (graph files write `timeout_s`, seconds).
    #[serde(default, rename = "timeout_s", with = "secs_as_ms")]
    pub timeout_ms: Option<u64>,
    /// CPU cores (Slurm `--cpus-per-task`).
    #[serde(default)]
    pub cpus: Option<u32>,
    /// Memory, MB (Slurm `--mem`).
    #[serde(default)]
    pub memory_mb: Option<u64>,
    /// Cluster time limit, Slurm format (`[D-]HH:MM:SS`).
    #[serde(default)]
    pub time: Option<String>,
    /// Slurm partition.
    #[serde(default)]
    pub partition: Option<String>,
    /// Slurm account.
    #[serde(default)]
    pub account: Option<String>,
    /// Extra `sbatch` flags, verbatim.
    #[serde(default)]
    pub slurm_flags: Vec<String>,
    /// Attempts after the first when the node fails (its stage errs, times out, its worker
    /// dies, Slurm ends its task in a failure state); a check's rejection is a result, not a
    /// failure, and is never retried.
    #[serde(default)]
    pub retries: Option<u32>,
}

impl Resources {
    /// Range checks; the error names the field.
    pub fn validate(&self) -> Result<(), (String, String)> {
        if self.timeout_ms == Some(0) {
            return Err((
                "timeout_s".into(),
                "must be a positive number of seconds".into(),
            ));
        }
        if self.cpus == Some(0) {
            return Err(("cpus".into(), "must be at least 1".into()));
        }
        if self.memory_mb == Some(0) {
            return Err(("memory_mb".into(), "must be at least 1".into()));
        }
        if let Some(t) = &self.time {
            let ok = !t.is_empty()
                && t.chars()
                    .all(|c| c.is_ascii_digit() || c == ':' || c == '-')
                && t.split(['-', ':']).all(|p| !p.is_empty());
            if !ok {
                return Err((
                    "time".into(),
                    format!("must be a Slurm time limit like 04:00:00 or 1-12:00:00, got {t:?}"),
                ));
            }
        }
        Ok(())
    }

    /// The timeout as a duration.
    pub fn timeout(&self) -> Option<std::time::Duration> {
        self.timeout_ms.map(std::time::Duration::from_millis)
    }
}

/// `timeout_s` in the file (a positive integer or float), whole ms in memory.
mod secs_as_ms {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(v: &Option<u64>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(ms) => s.serialize_some(&(*ms as f64 / 1e3)),
            None => s.serialize_none(),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<u64>, D::Error> {
        let secs = Option::<f64>::deserialize(d)?;
        match secs {
            None => Ok(None),
            Some(x) if x.is_finite() && x > 0.0 && x < 1e9 => Ok(Some((x * 1e3).ceil() as u64)),
            Some(x) => Err(serde::de::Error::custom(format!(
                "`timeout_s` must be a positive number of seconds below 1e9, got {x}"
            ))),
        }
    }
}
