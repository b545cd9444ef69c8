//! Generic multibody solver (rapier's role): rigid bodies, penalty joints, Winkler-layer
//! contact with hysteresis and Coulomb friction, and an explicit integrator with stability
//! checks. It knows no booster, occupant or study words and imports no domain module;
//! `scene` builds a world from the domain's bench, booster and placement.
//! Units: mm, ms, kg, kN (so J for energy, GPa for stress; DESIGN.md section 4).
//!
//! Layout (private modules, the curated `pub use` below is the API):
//! - `body.rs`, `body_set.rs`: rigid bodies (mass properties about the COM, unit-quaternion
//!   orientation, dynamic / fixed / prescribed) in a set addressed by [`BodyHandle`];
//! - `joint/`: one file per kind: [`SphericalJoint`], [`RevoluteJoint`], [`AxisLock`]
//!   (a point held along chosen directions), [`DistanceLink`], [`ProximityContact`] (a
//!   sphere against a capsule on another body, one-sided), sharing the
//!   [`RotationalSpring`] torque law with range stops and the translational [`Penalty`];
//! - `contact/`: [`Collider`] shapes (ellipsoid, capsule, surface nodes) pressing into
//!   [`Face`] layers: [`NormalLaw`] (linear or foam loading curve with hysteretic
//!   unloading) over the local thickness, in series with a [`SoftLayer`]; [`Friction`];
//! - `belt/`: seatbelt webbing ([`Belt`]): tension-only elements ([`WebbingLaw`]) between
//!   [`BeltPoint`]s (anchors, sliprings with capstan friction, a retractor), in contact
//!   with [`Obstacle`]s on bodies;
//! - `curve.rs`: piecewise-linear [`Curve`]s (load curves, pulses, stress-strain);
//! - `integration_parameters.rs`: the one [`IntegrationParameters`] struct;
//! - `world.rs`: the [`World`], its stable time step and integrator; `error.rs`: the typed
//!   [`SimError`] (NaN, energy growth, runaway penetration, unstable time step).

mod belt;
mod body;
mod body_set;
mod contact;
mod curve;
mod error;
mod integration_parameters;
mod joint;
mod world;

pub use belt::{
    Belt, BeltParams, BeltPoint, Obstacle, ObstacleShape, PointKind, SoftZone, Span, WebbingLaw,
};
pub use body::{BodyStatus, MassProperties, RigidBody};
pub use body_set::{BodyHandle, BodySet};
pub use contact::{
    Cap, Collider, ColliderShape, ContactPair, Face, Friction, NormalLaw, SoftLayer,
};
pub use curve::{Curve, CurveError};
pub use error::SimError;
pub use integration_parameters::IntegrationParameters;
pub use joint::{
    AxisLock, DistanceLink, Joint, JointEntry, JointHandle, JointSet, Penalty, ProximityContact,
    RevoluteJoint, RotationalSpring, SphericalJoint,
};
pub use world::{BodyLoad, Energies, RunSummary, TimeStep, World};
