//! Booster domain module (DESIGN.md sections 4-5): the FMVSS 213 bench, the parametric
//! booster profile, mesh, materials, constraints, belt guides and fit checks.
//!
//! Knows nothing about caching or the engine; every output is plain serde data.

pub mod bench;
pub mod bench_settings;
pub mod demo;
pub mod error;
pub mod estimates;
mod geom;
pub mod hex;
pub mod mesh;
pub mod profile;
pub mod spec;

pub use bench::{Bench, FoamBlock, build_bench};
pub use bench_settings::{AnchorPair, BenchSettings, FoamLaw, Retractor};
pub use error::{BoosterError, Check, Rejection, SettingsError, SpecError};
pub use mesh::{Mesh, MeshNode, Part, PartRole, Shell, Solid};
pub use spec::{BoosterSpec, BoosterType, LapGuide, ShoulderGuide, Stiffness};
pub use estimates::BoosterSettings;
pub use profile::{Frame, Profile, build_profile};
