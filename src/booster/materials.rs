//! Booster materials and sections (Methods): high stiffness = elastic 2 MPa, low stiffness =
//! low density foam E 44.16 MPa, density 2.34e-7 kg/mm^3; shell covers; rigid bottom and
//! aft shells for high-stiffness boosters (Fig. 10, Table A7).

use serde::{Deserialize, Serialize};

use super::bench_settings::FoamLaw;
use super::estimates::BoosterSettings;
use super::mesh::PartRole;
use super::spec::{BoosterSpec, Stiffness};

/// Constitutive law of a material (LS-DYNA card family in brackets).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MaterialLaw {
    /// Linear elastic (*MAT_ELASTIC).
    Elastic {
        youngs_modulus_gpa: f64,
        poisson: f64,
    },
    /// Rigid body (*MAT_RIGID); modulus for contact stiffness only.
    Rigid {
        youngs_modulus_gpa: f64,
        poisson: f64,
    },
    /// Low density foam (*MAT_LOW_DENSITY_FOAM) with its loading curve.
    LowDensityFoam(FoamLaw),
}

/// One material with id, title and density.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Material {
    /// Material id.
    pub id: u32,
    /// Title.
    pub title: String,
    /// Density, kg/mm^3.
    pub density_kg_mm3: f64,
    /// Law.
    pub law: MaterialLaw,
}

/// Element formulation and thickness of a section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Section {
    /// Solid section: LS-DYNA ELFORM (1 = constant stress hexahedron).
    Solid { id: u32, elform: i32 },
    /// Shell section: ELFORM (2 = Belytschko-Tsay) and thickness, mm.
    Shell {
        id: u32,
        elform: i32,
        thickness_mm: f64,
    },
}

impl Section {
    /// Section id.
    pub fn id(&self) -> u32 {
        match self {
            Section::Solid { id, .. } | Section::Shell { id, .. } => *id,
        }
    }
}

/// Id offsets of the booster materials and sections from `first_part_id`.
const BODY: u32 = 0;
const COVER: u32 = 1;
const RIGID: u32 = 2;

/// The booster's materials and sections, and the (material id, section id) of a part role.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MaterialSet {
    /// Materials, ascending ids.
    pub materials: Vec<Material>,
    /// Sections, ascending ids.
    pub sections: Vec<Section>,
}

/// Materials and sections for a spec: body (elastic or foam), deformable cover, rigid cover.
pub fn booster_materials(spec: &BoosterSpec, s: &BoosterSettings) -> MaterialSet {
    let id0 = s.first_part_id;
    let body = match spec.cushion_stiffness {
        Stiffness::High => Material {
            id: id0 + BODY,
            title: "booster high stiffness (elastic 2 MPa)".into(),
            density_kg_mm3: s.density_kg_mm3,
            law: MaterialLaw::Elastic {
                youngs_modulus_gpa: s.high_stiffness_youngs_modulus_gpa,
                poisson: s.high_stiffness_poisson,
            },
        },
        Stiffness::Low => Material {
            id: id0 + BODY,
            title: "booster low stiffness (low density foam 44.16 MPa)".into(),
            density_kg_mm3: s.low_stiffness_foam.density_kg_mm3,
            law: MaterialLaw::LowDensityFoam(s.low_stiffness_foam.clone()),
        },
    };
    let cover = Material {
        id: id0 + COVER,
        title: "booster shell cover".into(),
        density_kg_mm3: s.density_kg_mm3,
        law: MaterialLaw::Elastic {
            youngs_modulus_gpa: s.cover_youngs_modulus_gpa,
            poisson: s.high_stiffness_poisson,
        },
    };
    let rigid = Material {
        id: id0 + RIGID,
        title: "booster rigid cover (bottom / aft)".into(),
        density_kg_mm3: s.density_kg_mm3,
        law: MaterialLaw::Rigid {
            youngs_modulus_gpa: s.high_stiffness_youngs_modulus_gpa,
            poisson: s.high_stiffness_poisson,
        },
    };
    MaterialSet {
        materials: vec![body, cover, rigid],
        sections: vec![
            Section::Solid {
                id: id0 + BODY,
                elform: 1,
            },
            Section::Shell {
                id: id0 + COVER,
                elform: 2,
                thickness_mm: s.cover_thickness_mm,
            },
        ],
    }
}

/// (material id, section id) of a booster part: solids take the body material; the bottom
/// and aft covers are rigid for high-stiffness boosters (Fig. 10), other covers deformable.
pub fn part_material(role: PartRole, stiffness: Stiffness, s: &BoosterSettings) -> (u32, u32) {
    let id0 = s.first_part_id;
    match role {
        PartRole::CushionSolid | PartRole::SeatbackSolid => (id0 + BODY, id0 + BODY),
        PartRole::CushionLowerShell | PartRole::SeatbackAftShell
            if stiffness == Stiffness::High =>
        {
            (id0 + RIGID, id0 + COVER)
        }
        _ => (id0 + COVER, id0 + COVER),
    }
}
