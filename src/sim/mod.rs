//! Generic multibody solver (rapier's role): rigid bodies, joints, contact, materials, a
//! belt and an explicit integrator. It knows no booster, occupant or study words and imports
//! no domain module; `scene` builds a world from the domain's bench, booster and placement.
//! Units: mm, ms, kg, kN (DESIGN.md section 4).
//!
//! Its content arrives with the next issue. Planned layout:
//! - `body.rs`: rigid bodies (mass, inertia from `geom` shapes, pose, velocity) kept in a
//!   body set and addressed by typed handles, never by raw indices;
//! - `joint/`: one file per joint kind (spherical, revolute, fixed), each with rotational
//!   stiffness, damping and range stops, in a joint set addressed by handles;
//! - `contact.rs`: broad phase on bounding boxes, narrow phase through `geom`'s GJK, normal
//!   force from the pair's material and Coulomb friction;
//! - `material.rs`: contact laws: elastic, and foam with loading/unloading hysteresis;
//! - `belt.rs`: tension-only belt elements with contact and friction, sliprings, anchors and
//!   a retractor (payout force until a locking payout, then locked);
//! - `integrator.rs`: explicit time stepping (central difference or symplectic Euler) with
//!   one `IntegrationParameters` (time step, gravity, damping, end time, stability checks),
//!   a checked stable time step, and NaN, energy blow-up and lost-contact detection reported
//!   as errors instead of written as results.
