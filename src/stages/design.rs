//! `design`: one node per design, keyed only by that design's values, with the graph's
//! per-design overrides applied; it also hands the booster its spec alone.
use super::typed::{DomainStage, Produced, Settings};
use crate::booster::BoosterSpec;
use crate::engine::stage::{ParamError, StageCtx, StageError};
use crate::study::Design;
use serde::{Deserialize, Serialize};

/// Fields of the flat design record (`Design::to_flat`) a graph file may override per design
/// (all but `index`).
pub const DESIGN_FIELDS: &[&str] = &[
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

/// Per-design overrides: design field -> value (no code defaults: an absent field keeps
/// its sampled value).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(transparent)]
pub struct DesignOverrides(pub toml::Table);

impl Settings for DesignOverrides {
    fn validate(&self) -> Result<(), ParamError> {
        match self.0.keys().find(|k| !DESIGN_FIELDS.contains(&k.as_str())) {
            Some(k) => Err(ParamError::new(
                k,
                "not an overridable design field (see `dag show` of a design)",
            )),
            None => Ok(()),
        }
    }
}

impl DesignOverrides {
    fn apply(&self, design: &Design) -> Result<Design, String> {
        if self.0.is_empty() {
            return Ok(design.clone());
        }
        let mut v = design.to_flat();
        for (k, tv) in &self.0 {
            let Some(slot) = v.get_mut(k) else {
                return Err(format!("unknown design field `{k}`"));
            };
            *slot = serde_json::to_value(tv).map_err(|e| e.to_string())?;
        }
        Design::from_flat(v).map_err(|e| e.to_string())
    }
}

/// One design: the sampled values, with optional per-design overrides from the graph file.
pub struct DesignStage;

impl DomainStage for DesignStage {
    const NAME: &'static str = "design";
    const VERSION: u32 = 1;
    const DESCRIBE: &'static str =
        "one design of the study (key = that design's values), with per-design overrides";
    const INPUTS: &'static [&'static str] = &["sample"];
    const OUTPUTS: &'static [&'static str] = &["design", "spec"];
    type Settings = DesignOverrides;
    type In = (Design,);
    type Out = (Design, BoosterSpec);

    fn run(
        &self,
        o: &DesignOverrides,
        (d,): (Design,),
        _: &StageCtx<'_>,
    ) -> Result<Produced<Self::Out>, StageError> {
        let d = o.apply(&d).map_err(StageError::msg)?;
        // The booster sees only its spec, so a posture or anchor change leaves it fresh.
        let spec = d.booster.clone();
        Ok((d, spec).into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::{ParamSpace, RuleSettings, SamplerSettings, sample_designs};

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
