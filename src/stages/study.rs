//! Pipeline step 1 as engine stages: `sample` (the maximin design of the whole study) and
//! `design` (one node per design, keyed only by that design's values).
//!
//! `sample` declares one output per design (`d0000`, `d0001`, …). A design node binds to
//! its own output (`sample:d0007`), so its key depends on that design's bytes alone: growing
//! the study reruns `sample`, every old design's output is bit-identical (the sampler keeps
//! existing points), and nothing downstream of an old design runs again.
use super::adapt::{input, output, settings, settings_at_run, show_json};
use crate::engine::stage::{
    InputSpec, Inputs, OutputSpec, Outputs, ParamError, Stage, StageCtx, StageError,
};
use crate::engine::{ParamValue, Params};
use crate::study::{Design, ParamSpace, RuleSettings, SamplerSettings, UnitPoint, sample_designs};
use serde::{Deserialize, Serialize};

/// Artifact type of one design.
pub const DESIGN: &str = "design";
/// Artifact type of a booster spec (the Table II booster parameters of a design only).
pub const BOOSTER_SPEC: &str = "booster-spec";
/// Artifact type of the whole sample table.
pub const DESIGN_TABLE: &str = "design-table";

/// The `sample` stage's params (graph file).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SampleParams {
    /// Sampler settings (seed, p, cooling, …).
    pub sampler: SamplerSettings,
    /// Parameter space (defaults: Table II); narrow ranges here.
    pub space: ParamSpace,
    /// Appendix B rule settings (fits and windows; estimates documented in `study::estimates`).
    pub rules: RuleSettings,
}

/// The whole sample: unit points and realised designs, in design order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignTable {
    pub points: Vec<UnitPoint>,
    pub designs: Vec<Design>,
}

/// Batches from `n`: an integer (one batch) or a list (grow: each batch is added to the
/// previous ones, which are kept bit-identical). `resample = true` samples the total afresh.
fn batches(params: &Params) -> Result<(Vec<usize>, bool), ParamError> {
    let resample = match params.get("resample") {
        None => false,
        Some(ParamValue::Bool(b)) => *b,
        Some(v) => {
            return Err(ParamError::new(
                "resample",
                format!("must be true or false, got {v}"),
            ));
        }
    };
    let to_n = |v: &ParamValue| match v {
        ParamValue::Int(i) if *i > 0 && *i <= 100_000 => Ok(*i as usize),
        v => Err(ParamError::new(
            "n",
            format!("must be a design count in 1..=100000, got {v}"),
        )),
    };
    let b = match params.get("n") {
        Some(ParamValue::List(l)) if !l.is_empty() => {
            l.iter().map(to_n).collect::<Result<Vec<_>, _>>()?
        }
        Some(v @ ParamValue::Int(_)) => vec![to_n(v)?],
        Some(v) => {
            return Err(ParamError::new(
                "n",
                format!("must be an integer or a list of batch sizes, got {v}"),
            ));
        }
        None => return Err(ParamError::new("n", "the number of designs is required")),
    };
    Ok(if resample {
        (vec![b.iter().sum()], true)
    } else {
        (b, false)
    })
}

/// Maximin space-filling sample of the study (Morris-Mitchell phi_p, simulated annealing).
pub struct Sample;

impl Stage for Sample {
    fn name(&self) -> &str {
        "sample"
    }
    fn version(&self) -> u32 {
        1
    }
    fn describe(&self) -> &str {
        "step 1: maximin design over Table II + anchor + posture, Appendix B rules; one output per design"
    }
    fn inputs(&self, _: &Params) -> Vec<InputSpec> {
        Vec::new()
    }
    fn outputs(&self, params: &Params) -> Vec<OutputSpec> {
        let total: usize = batches(params).map(|(b, _)| b.iter().sum()).unwrap_or(0);
        let mut v = vec![OutputSpec::new("table", DESIGN_TABLE)];
        v.extend((0..total).map(|i| OutputSpec::new(&format!("d{i:04}"), DESIGN)));
        v
    }
    fn check(&self, params: &Params) -> Result<(), ParamError> {
        batches(params)?;
        let p: SampleParams = settings(params, &["n", "resample"])?;
        p.space
            .validate()
            .map_err(|e| ParamError::new("space", e.to_string()))?;
        p.rules
            .validate()
            .map_err(|e| ParamError::new("rules", e.to_string()))?;
        p.sampler
            .validate()
            .map_err(|e| ParamError::new("sampler", e.to_string()))?;
        Ok(())
    }
    fn run(&self, _: &StageCtx<'_>, params: &Params, _: &Inputs) -> Result<Outputs, StageError> {
        let (batches, _) = batches(params).map_err(|e| StageError::msg(e.to_string()))?;
        let p: SampleParams = settings_at_run(params, &["n", "resample"])?;
        let mut points: Vec<UnitPoint> = Vec::new();
        let mut designs = Vec::new();
        let mut total = 0;
        for b in batches {
            total += b;
            let (pts, ds) = sample_designs(&p.space, &p.rules, &p.sampler, total, &points)
                .map_err(|e| StageError::msg(e.to_string()))?;
            points = pts;
            designs = ds;
        }
        let mut payloads = Vec::with_capacity(designs.len() + 1);
        let table = DesignTable { points, designs };
        payloads.push(output(&table));
        payloads.extend(table.designs.iter().map(output));
        Ok(Outputs {
            payloads,
            log: None,
            flags: Vec::new(),
        })
    }
    fn show(&self, name: &str, payload: &[u8]) -> serde_json::Value {
        if name == "table" {
            show_json::<DesignTable>(payload)
        } else {
            show_json::<Design>(payload)
        }
    }
    fn export(
        &self,
        node: &str,
        _: &Params,
        outputs: &[(String, Vec<u8>)],
        _: &Inputs,
        dir: &std::path::Path,
    ) -> Result<Vec<std::path::PathBuf>, StageError> {
        let table: DesignTable =
            crate::engine::codec::decode(&outputs[0].1).map_err(StageError::msg)?;
        let csv = designs_csv(&table.designs).map_err(StageError::msg)?;
        let name = format!("{}.designs.csv", crate::engine::stage::export_stem(node));
        Ok(vec![crate::engine::stage::write_export(
            dir,
            &name,
            csv.as_bytes(),
        )?])
    }
}

/// The design table as CSV (RFC 4180 quoting), one row per design, columns named as the
/// fields of the flat design record (`Design::to_flat`).
pub fn designs_csv(designs: &[Design]) -> Result<String, String> {
    let rows: Vec<serde_json::Value> = designs
        .iter()
        .map(|d| serde_json::Value::Object(d.to_flat()))
        .collect();
    let Some(serde_json::Value::Object(first)) = rows.first() else {
        return Ok(String::new());
    };
    let cols: Vec<String> = first.keys().cloned().collect();
    let mut w = crate::export::csv::CsvWriter::new(&cols);
    for r in &rows {
        let cells: Vec<String> = cols
            .iter()
            .map(|c| match &r[c] {
                serde_json::Value::String(x) => x.clone(),
                v => v.to_string(),
            })
            .collect();
        w.row(&cells).map_err(|e| e.to_string())?;
    }
    Ok(w.finish())
}

/// Fields of the flat design record (`Design::to_flat`) a graph file may override per design
/// (all but `index`).
const DESIGN_FIELDS: &[&str] = &[
    "booster_type",
    "seatback_depth_bight_mm",
    "total_cushion_length_mm",
    "cushion_angle_1_deg",
    "cushion_depth_bight_mm",
    "cushion_breadth_mm",
    "seatback_depth_300_mm",
    "cushion_length_1_mm",
    "cushion_length_2_mm",
    "cushion_angle_2_deg",
    "cushion_stiffness",
    "isofix",
    "lap_guide_type",
    "lap_guide_angle_deg",
    "lap_guide_x_mm",
    "lap_guide_z_mm",
    "shoulder_guide_type",
    "shoulder_guide_x_mm",
    "shoulder_guide_y_mm",
    "lap_anchor",
    "posture",
];

/// One design: the sampled values, with optional per-design overrides from the graph file.
pub struct DesignStage;

impl DesignStage {
    fn apply(design: &Design, params: &Params) -> Result<Design, String> {
        if params.0.is_empty() {
            return Ok(design.clone());
        }
        let mut v = design.to_flat();
        for (k, pv) in &params.0 {
            if k == "index" {
                return Err("`index` comes from the sample and cannot be overridden".into());
            }
            let Some(slot) = v.get_mut(k) else {
                return Err(format!("unknown design field `{k}`"));
            };
            *slot = pv.to_json();
        }
        Design::from_flat(v).map_err(|e| e.to_string())
    }
}

impl Stage for DesignStage {
    fn name(&self) -> &str {
        "design"
    }
    fn version(&self) -> u32 {
        1
    }
    fn describe(&self) -> &str {
        "one design of the study (key = that design's values), with per-design overrides"
    }
    fn inputs(&self, _: &Params) -> Vec<InputSpec> {
        vec![InputSpec::one("sample", DESIGN)]
    }
    fn outputs(&self, _: &Params) -> Vec<OutputSpec> {
        vec![
            OutputSpec::new("design", DESIGN),
            OutputSpec::new("spec", BOOSTER_SPEC),
        ]
    }
    fn check(&self, params: &Params) -> Result<(), ParamError> {
        for k in params.0.keys() {
            if !DESIGN_FIELDS.contains(&k.as_str()) {
                return Err(ParamError::new(
                    k,
                    "not an overridable design field (see `dag show` of a design)",
                ));
            }
        }
        Ok(())
    }
    fn run(
        &self,
        _: &StageCtx<'_>,
        params: &Params,
        inputs: &Inputs,
    ) -> Result<Outputs, StageError> {
        let d: Design = input(inputs, "sample")?;
        let d = Self::apply(&d, params).map_err(StageError::msg)?;
        // The booster sees only its spec, so a posture or anchor change leaves it fresh.
        Ok(Outputs::new(vec![output(&d), output(&d.booster)]))
    }
    fn show(&self, name: &str, payload: &[u8]) -> serde_json::Value {
        if name == "spec" {
            return show_json::<crate::booster::BoosterSpec>(payload);
        }
        show_json::<Design>(payload)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overridable_fields_are_exactly_the_design_fields_but_index() {
        let (_, ds) = sample_designs(
            &ParamSpace::default(),
            &RuleSettings::default(),
            &SamplerSettings::default(),
            1,
            &[],
        )
        .expect("sample");
        let v = ds[0].to_flat();
        let mut fields: Vec<&str> = v
            .keys()
            .map(|k| k.as_str())
            .filter(|k| *k != "index")
            .collect();
        fields.sort();
        let mut listed = DESIGN_FIELDS.to_vec();
        listed.sort();
        assert_eq!(fields, listed);
    }
}
