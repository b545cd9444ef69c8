//! Booster domain module (DESIGN.md sections 4-5): the FMVSS 213 bench, the parametric
//! booster profile, mesh, materials, constraints, belt guides and fit checks.
//!
//! Knows nothing about caching or the engine; every output is plain serde data.

pub mod bench;
pub mod bench_settings;
pub mod body;
pub mod build;
pub mod checks;
pub mod error;
pub mod estimates;
pub mod export;
pub mod guides;
pub mod hex;
pub mod isofix;
pub mod joint;
pub mod materials;
pub mod mesh;
pub mod profile;
pub mod spec;

pub use bench::{Bench, BenchSeat, FoamBlock, SeatBlocks, build_bench};
pub use bench_settings::{AnchorPair, BenchSettings, FoamLaw, Retractor};
pub use body::MeshStats;
pub use build::{
    BodyMoments, Booster, ContactSurfaces, MeshCounts, Meshed, build, build_meshed, check,
};
pub use error::{BoosterError, Check, Rejection, SettingsError, SpecError};
pub use estimates::BoosterSettings;
pub use guides::{Attachment, GuideName, Guides, Slipring, WideGuidePart};
pub use isofix::{Isofix, IsofixAttachment};
pub use joint::Joint;
pub use materials::{Material, MaterialLaw, MaterialSet, Section};
pub use mesh::{Mesh, MeshNode, Part, PartRole, Shell, Solid};
pub use profile::{Frame, Profile, build_profile};
pub use spec::{BoosterSpec, BoosterType, LapGuide, ShoulderGuide, Stiffness};
