//! Contact broad phase of a belt: the obstacles placed once per body pose, and per node slot
//! a Verlet list of the obstacles that can reach it.
//!
//! [`PlacedObstacle::distance`] answers `None` for a point farther than `radius + reach`
//! from the obstacle's bounding centre, and that sphere is fixed to the body (the bounding
//! radius of every shape is invariant under its body's rigid motion). A slot's list is
//! built at the node position `x0` against the reference centres `c_ref`: every obstacle
//! with `|x0 - c_ref| <= radius + reach + NODE_SKIN_MM + OBSTACLE_SKIN_MM`, in obstacle
//! order. While the node stays within `NODE_SKIN_MM` of `x0` and every centre within
//! `OBSTACLE_SKIN_MM` of its reference, an obstacle missing from the list has
//! `|x - c| > radius + reach` (triangle inequality) and so no contact: the narrow phase
//! over the list evaluates exactly the contacts, in the same order, as the loop over every
//! obstacle. A node that moved farther rebuilds its slot's list; an obstacle that moved
//! farther resets the references and every list. A slot's list does not depend on which
//! node it was built for, so remeshing only needs the slot count to follow the nodes.

use super::obstacle::{Obstacle, PlacedObstacle};
use crate::geom::na::{Q, V3};
use crate::sim::BodySet;

/// How far (mm) a node may move from where its slot's list was built. Numerical only: any
/// value gives the same contacts (larger: longer lists, fewer rebuilds).
const NODE_SKIN_MM: f64 = 2.0;
/// How far (mm) an obstacle's bounding centre may move from its reference before every
/// list is rebuilt. Numerical only, as `NODE_SKIN_MM`.
const OBSTACLE_SKIN_MM: f64 = 2.0;

/// One node slot's candidate obstacles and where they were gathered.
#[derive(Debug, Clone, PartialEq, Default)]
struct Slot {
    at: V3,
    valid: bool,
    candidates: Vec<usize>,
}

/// The placed obstacles and the per-slot candidate lists of a belt.
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct BroadPhase {
    /// Obstacles at their bodies' poses `poses` (centre of mass, rotation).
    placed: Vec<PlacedObstacle>,
    poses: Vec<(V3, Q)>,
    /// Bounding centres the lists were built against.
    reference: Vec<V3>,
    /// Per span, per node slot.
    slots: Vec<Vec<Slot>>,
    /// Lists built so far (every slot's first one included).
    pub(crate) rebuilds: u64,
    /// Off: every node against every obstacle (the reference the broad phase must match).
    pub(crate) brute_force: bool,
}

impl BroadPhase {
    /// Place the obstacles whose body moved since the last call and reset the lists when a
    /// bounding centre left its reference; the slot counts follow `nodes_per_span`.
    pub(crate) fn update(
        &mut self,
        obstacles: &[Obstacle],
        bodies: &BodySet,
        nodes_per_span: impl Iterator<Item = usize>,
    ) {
        if self.placed.len() != obstacles.len() {
            self.placed = obstacles.iter().map(|o| o.place(bodies)).collect();
            self.poses = obstacles.iter().map(|o| pose(bodies, o)).collect();
            self.reference = self.placed.iter().map(|p| p.centre).collect();
            self.invalidate();
        }
        let mut moved = false;
        for (i, o) in obstacles.iter().enumerate() {
            let now = pose(bodies, o);
            if now != self.poses[i] {
                o.place_into(bodies, &mut self.placed[i]);
                self.poses[i] = now;
                moved |= (self.placed[i].centre - self.reference[i]).norm() > OBSTACLE_SKIN_MM;
            }
        }
        if moved {
            self.reference = self.placed.iter().map(|p| p.centre).collect();
            self.invalidate();
        }
        let mut spans = 0;
        for (k, n) in nodes_per_span.enumerate() {
            if k == self.slots.len() {
                self.slots.push(Vec::new());
            }
            self.slots[k].resize_with(n, Slot::default);
            spans = k + 1;
        }
        self.slots.truncate(spans);
    }

    /// The placed obstacles (after [`BroadPhase::update`]).
    pub(crate) fn placed(&self) -> &[PlacedObstacle] {
        &self.placed
    }

    fn invalidate(&mut self) {
        for s in self.slots.iter_mut().flatten() {
            s.valid = false;
        }
    }

    /// Obstacles (indices, ascending) that node slot `i` of span `k` at `x` may touch
    /// within `reach` (mm), a superset of those `distance(x, reach)` answers for, and the
    /// placed obstacles (after [`BroadPhase::update`]).
    pub(crate) fn candidates(
        &mut self,
        k: usize,
        i: usize,
        x: &V3,
        reach: f64,
    ) -> (&[usize], &[PlacedObstacle]) {
        let n = self.placed.len();
        let slot = &mut self.slots[k][i];
        if self.brute_force {
            if slot.candidates.len() != n {
                slot.candidates = (0..n).collect();
            }
            return (&slot.candidates, &self.placed);
        }
        if !slot.valid || (x - slot.at).norm_squared() > NODE_SKIN_MM * NODE_SKIN_MM {
            let margin = reach + NODE_SKIN_MM + OBSTACLE_SKIN_MM;
            slot.candidates.clear();
            slot.candidates.extend(
                (0..n)
                    .filter(|&o| (x - self.reference[o]).norm() <= self.placed[o].radius + margin),
            );
            slot.at = *x;
            slot.valid = true;
            self.rebuilds += 1;
        }
        (&slot.candidates, &self.placed)
    }
}

/// The pose an obstacle's placement depends on.
fn pose(bodies: &BodySet, o: &Obstacle) -> (V3, Q) {
    let b = &bodies[o.body];
    (b.com_mm, b.rotation)
}

#[cfg(test)]
mod tests {
    use crate::geom::na::{Q, V3};
    use crate::sim::{
        Belt, BeltParams, BeltPoint, BodyStatus, Curve, IntegrationParameters, Obstacle,
        ObstacleShape, PointKind, RigidBody, World,
    };

    /// A belt from an anchor through a slipring to a retractor, pressed by an ellipsoid
    /// rising through it on a prescribed body, lying on a capsule and a polygon on the
    /// ground, and a sphere far away that it never reaches.
    fn scene(brute_force: bool) -> World {
        let mut w = World::new();
        let ground = w.add_body(RigidBody::fixed("ground", V3::zeros(), Q::identity()));
        let mut lifter = RigidBody::fixed("lifter", V3::new(-100.0, 0.0, -75.0), Q::identity());
        lifter.status = BodyStatus::Prescribed {
            axis: V3::z(),
            velocity: Curve::new(vec![[0.0, 1.5], [30.0, 1.5], [31.0, -1.0]]).unwrap(),
        };
        let lifter = w.add_body(lifter);
        let points = vec![
            BeltPoint::new("a", PointKind::Anchor, ground, V3::new(-200.0, 0.0, 0.0)),
            BeltPoint::new(
                "ring",
                PointKind::Slipring { friction: 0.2 },
                ground,
                V3::new(0.0, 0.0, 30.0),
            ),
            BeltPoint::new(
                "r",
                PointKind::Retractor {
                    spool_force_kn: 0.014,
                    lock_payout_mm: None,
                },
                ground,
                V3::new(200.0, 0.0, 0.0),
            ),
        ];
        let obstacles = vec![
            Obstacle {
                name: "rising".into(),
                body: lifter,
                shape: ObstacleShape::Ellipsoid {
                    centre_mm: V3::zeros(),
                    rotation: Q::from_euler_angles(0.3, 0.2, 0.1),
                    semi_axes_mm: V3::new(40.0, 30.0, 60.0),
                },
                friction: 0.3,
                zone: None,
            },
            Obstacle {
                name: "bar".into(),
                body: ground,
                shape: ObstacleShape::Capsule {
                    p0_mm: V3::new(100.0, -50.0, 0.0),
                    p1_mm: V3::new(100.0, 50.0, 0.0),
                    radius_mm: 12.0,
                },
                friction: 0.3,
                zone: None,
            },
            Obstacle {
                name: "floor".into(),
                body: ground,
                shape: ObstacleShape::Polygon {
                    vertices_mm: vec![
                        V3::new(-190.0, -40.0, -6.0),
                        V3::new(-120.0, -40.0, -6.0),
                        V3::new(-120.0, 40.0, -6.0),
                        V3::new(-190.0, 40.0, -6.0),
                    ],
                    depth_mm: 3.0,
                },
                friction: 0.3,
                zone: None,
            },
            Obstacle {
                name: "far".into(),
                body: ground,
                shape: ObstacleShape::Ellipsoid {
                    centre_mm: V3::new(0.0, 500.0, 0.0),
                    rotation: Q::identity(),
                    semi_axes_mm: V3::new(50.0, 50.0, 50.0),
                },
                friction: 0.3,
                zone: None,
            },
        ];
        let params = BeltParams {
            law: crate::sim::WebbingLaw::Linear { ea_kn: 100.0 },
            backbone: None,
            mass_per_length_kg_per_mm: 6e-5,
            mass_scale: 1.0,
            element_length_mm: 8.0,
            damping_ratio: 0.3,
            mass_damping_per_ms: 0.05,
            mass_damping_along: 1.0,
            contact_stiffness_kn_per_mm: 0.5,
            contact_damping_ratio: 0.5,
            contact_radius_mm: 0.6,
            strap_speed_mm_per_ms: 1.0,
        };
        let via = [
            vec![V3::new(-100.0, 0.0, -20.0)],
            vec![V3::new(100.0, 0.0, 20.0)],
        ];
        let mut belt = Belt::new("b", params, points, &via, obstacles, &w.bodies).unwrap();
        belt.clear_obstacles(&w.bodies, 1.0);
        belt.stress_free();
        belt.broad.brute_force = brute_force;
        w.add_belt(belt);
        w
    }

    #[test]
    fn verlet_lists_give_exactly_the_contacts_of_every_node_against_every_obstacle() {
        let p = IntegrationParameters {
            gravity_mm_ms2: V3::new(0.0, 0.0, -9.81e-3),
            ..IntegrationParameters::default()
        };
        let (mut lists, mut brute) = (scene(false), scene(true));
        let dt = 0.8 * lists.stable_time_step(&p).stable_ms;
        let steps = (60.0 / dt) as usize;
        let mut touched = [false; 4];
        let mut shortest = usize::MAX;
        for _ in 0..steps {
            lists.step(dt, &p).unwrap();
            brute.step(dt, &p).unwrap();
            let (a, b) = (&lists.belts[0], &brute.belts[0]);
            // bit for bit: positions, velocities, tensions, contacts, payout
            assert_eq!(a.spans, b.spans, "at {} ms", lists.time_ms);
            assert_eq!(a.points, b.points, "at {} ms", lists.time_ms);
            for (o, _) in a.spans.iter().flat_map(|s| s.contact.iter().flatten()) {
                touched[*o] = true;
            }
            for s in a.broad.slots.iter().flatten() {
                shortest = shortest.min(s.candidates.len());
            }
        }
        let b = &lists.belts[0];
        // the scene exercised the broad phase: three obstacles touched, the far one never
        // a candidate, lists rebuilt as nodes moved and while the ellipsoid rose
        assert_eq!(touched, [true, true, true, false]);
        assert!(shortest < 3, "{shortest}");
        let slots: usize = b.spans.iter().map(|s| s.nodes.len()).sum();
        assert!(b.broad.rebuilds > 10 * slots as u64, "{}", b.broad.rebuilds);
        assert!(
            b.points[2].payout_mm.abs() > 5.0,
            "{}",
            b.points[2].payout_mm
        );
    }
}
