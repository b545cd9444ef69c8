//! Synthetic stages for engine tests and benches: `text` (a source) and `fold` (hash or pass
//! its inputs). Both honour `sleep_ms` (to simulate work) and `fail` (to simulate a failure).
use crate::engine::digest::Digest;
use crate::engine::params::{ParamValue, Params};
use crate::engine::stage::{
    ANY, InputSpec, Inputs, OutputSpec, Outputs, ParamError, Stage, StageCtx, StageError,
};
use std::sync::atomic::Ordering;

/// Checks the common `sleep_ms` / `fail` params.
fn check_common(params: &Params, allowed: &[&str]) -> Result<(), ParamError> {
    for (k, v) in &params.0 {
        match (k.as_str(), v) {
            ("sleep_ms", ParamValue::Int(ms)) if *ms >= 0 => {}
            ("sleep_ms", v) => {
                return Err(ParamError::new(
                    "sleep_ms",
                    format!("must be a non-negative integer, got {v}"),
                ));
            }
            ("fail", ParamValue::Bool(_)) => {}
            ("fail", v) => {
                return Err(ParamError::new(
                    "fail",
                    format!("must be true or false, got {v}"),
                ));
            }
            (k, _) if allowed.contains(&k) => {}
            (k, _) => {
                return Err(ParamError::new(
                    k,
                    format!(
                        "unknown parameter (this stage takes: {}, sleep_ms, fail)",
                        allowed.join(", ")
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// Sleeps in small slices so an interrupt is honoured, then fails if asked to.
fn common(ctx: &StageCtx<'_>, params: &Params) -> Result<(), StageError> {
    if let Some(ms) = params.int("sleep_ms") {
        let end = std::time::Instant::now() + std::time::Duration::from_millis(ms as u64);
        while std::time::Instant::now() < end {
            if ctx.cancel.load(Ordering::Relaxed) {
                return Err(StageError::msg("interrupted"));
            }
            std::thread::sleep(
                std::time::Duration::from_millis(5).min(end - std::time::Instant::now()),
            );
        }
    }
    if matches!(params.get("fail"), Some(ParamValue::Bool(true))) {
        return Err(StageError::msg(format!(
            "{}: failed because param fail = true",
            ctx.node
        )));
    }
    Ok(())
}

/// Source stage: its output is the `text` param's bytes.
pub struct Text;

impl Stage for Text {
    fn name(&self) -> &str {
        "text"
    }
    fn version(&self) -> u32 {
        1
    }
    fn describe(&self) -> &str {
        "synthetic source: outputs the `text` param"
    }
    fn inputs(&self, _: &Params) -> Vec<InputSpec> {
        Vec::new()
    }
    fn outputs(&self, _: &Params) -> Vec<OutputSpec> {
        vec![OutputSpec::new("out", "text")]
    }
    fn check(&self, params: &Params) -> Result<(), ParamError> {
        check_common(params, &["text"])?;
        match params.get("text") {
            Some(ParamValue::Str(_)) | None => Ok(()),
            Some(v) => Err(ParamError::new(
                "text",
                format!("must be a string, got {v}"),
            )),
        }
    }
    fn run(&self, ctx: &StageCtx<'_>, params: &Params, _: &Inputs) -> Result<Outputs, StageError> {
        common(ctx, params)?;
        Ok(Outputs {
            payloads: vec![params.str("text").unwrap_or("").as_bytes().to_vec()],
            log: None,
            flags: Vec::new(),
        })
    }
}

/// Fold stage: `mode = "hash"` (default) outputs the hex BLAKE3 of its params and inputs;
/// `mode = "pass"` outputs its first input unchanged (for early-cutoff tests).
pub struct Fold;

impl Stage for Fold {
    fn name(&self) -> &str {
        "fold"
    }
    fn version(&self) -> u32 {
        1
    }
    fn describe(&self) -> &str {
        "synthetic: hash params + inputs (mode = hash) or pass the first input (mode = pass)"
    }
    fn inputs(&self, _: &Params) -> Vec<InputSpec> {
        vec![InputSpec {
            name: "in".into(),
            ty: ANY.into(),
            many: true,
            optional: true,
        }]
    }
    fn outputs(&self, _: &Params) -> Vec<OutputSpec> {
        vec![OutputSpec::new("out", "text")]
    }
    fn check(&self, params: &Params) -> Result<(), ParamError> {
        check_common(params, &["mode", "salt", "index", "value"])?;
        match params.str("mode") {
            None | Some("hash") | Some("pass") => Ok(()),
            Some(m) => Err(ParamError::new(
                "mode",
                format!("must be \"hash\" or \"pass\", got {m:?}"),
            )),
        }
    }
    fn run(
        &self,
        ctx: &StageCtx<'_>,
        params: &Params,
        inputs: &Inputs,
    ) -> Result<Outputs, StageError> {
        common(ctx, params)?;
        let items: Vec<&[u8]> = inputs
            .items
            .iter()
            .flat_map(|(_, v)| v.iter().map(|b| b.as_slice()))
            .collect();
        let out = if params.str("mode") == Some("pass") {
            items.first().map(|b| b.to_vec()).unwrap_or_default()
        } else {
            let mut h = blake3::Hasher::new();
            h.update(&params.canonical_bytes());
            for b in &items {
                h.update(&(b.len() as u64).to_le_bytes());
                h.update(b);
            }
            Digest(*h.finalize().as_bytes()).hex().into_bytes()
        };
        Ok(Outputs {
            payloads: vec![out],
            log: None,
            flags: Vec::new(),
        })
    }
}
