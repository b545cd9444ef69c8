//! Scene (domain): puts the bench, the booster and the occupant into one world.
//!
//! - [`seat_geometry`]: a built booster on the bench as the plain seat description
//!   (`occupant::SeatGeometry`) that Appendix D positioning works against;
//! - `seat_faces`: the booster's and the bench's contact faces (with layer law and local
//!   thickness) and the booster's contact nodes, for the solver;
//! - `occupant_bodies`: the occupant as solver bodies, joints, colliders and the Table A3
//!   settling constraints;
//! - `pelvis_seating`: the documented pre-settle step that seats the pelvis;
//! - `settle`: pipeline step 4, the settling run and its measurements;
//! - `settle_settings`: every number of settling, sourced or marked as an estimate;
//! - `route`: pipeline step 5, the belt routing run (Table A4) and the routed belt;
//! - `belt_fit`: the routed belt's fit measures and flags;
//! - `route_settings`: every number of routing, sourced or marked as an estimate;
//! - `crash`: pipeline step 6, the frontal crash run and its recorded time histories;
//! - `self_contact`: the head against the occupant's own legs in the crash;
//! - `crash_settings`: every number of the crash, sourced or marked as an estimate.
//!
//! Neither domain module knows the other; this one knows both, and `sim`.

mod belt_fit;
mod crash;
mod crash_settings;
mod number_checks;
mod occupant_bodies;
mod pelvis_seating;
mod route;
mod route_settings;
mod seat_faces;
mod seat_geometry;
mod self_contact;
mod settle;
mod settle_settings;

pub use belt_fit::{BeltFit, BeltFlag};
pub use crash::{
    Channel, CrashError, CrashFlag, CrashFrame, CrashScene, Crashed, crash, crash_parameters,
    crash_scene,
};
pub use crash_settings::CrashSettings;
pub use occupant_bodies::{OCCUPANT_GROUP, OccupantBodies, add_occupant, settle_body_of};
pub use pelvis_seating::{Seating, seat_pelvis, shape_face_gap};
pub use route::{ROUTING_SEGMENTS, RouteError, RouteFrame, Routed, RoutedPoint, RoutedSpan, route};
pub use route_settings::{LapAnchorChoice, RouteSettings};
pub use seat_faces::{FaceKind, SeatFace, booster_law, booster_nodes, seat_faces};
pub use seat_geometry::seat_geometry;
pub use settle::{
    BOOSTER_GROUP, ContactForce, SeatWorld, SettleError, SettleFlag, SettleScene, Settled,
    seat_world, settle, settle_scene,
};
pub use settle_settings::{FrictionSettings, SettleSettings};
