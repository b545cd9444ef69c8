//! Helpers shared by the domain stage adapters: typed settings from params, typed artifacts
//! in and out (postcard via the engine codec), JSON rendering for `dag show`.
use crate::engine::Params;
use crate::engine::codec;
use crate::engine::stage::{Inputs, ParamError, StageError};
use serde::{Serialize, de::DeserializeOwned};

/// Deserializes a stage's settings struct from its params, minus the keys in `skip`.
pub fn settings<T: DeserializeOwned>(params: &Params, skip: &[&str]) -> Result<T, ParamError> {
    params
        .deserialize_without(skip)
        .map_err(ParamError::from_serde)
}

/// Same as [`settings`] but as a run-time error (the check already passed).
pub fn settings_at_run<T: DeserializeOwned>(
    params: &Params,
    skip: &[&str],
) -> Result<T, StageError> {
    settings(params, skip).map_err(|e| StageError::msg(e.to_string()))
}

/// Decodes the single artifact bound to input `name`.
pub fn input<T: DeserializeOwned>(inputs: &Inputs, name: &str) -> Result<T, StageError> {
    codec::decode(inputs.one(name)?).map_err(|e| StageError::msg(format!("input {name}: {e}")))
}

/// Decodes every artifact bound to a list input.
pub fn input_list<T: DeserializeOwned>(inputs: &Inputs, name: &str) -> Result<Vec<T>, StageError> {
    inputs
        .list(name)?
        .iter()
        .map(|b| codec::decode(b).map_err(|e| StageError::msg(format!("input {name}: {e}"))))
        .collect()
}

/// Encodes an artifact.
pub fn output<T: Serialize>(v: &T) -> Vec<u8> {
    codec::encode(v)
}

/// Renders an artifact payload as JSON for `dag show`.
pub fn show_json<T: DeserializeOwned + Serialize>(bytes: &[u8]) -> serde_json::Value {
    match codec::decode::<T>(bytes) {
        Ok(v) => serde_json::to_value(&v).unwrap_or(serde_json::Value::Null),
        Err(e) => serde_json::json!({ "error": e }),
    }
}
