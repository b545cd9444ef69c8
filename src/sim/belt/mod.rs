//! Seatbelt webbing for the multibody world (MADYMO / LS-DYNA 1-D belt style).
//!
//! A [`Belt`] runs through a list of [`BeltPoint`]s (first an anchor, then sliprings, last
//! an anchor or a retractor); between two points a span of free nodes joined by
//! tension-only elements ([`WebbingLaw`], engineering strain on each element's unstretched
//! length). Nodes carry the webbing's mass per length (times an optional inertia scale for
//! quasi-static runs; gravity always acts on the physical mass), mass damping and element
//! damping (a fraction of critical), and press against [`Obstacle`]s with a penalty normal
//! force and Coulomb friction that sticks exactly (the force that stops the relative
//! tangential motion this step, if within `mu N`) or slides at `mu N`.
//!
//! Material is Lagrangian inside a span. It moves between spans only through a slipring,
//! where each step the flow that brings the two adjacent elements' tensions within the
//! capstan ratio `exp(mu theta)` (theta the wrap angle) is solved exactly; and out of a
//! retractor, which holds its element at the spool force until the payout locks it. The
//! element touching a point is split when it grows past [`SPLIT_ABOVE`] target lengths
//! into parts of at least [`SPLIT_PART_MIN`], and merged into its neighbour below
//! [`MERGE_BELOW`], so no element next to a free node is shorter than `MERGE_BELOW` target
//! lengths, the length the stable time step assumes; the unstretched length of webbing is conserved through every flow and remesh
//! except what the retractor pays out.

mod broad;
mod flow;
mod law;
mod obstacle;
mod point;

pub use law::WebbingLaw;
pub use obstacle::{Obstacle, ObstacleShape, SoftZone};
pub use point::{BeltPoint, PointKind};

use broad::BroadPhase;
use obstacle::PlacedObstacle;

use crate::geom::na::V3;
use crate::sim::{BodySet, RigidBody, SimError};

/// An end element shorter than this many target lengths is merged into its neighbour. The
/// stable step goes as the shortest element (`dt ~ l sqrt(rho / EA)`): 0.75 admits a step
/// 1.5 times that of 0.5, with end elements still free to flow between 0.75 and 1.6.
const MERGE_BELOW: f64 = 0.75;
/// An end element longer than this many target lengths is split (at least twice
/// [`SPLIT_PART_MIN`], so both parts can be admitted).
const SPLIT_ABOVE: f64 = 1.6;
/// The shortest part a split makes (target lengths): a margin over [`MERGE_BELOW`], so a
/// part is never merged back the step it is made (that split-merge cycle would never end).
const SPLIT_PART_MIN: f64 = 0.8;

/// Webbing properties and the numerical settings of a belt.
#[derive(Debug, Clone, PartialEq)]
pub struct BeltParams {
    /// The elastic law: element forces, the flows through the rings, the stored energy and
    /// the stable step use it. With a `backbone` it is the unloading (and reloading) line.
    pub law: WebbingLaw,
    /// Hysteresis (LS-DYNA `*MAT_SEATBELT` with an unloading curve): the loading curve of
    /// the webbing against the strain of its virgin material ([`Span::virgin`]). An element
    /// whose elastic tension would exceed it yields onto it, its unstretched length set so
    /// that it carries the loading curve's tension (a permanent set); below it, it unloads
    /// and reloads along `law`. The strain energy a yield gives up is
    /// [`Belt::dissipated_hysteresis_j`]. `None`: elastic webbing.
    pub backbone: Option<WebbingLaw>,
    /// Mass per length (kg/mm).
    pub mass_per_length_kg_per_mm: f64,
    /// Inertia multiplier on the node masses (1 for dynamics; larger for quasi-static runs).
    pub mass_scale: f64,
    /// Target element length (mm).
    pub element_length_mm: f64,
    /// Element damping, fraction of critical.
    pub damping_ratio: f64,
    /// Mass damping of the nodes' motion across the belt (1/ms).
    pub mass_damping_per_ms: f64,
    /// Fraction of it on the motion along the belt (webbing sliding along its own path, as
    /// when reeled in or passing a ring, is mostly left to friction).
    pub mass_damping_along: f64,
    /// Contact penalty per node (kN/mm).
    pub contact_stiffness_kn_per_mm: f64,
    /// Contact damping, fraction of critical of the node mass on the penalty.
    pub contact_damping_ratio: f64,
    /// Contact radius of a node (mm): half the webbing thickness.
    pub contact_radius_mm: f64,
    /// Fastest a point on a strap travels toward its equilibrium (mm/ms): the strap swings
    /// to the webbing's pull at this rate instead of jumping (a massless point placed
    /// explicitly would not be stable).
    pub strap_speed_mm_per_ms: f64,
}

/// The free nodes between two belt points and the elements joining them.
#[derive(Debug, Clone, PartialEq)]
pub struct Span {
    /// Free node positions (mm) and velocities (mm/ms).
    pub nodes: Vec<V3>,
    pub velocities: Vec<V3>,
    /// Unstretched length of each element (mm): `nodes.len() + 1` of them, the first from
    /// the span's start point.
    pub l0: Vec<f64>,
    /// Tension of each element at the last step (kN).
    pub tension: Vec<f64>,
    /// Virgin length of each element's webbing (mm): what its `l0` was before any yield on
    /// the `backbone` (equal to `l0` for elastic webbing, where it is not used). Webbing a
    /// flow moves into an element takes that element's ratio `l0 / virgin`.
    pub virgin: Vec<f64>,
    /// Obstacle each node pressed hardest at the last step and its depth (mm).
    pub contact: Vec<Option<(usize, f64)>>,
}

impl Span {
    /// Unstretched length of the span (mm).
    pub fn webbing_mm(&self) -> f64 {
        self.l0.iter().sum()
    }
}

/// A belt in the world.
#[derive(Debug, Clone, PartialEq)]
pub struct Belt {
    pub name: String,
    pub params: BeltParams,
    pub points: Vec<BeltPoint>,
    /// `points.len() - 1` spans, span `k` from point `k` to point `k + 1`.
    pub spans: Vec<Span>,
    pub obstacles: Vec<Obstacle>,
    /// Work done on the webbing by the retractor's spool force and by points swinging on
    /// their straps (J): what the world's energy bound adds for the belt.
    pub retractor_work_j: f64,
    /// Deepest node in each obstacle's soft zone at the last step (mm; 0 when none).
    pub zone_depth_mm: Vec<f64>,
    /// Sum of the forces on the nodes from outside the system at the last step (kN):
    /// gravity and body loads on their true mass, the mass damping (a drag against the
    /// world frame).
    pub external_force_kn: V3,
    /// Energy (J) the dissipative forces on the nodes took so far (element damping, node
    /// contact damping and friction, mass damping), integrated over each step at the nodes'
    /// mean velocity; their reactions on bodies count with the bodies.
    pub dissipated_nodes_j: f64,
    /// Energy (J) the flow through the rings and the retractor took so far: the strain
    /// energy the massless flow gives up beyond the retractor's work (capstan friction,
    /// remeshing).
    pub dissipated_flow_j: f64,
    /// Energy (J) the webbing's hysteresis took so far: the strain energy its elements gave
    /// up yielding onto the `backbone`.
    pub dissipated_hysteresis_j: f64,
    /// Form finding (quasi-static tightening): while set, after each flow every element's
    /// unstretched length is reset to carry this tension (kN) at its current length, so the
    /// belt draws taut over its obstacles at one tension without having to transport its
    /// slack to the retractor. Webbing is not conserved meanwhile: the resets act as a
    /// retractor at every element, their pull's work on the webbing taken in or paid out
    /// booked in [`Belt::retractor_work_j`] (see `Belt::form`).
    pub form_tension_kn: Option<f64>,
    forces: Vec<Vec<V3>>,
    /// The dissipative share of `forces` (kN).
    dissipative: Vec<Vec<V3>>,
    broad: BroadPhase,
}

impl Belt {
    /// A belt through `points` (world positions given by their bodies in `bodies`), each
    /// span meshed along the polyline start, `via[k]`..., end, stress-free.
    pub fn new(
        name: impl Into<String>,
        params: BeltParams,
        mut points: Vec<BeltPoint>,
        via: &[Vec<V3>],
        obstacles: Vec<Obstacle>,
        bodies: &BodySet,
    ) -> Result<Self, SimError> {
        let name = name.into();
        if points.len() < 2 {
            return Err(SimError::BadModel(format!(
                "belt {name} needs at least two points"
            )));
        }
        params
            .law
            .validate()
            .map_err(|e| SimError::BadModel(format!("belt {name}: {e}")))?;
        if let Some(bb) = &params.backbone {
            bb.validate()
                .map_err(|e| SimError::BadModel(format!("belt {name} backbone: {e}")))?;
        }
        for p in &mut points {
            let a = bodies[p.body].world_point(&p.local_mm);
            p.position_mm = a;
        }
        // strap points start hanging toward the middle of their neighbours
        for k in 0..points.len() {
            if let Some(l) = points[k].strap_mm {
                let a = points[k].position_mm;
                let prev = points[k.saturating_sub(1)].position_mm;
                let next = points[(k + 1).min(points.len() - 1)].position_mm;
                let dir = ((prev + next) / 2.0 - a)
                    .try_normalize(1e-9)
                    .unwrap_or(V3::zeros());
                points[k].position_mm = a + dir * l;
            }
        }
        let le = params.element_length_mm;
        let mut spans = Vec::new();
        for k in 0..points.len() - 1 {
            let mut poly = vec![points[k].position_mm];
            if let Some(v) = via.get(k) {
                poly.extend(v.iter().copied());
            }
            poly.push(points[k + 1].position_mm);
            spans.push(mesh_polyline(&poly, le));
        }
        let forces = spans
            .iter()
            .map(|s| vec![V3::zeros(); s.nodes.len()])
            .collect();
        let obstacles_len = obstacles.len();
        let mut b = Self {
            name,
            params,
            points,
            spans,
            obstacles,
            retractor_work_j: 0.0,
            external_force_kn: V3::zeros(),
            dissipated_nodes_j: 0.0,
            dissipated_flow_j: 0.0,
            dissipated_hysteresis_j: 0.0,
            form_tension_kn: None,
            zone_depth_mm: vec![0.0; obstacles_len],
            forces,
            dissipative: Vec::new(),
            broad: BroadPhase::default(),
        };
        b.update_points(bodies, 0.0);
        Ok(b)
    }

    /// Move every node that starts within `clearance` (mm) of an obstacle out along the
    /// obstacle's normal to that distance, so a run does not start with stored contact
    /// energy; returns how many nodes moved.
    pub fn clear_obstacles(&mut self, bodies: &BodySet, clearance: f64) -> usize {
        let placed: Vec<PlacedObstacle> = self.obstacles.iter().map(|o| o.place(bodies)).collect();
        let mut moved = 0;
        for s in &mut self.spans {
            for x in &mut s.nodes {
                for _ in 0..4 {
                    let mut pushed = false;
                    for po in &placed {
                        if let Some((d, n)) = po.distance(x, clearance)
                            && d < clearance
                        {
                            *x += n * (clearance - d + 1e-6);
                            pushed = true;
                        }
                    }
                    if !pushed {
                        break;
                    }
                    moved += 1;
                }
            }
        }
        moved
    }

    /// Sweep every node out of the obstacles `of` selects along `dir` (unit): a node within
    /// `clearance` of one moves along `dir` until it is clear of all of them (bisected to
    /// 0.05 mm), as if the obstacles had swept in from `-dir` and carried it; then every
    /// span is remeshed stress-free along its new path. The kinematic image of moving an
    /// occupant into a belt; returns how many nodes moved.
    pub fn sweep_out(
        &mut self,
        bodies: &BodySet,
        of: impl Fn(usize) -> bool,
        dir: V3,
        clearance: f64,
        max_mm: f64,
    ) -> usize {
        let placed = self.placed(bodies, of);
        let blocked = |x: &V3| within(&placed, x, clearance);
        let mut moved = 0;
        for s in &mut self.spans {
            for x in &mut s.nodes {
                if let Some(h) = sweep_distance(&blocked, x, dir, max_mm) {
                    *x += dir * h;
                    moved += 1;
                }
            }
        }
        let le = self.params.element_length_mm;
        for k in 0..self.spans.len() {
            let poly = self.span_path(k);
            self.spans[k] = mesh_polyline(&poly, le);
            self.forces[k] = vec![V3::zeros(); self.spans[k].nodes.len()];
        }
        // the remeshed chords may cut into curved surfaces: sweep those nodes out too,
        // then the webbing is stress-free on its new path
        for s in &mut self.spans {
            for x in &mut s.nodes {
                if let Some(h) = sweep_distance(&blocked, x, dir, max_mm) {
                    *x += dir * h;
                }
            }
        }
        // even spacing again (the second sweep may bunch nodes), the small chord
        // penetrations that leaves pushed out along the normals, stress-free
        for k in 0..self.spans.len() {
            let poly = self.span_path(k);
            self.spans[k] = mesh_polyline(&poly, le);
        }
        self.clear_obstacles(bodies, clearance);
        self.stress_free();
        moved
    }

    /// Carry the nodes of spans `spans` past the obstacles `ahead_of` selects, along `dir`
    /// (unit): a node with one of them on its ray within `max_mm` moves to `clearance` beyond
    /// the last one's far side, as if the webbing had lain on that side of them from the
    /// start (which side of a body the webbing passes is topology no relaxation can change).
    /// Nodes `pinned` holds stay (webbing threaded through a channel). Nodes are not
    /// remeshed (follow with [`Belt::sweep_out`]); returns how many moved.
    #[allow(clippy::too_many_arguments)]
    pub fn sweep_past(
        &mut self,
        bodies: &BodySet,
        spans: std::ops::Range<usize>,
        ahead_of: impl Fn(usize) -> bool,
        pinned: impl Fn(&V3) -> bool,
        dir: V3,
        clearance: f64,
        max_mm: f64,
    ) -> usize {
        let placed = self.placed(bodies, ahead_of);
        let blocked = |x: &V3| within(&placed, x, clearance);
        let step = 2.0;
        let mut moved = 0;
        for s in &mut self.spans[spans] {
            for x in s.nodes.iter_mut().filter(|x| !pinned(x)) {
                let mut last = None;
                let mut t = 0.0;
                while t <= max_mm {
                    if blocked(&(*x + dir * t)) {
                        last = Some(t);
                    }
                    t += step;
                }
                if let Some(t) = last {
                    *x += dir * exit_between(&blocked, x, dir, t, t + step);
                    moved += 1;
                }
            }
        }
        moved
    }

    /// Drape spans `spans` taut over the obstacles `of` selects, along `dir` (unit): each
    /// node's clearing distance along `dir` (as [`Belt::sweep_out`] finds it, 0 when clear)
    /// is replaced by the upper concave envelope of those distances over the span's arc
    /// length, 0 at the span's ends and at nodes `pinned` holds (webbing threaded through a
    /// channel stays in it), so webbing between two bodies bridges them as a taut belt
    /// would instead of staying where the sweep did not reach. Nodes are not remeshed
    /// (follow with [`Belt::sweep_out`]); returns how many moved.
    #[allow(clippy::too_many_arguments)]
    pub fn drape(
        &mut self,
        bodies: &BodySet,
        spans: std::ops::Range<usize>,
        of: impl Fn(usize) -> bool,
        pinned: impl Fn(&V3) -> bool,
        dir: V3,
        clearance: f64,
        max_mm: f64,
    ) -> usize {
        let placed = self.placed(bodies, of);
        let blocked = |x: &V3| within(&placed, x, clearance);
        let mut moved = 0;
        for k in spans {
            let path = self.span_path(k);
            let mut s = vec![0.0];
            for w in path.windows(2) {
                s.push(s.last().copied().unwrap_or(0.0) + (w[1] - w[0]).norm());
            }
            let n = path.len();
            let pin: Vec<bool> = (0..n)
                .map(|i| i == 0 || i + 1 == n || pinned(&path[i]))
                .collect();
            let h: Vec<f64> = (0..n)
                .map(|i| {
                    if pin[i] {
                        0.0
                    } else {
                        sweep_distance(&blocked, &path[i], dir, max_mm).unwrap_or(0.0)
                    }
                })
                .collect();
            // the envelope of each stretch between pins
            let mut env = vec![0.0; n];
            let mut a = 0;
            for b in 1..n {
                if pin[b] {
                    let e = upper_envelope(&s[a..=b], &h[a..=b]);
                    env[a..=b].copy_from_slice(&e);
                    a = b;
                }
            }
            for (i, x) in self.spans[k].nodes.iter_mut().enumerate() {
                let e = env[i + 1];
                if e > 0.0 {
                    *x += dir * e;
                    moved += 1;
                }
            }
        }
        moved
    }

    /// The obstacles `of` selects, placed at the bodies' current poses.
    fn placed(&self, bodies: &BodySet, of: impl Fn(usize) -> bool) -> Vec<PlacedObstacle> {
        self.obstacles
            .iter()
            .enumerate()
            .filter(|(i, _)| of(*i))
            .map(|(_, o)| o.place(bodies))
            .collect()
    }

    /// Every element's unstretched length set to its current length.
    pub fn stress_free(&mut self) {
        for k in 0..self.spans.len() {
            let path = self.span_path(k);
            let s = &mut self.spans[k];
            for (e, w) in path.windows(2).enumerate() {
                s.l0[e] = (w[1] - w[0]).norm().max(1e-6);
            }
        }
        self.virgin_on_backbone();
    }

    /// Energy (J) stored in the contact penalties at the bodies' current poses: a belt
    /// that starts pressed against an obstacle brings it into the world's energy bound.
    pub fn stored_contact_energy_j(&self, bodies: &BodySet) -> f64 {
        let placed: Vec<PlacedObstacle> = self.obstacles.iter().map(|o| o.place(bodies)).collect();
        let (k, r) = (
            self.params.contact_stiffness_kn_per_mm,
            self.params.contact_radius_mm,
        );
        let mut e = 0.0;
        for s in &self.spans {
            for (i, x) in s.nodes.iter().enumerate() {
                for (po, ob) in placed.iter().zip(&self.obstacles) {
                    if let Some((d, n)) = po.distance(x, r)
                        && d < r
                    {
                        let node_length = 0.5 * (s.l0[i] + s.l0[i + 1]);
                        let law =
                            node_law(ob, po, &bodies[ob.body], x, &n, r - d, node_length, k, 0.0);
                        e += law.energy;
                    }
                }
            }
        }
        e
    }

    /// Strain energy (J) stored in the stretched elements now: a belt that starts
    /// pretensioned brings it into the world's energy bound.
    pub fn stored_elastic_energy_j(&self) -> f64 {
        let mut e = 0.0;
        for (k, s) in self.spans.iter().enumerate() {
            let at = |j: usize| -> V3 {
                if j == 0 {
                    self.points[k].position_mm
                } else if j > s.nodes.len() {
                    self.points[k + 1].position_mm
                } else {
                    s.nodes[j - 1]
                }
            };
            for (j, l0) in s.l0.iter().enumerate() {
                let l = (at(j + 1) - at(j)).norm();
                e += self.params.law.energy_per_mm(l / l0 - 1.0) * l0;
            }
        }
        e
    }

    /// Every element's virgin length set so that it lies on the backbone at the tension it
    /// carries now (a belt put on or form-found has been loaded once, up to that tension;
    /// a slack element has no set); without a backbone, the unstretched lengths.
    pub fn virgin_on_backbone(&mut self) {
        let Some(bb) = self.params.backbone.clone() else {
            for s in &mut self.spans {
                s.virgin.clone_from(&s.l0);
            }
            return;
        };
        for k in 0..self.spans.len() {
            let path = self.span_path(k);
            let law = &self.params.law;
            let s = &mut self.spans[k];
            for (e, w) in path.windows(2).enumerate() {
                let l = (w[1] - w[0]).norm();
                let t = law.tension(l / s.l0[e] - 1.0);
                s.virgin[e] = if t > 0.0 {
                    l / (1.0 + bb.strain_at(t))
                } else {
                    s.l0[e]
                };
            }
        }
    }

    /// Set every element's unstretched length so that it carries `tension_kn` on its
    /// current length (a belt put on taut), its virgin length on the backbone there.
    pub fn pretension(&mut self, tension_kn: f64) {
        self.pretension_l0(tension_kn);
        self.virgin_on_backbone();
    }

    /// [`Belt::pretension`]'s unstretched lengths alone.
    fn pretension_l0(&mut self, tension_kn: f64) {
        let e = self.params.law.strain_at(tension_kn);
        for k in 0..self.spans.len() {
            let (a, b) = (self.points[k].position_mm, self.points[k + 1].position_mm);
            let s = &mut self.spans[k];
            let n = s.nodes.len();
            for j in 0..s.l0.len() {
                let from = if j == 0 { a } else { s.nodes[j - 1] };
                let to = if j == n { b } else { s.nodes[j] };
                s.l0[j] = (to - from).norm().max(1e-6) / (1.0 + e);
            }
        }
    }

    /// One form-finding reset ([`Belt::form_tension_kn`]): every element's unstretched
    /// length set to carry `t` at its current length. An interior element that would come
    /// out shorter than the stable step admits is merged into its shorter neighbour (the
    /// node between them removed) unless that one would come out longer than a split
    /// leaves, so a span can shorten as far as it must without growing stiffer; end
    /// elements are left to the remesh at their points, and a span of one node keeps at
    /// least the admitted length (left slack for its ends to straighten). The resets are a
    /// retractor at every element: their pull does `t` times the webbing taken in, booked as
    /// the retractor's work, which reaches the nodes through the element forces; the kinetic
    /// energy that merged nodes and changed node masses give up or take is booked with the
    /// flow's.
    fn form(&mut self, t: f64) {
        let floor = MERGE_BELOW * self.params.element_length_mm;
        let (webbing, ke) = (self.webbing_mm(), self.kinetic_energy_j());
        let stored = self.stored_elastic_energy_j();
        // a span of at most one node keeps at least the admitted length
        let short: Vec<(usize, Vec<f64>)> = (self.spans.iter().enumerate())
            .filter(|(_, s)| s.nodes.len() <= 1)
            .map(|(k, s)| (k, s.l0.clone()))
            .collect();
        self.pretension_l0(t);
        for (k, old) in short {
            for (l0, was) in self.spans[k].l0.iter_mut().zip(old) {
                *l0 = l0.max(floor.min(was));
            }
        }
        for s in &mut self.spans {
            // interior elements (a node at each end), last to first: merged into the
            // shorter neighbour unless that makes one longer than a split would leave
            let mut j = s.l0.len().saturating_sub(2);
            while j >= 1 && s.nodes.len() > 1 {
                if s.l0[j] < floor {
                    let next = s.l0.get(j + 1).copied().unwrap_or(f64::INFINITY);
                    let o = if s.l0[j - 1] <= next { j - 1 } else { j + 1 };
                    if s.l0[j] + s.l0[o] <= SPLIT_ABOVE * self.params.element_length_mm {
                        // the node between them goes
                        let node = j.min(o);
                        s.l0[node] += s.l0[node + 1];
                        s.l0.remove(node + 1);
                        s.virgin[node] += s.virgin[node + 1];
                        s.virgin.remove(node + 1);
                        s.tension.remove(node + 1);
                        s.nodes.remove(node);
                        s.velocities.remove(node);
                        s.contact.remove(node);
                    } else {
                        s.l0[j] = floor;
                    }
                }
                j = j.min(s.l0.len() - 1) - 1;
            }
        }
        self.virgin_on_backbone();
        let pull = t * (webbing - self.webbing_mm());
        self.retractor_work_j += pull;
        // the pull reaches the nodes through the element forces the step integrates at the
        // held tension (an element stretched by only t / EA goes slack within a step, so
        // its strain does not carry that work): neither the pull nor the strain the resets
        // store is the flow's dissipation, which `flow` would book them as
        let stored_change = self.stored_elastic_energy_j() - stored;
        self.dissipated_flow_j += ke - self.kinetic_energy_j() + stored_change - pull;
    }

    /// Unstretched webbing between the first and the last point (mm).
    pub fn webbing_mm(&self) -> f64 {
        self.spans.iter().map(Span::webbing_mm).sum()
    }

    /// Every position along the belt: point, span nodes, point, ...
    pub fn path(&self) -> Vec<V3> {
        let mut v = Vec::new();
        for (k, s) in self.spans.iter().enumerate() {
            v.push(self.points[k].position_mm);
            v.extend(s.nodes.iter().copied());
        }
        v.push(self.points[self.points.len() - 1].position_mm);
        v
    }

    /// Span `k` as a polyline from its start point to its end point.
    pub fn span_path(&self, k: usize) -> Vec<V3> {
        let mut v = vec![self.points[k].position_mm];
        v.extend(self.spans[k].nodes.iter().copied());
        v.push(self.points[k + 1].position_mm);
        v
    }

    /// Linear momentum of the nodes (kg mm/ms), at the scaled inertia.
    pub fn momentum(&self) -> V3 {
        let mut p = V3::zeros();
        for s in &self.spans {
            for (i, v) in s.velocities.iter().enumerate() {
                p += v * self.inertia(s, i);
            }
        }
        p
    }

    /// Kinetic energy of the nodes (J), at the scaled inertia.
    pub fn kinetic_energy_j(&self) -> f64 {
        let mut ke = 0.0;
        for s in &self.spans {
            for (i, v) in s.velocities.iter().enumerate() {
                ke += 0.5 * self.inertia(s, i) * v.norm_squared();
            }
        }
        ke
    }

    /// Physical mass (kg) of node `i` of span `s`.
    fn mass(&self, s: &Span, i: usize) -> f64 {
        node_mass(&self.params, s, i)
    }

    fn inertia(&self, s: &Span, i: usize) -> f64 {
        node_mass(&self.params, s, i) * self.params.mass_scale
    }

    /// Element damping coefficient (kN ms/mm): `2 zeta sqrt(k m)` with `k = EA / l0` and
    /// the element's half mass `m = rho l0 / 2` (the same for every element length).
    fn element_damping(&self) -> f64 {
        let p = &self.params;
        2.0 * p.damping_ratio
            * (p.law.max_ea_kn() * p.mass_per_length_kg_per_mm * p.mass_scale * 0.5).sqrt()
    }

    /// Stiffness (kN/mm), mass (kg) and damping (kN ms/mm) of the stiffest node oscillator:
    /// a node of the lightest admitted mass between two elements of the shortest admitted
    /// length, on the contact penalty.
    pub fn stable_oscillator(&self) -> (f64, f64, f64) {
        let p = &self.params;
        // the shortest element next to a free node: remeshing keeps end elements above
        // MERGE_BELOW targets and splits into parts above it, interior ones keep the
        // length they were meshed with
        let lmin = self
            .spans
            .iter()
            .filter(|s| !s.nodes.is_empty())
            .flat_map(|s| s.l0.iter().copied())
            .fold(MERGE_BELOW * p.element_length_mm, f64::min)
            .max(1e-3 * p.element_length_mm);
        // a soft zone's node penalty at the longest admitted node length, if stiffer
        let (kz, cz) = self
            .obstacles
            .iter()
            .filter_map(|o| o.zone.as_ref())
            .map(|z| {
                let l = 1.5 * p.element_length_mm;
                (z.stiffness_kn_per_mm2 * l, z.damping_kn_ms_per_mm2 * l)
            })
            .fold((0.0, 0.0), |a, b| (f64::max(a.0, b.0), f64::max(a.1, b.1)));
        let kc = p.contact_stiffness_kn_per_mm.max(kz);
        let k = 4.0 * p.law.max_ea_kn() / lmin + kc;
        let m = p.mass_per_length_kg_per_mm * p.mass_scale * lmin;
        let c = 4.0 * self.element_damping() + 2.0 * p.contact_damping_ratio * (kc * m).sqrt() + cz;
        (k, m, c)
    }

    /// Positions and velocities of the points from their bodies (strap points along the
    /// last pull on them).
    pub(crate) fn update_points(&mut self, bodies: &BodySet, dt: f64) {
        let n = self.points.len();
        let travel = self.params.strap_speed_mm_per_ms * dt;
        for k in 0..n {
            let b = &bodies[self.points[k].body];
            let a = b.world_point(&self.points[k].local_mm);
            let p = &mut self.points[k];
            let before = p.position_mm;
            p.velocity = b.point_velocity(&a);
            if let Some(l) = p.strap_mm {
                // hang along the last pull, swinging there at most `travel` per step
                let now = (before - a).try_normalize(1e-9).unwrap_or(V3::zeros());
                let want = p.force_kn.try_normalize(1e-12).unwrap_or(now);
                let target = a + want * l;
                let held = a + now * l;
                let step = target - held;
                let moved = if step.norm() > travel {
                    held + step * (travel / step.norm())
                } else {
                    target
                };
                let dir = (moved - a).try_normalize(1e-9).unwrap_or(now);
                p.position_mm = a + dir * l;
                // the point pulls the webbing with -force: its swing does that work
                self.retractor_work_j -= p.force_kn.dot(&(p.position_mm - held));
                if dt > 0.0 {
                    p.velocity += (p.position_mm - held) / dt;
                }
            } else {
                p.position_mm = a;
            }
        }
        for k in 0..n {
            let prev = (k > 0).then(|| self.neighbour(k, false));
            let next = (k + 1 < n).then(|| self.neighbour(k, true));
            let at = self.points[k].position_mm;
            self.points[k].wrap_rad = match (prev, next) {
                (Some(a), Some(b)) => {
                    let (u, w) = ((a - at).try_normalize(1e-9), (b - at).try_normalize(1e-9));
                    match (u, w) {
                        (Some(u), Some(w)) => {
                            std::f64::consts::PI - u.dot(&w).clamp(-1.0, 1.0).acos()
                        }
                        _ => 0.0,
                    }
                }
                _ => 0.0,
            };
        }
    }

    /// The position next to point `k` along the belt, after it (`forward`) or before it.
    fn neighbour(&self, k: usize, forward: bool) -> V3 {
        if forward {
            let s = &self.spans[k];
            s.nodes
                .first()
                .copied()
                .unwrap_or(self.points[k + 1].position_mm)
        } else {
            let s = &self.spans[k - 1];
            s.nodes
                .last()
                .copied()
                .unwrap_or(self.points[k - 1].position_mm)
        }
    }

    /// Flow through every slipring and out of the retractor, then remesh the elements at
    /// the points (a split node placed clear of the obstacles at the bodies' poses).
    pub(crate) fn flow(&mut self, bodies: &BodySet) {
        let before = self.stored_elastic_energy_j() - self.retractor_work_j;
        self.flow_and_remesh(bodies);
        self.dissipated_flow_j += before - (self.stored_elastic_energy_j() - self.retractor_work_j);
    }

    fn flow_and_remesh(&mut self, bodies: &BodySet) {
        let le = self.params.element_length_mm;
        let l_min = 1e-3 * le;
        let n = self.points.len();
        for k in 1..n {
            let at = self.points[k].position_mm;
            match self.points[k].kind.clone() {
                PointKind::Slipring { friction } if k + 1 < n => {
                    let la = (at - self.neighbour(k, false)).norm();
                    let lb = (self.neighbour(k, true) - at).norm();
                    let ratio = (friction * self.points[k].wrap_rad).exp();
                    let (sa, sb) = self.spans.split_at_mut(k);
                    let (a, b) = (&mut sa[k - 1], &mut sb[0]);
                    let ia = a.l0.len() - 1;
                    let d =
                        flow::slipring(&self.params.law, la, a.l0[ia], lb, b.l0[0], ratio, l_min);
                    grow_end(a, true, d);
                    grow_end(b, false, -d);
                }
                PointKind::Retractor {
                    spool_force_kn,
                    lock_payout_mm,
                } if k + 1 == n && !self.points[k].locked => {
                    let l = (at - self.neighbour(k, false)).norm();
                    let s = &mut self.spans[k - 1];
                    let i = s.l0.len() - 1;
                    let mut d =
                        flow::retractor(&self.params.law, l, s.l0[i], spool_force_kn, l_min);
                    let p = &mut self.points[k];
                    if let Some(lock) = lock_payout_mm
                        && p.payout_mm + d >= lock
                    {
                        d = (lock - p.payout_mm).max(0.0);
                        p.locked = true;
                    }
                    grow_end(s, true, d);
                    p.payout_mm += d;
                    self.retractor_work_j -= spool_force_kn * d;
                }
                _ => {}
            }
        }
        if let Some(t) = self.form_tension_kn {
            self.form(t);
        }
        self.broad.update(
            &self.obstacles,
            bodies,
            self.spans.iter().map(|s| s.nodes.len()),
        );
        let rc = self.params.contact_radius_mm;
        let placed = self.broad.placed();
        let clear = |x: &V3| {
            placed
                .iter()
                .all(|po| po.distance(x, rc).is_none_or(|(d, _)| d >= rc))
        };
        for k in 0..self.spans.len() {
            let (a, b) = (&self.points[k], &self.points[k + 1]);
            remesh(&mut self.spans[k], le, a, b, &clear);
        }
        for (k, s) in self.spans.iter().enumerate() {
            self.forces[k].resize(s.nodes.len(), V3::zeros());
        }
    }

    /// Node forces (element tension and damping, gravity on the physical mass, mass damping,
    /// contact) and their reactions on the points' and the obstacles' bodies.
    pub(crate) fn forces(
        &mut self,
        bodies: &mut BodySet,
        gravity: V3,
        dt: f64,
        time_ms: f64,
    ) -> Result<(), SimError> {
        let c_el = self.element_damping();
        let law = &self.params.law;
        let backbone = self.params.backbone.as_ref();
        let mut lost = 0.0;
        for p in &mut self.points {
            p.force_kn = V3::zeros();
        }
        self.broad.update(
            &self.obstacles,
            bodies,
            self.spans.iter().map(|s| s.nodes.len()),
        );
        let mut external = V3::zeros();
        let np = self.points.len();
        self.dissipative.resize_with(np - 1, Vec::new);
        // dissipative share of the points' pull on their bodies (element damping)
        let mut point_damping = vec![V3::zeros(); np];
        for k in 0..np - 1 {
            let mut f = std::mem::take(&mut self.forces[k]);
            f.clear();
            let mut fd = std::mem::take(&mut self.dissipative[k]);
            fd.clear();
            let mut tension = std::mem::take(&mut self.spans[k].tension);
            tension.clear();
            let s = &self.spans[k];
            let (pa, pb) = (&self.points[k], &self.points[k + 1]);
            for i in 0..s.nodes.len() {
                // mass damping of the motion across the belt only: webbing sliding along
                // its own path (reeled in, passing a ring) is not damped
                let before = if i == 0 {
                    pa.position_mm
                } else {
                    s.nodes[i - 1]
                };
                let after = s.nodes.get(i + 1).copied().unwrap_or(pb.position_mm);
                let v = s.velocities[i];
                // (isotropic damping, the default, needs no direction)
                let along = 1.0 - self.params.mass_damping_along;
                let across = match (along != 0.0)
                    .then(|| (after - before).try_normalize(1e-9))
                    .flatten()
                {
                    Some(t) => v - t * (t.dot(&v) * along),
                    None => v,
                };
                let drag = across * (self.params.mass_damping_per_ms * self.inertia(s, i));
                let field = gravity * self.mass(s, i) - drag;
                external += field;
                f.push(field);
                fd.push(-drag);
            }
            let pos = |j: usize| -> V3 {
                if j == 0 {
                    pa.position_mm
                } else if j == s.nodes.len() + 1 {
                    pb.position_mm
                } else {
                    s.nodes[j - 1]
                }
            };
            let vel = |j: usize| -> V3 {
                if j == 0 {
                    pa.velocity
                } else if j == s.nodes.len() + 1 {
                    pb.velocity
                } else {
                    s.velocities[j - 1]
                }
            };
            // an element at a slipring or a free retractor has material flowing through its
            // end: the point's velocity is not the material's, so it gets no damping
            let flows = |p: &BeltPoint| match p.kind {
                PointKind::Anchor => false,
                PointKind::Slipring { .. } => true,
                PointKind::Retractor { .. } => !p.locked,
            };
            let (damp_first, damp_last) = (!flows(pa), !flows(pb));
            let (mut fa, mut fb) = (V3::zeros(), V3::zeros());
            let (mut da, mut db) = (V3::zeros(), V3::zeros());
            let mut yields = Vec::new();
            for e in 0..s.l0.len() {
                let d = pos(e + 1) - pos(e);
                let l = d.norm();
                let mut strain = l / s.l0[e] - 1.0;
                // hysteresis: an element above the backbone yields onto it first
                // ([`BeltParams::backbone`]): its unstretched length grows to carry the
                // backbone's tension here, the strain energy given up is dissipated
                if let Some(bb) = backbone
                    && strain > 0.0
                {
                    let tb = bb.tension(l / s.virgin[e] - 1.0);
                    if law.tension(strain) > tb {
                        let (l0, y) = (s.l0[e], l / (1.0 + law.strain_at(tb)));
                        lost += law.energy_per_mm(strain) * l0 - law.energy_per_mm(l / y - 1.0) * y;
                        yields.push((e, y));
                        strain = l / y - 1.0;
                    }
                }
                let mut t = 0.0;
                if strain > 0.0 && l > 1e-12 {
                    let u = d / l;
                    let damped = (e > 0 || damp_first) && (e + 1 < s.l0.len() || damp_last);
                    let rate = if damped {
                        (vel(e + 1) - vel(e)).dot(&u)
                    } else {
                        0.0
                    };
                    let elastic = law.tension(strain);
                    t = (elastic + c_el * rate).max(0.0);
                    let fe = u * t;
                    let de = u * (t - elastic);
                    if e == 0 {
                        fa += fe;
                        da += de;
                    } else {
                        f[e - 1] += fe;
                        fd[e - 1] += de;
                    }
                    if e + 1 == s.l0.len() {
                        fb -= fe;
                        db -= de;
                    } else {
                        f[e] -= fe;
                        fd[e] -= de;
                    }
                }
                tension.push(t);
            }
            for (e, y) in yields {
                self.spans[k].l0[e] = y;
            }
            self.spans[k].tension = tension;
            self.points[k].force_kn += fa;
            self.points[k + 1].force_kn += fb;
            point_damping[k] += da;
            point_damping[k + 1] += db;
            self.forces[k] = f;
            self.dissipative[k] = fd;
        }
        // contact
        let p = &self.params;
        let (kc, rc) = (p.contact_stiffness_kn_per_mm, p.contact_radius_mm);
        self.zone_depth_mm.clear();
        self.zone_depth_mm.resize(self.obstacles.len(), 0.0);
        for k in 0..np - 1 {
            let mut f = std::mem::take(&mut self.forces[k]);
            let mut fd = std::mem::take(&mut self.dissipative[k]);
            let mut contact = std::mem::take(&mut self.spans[k].contact);
            contact.clear();
            let s = &self.spans[k];
            contact.resize(s.nodes.len(), None);
            for i in 0..s.nodes.len() {
                let x = s.nodes[i];
                let m = node_mass(p, s, i) * p.mass_scale;
                let node_length = 0.5 * (s.l0[i] + s.l0[i + 1]);
                let other = f[i];
                let mut total = V3::zeros();
                let (candidates, placed) = self.broad.candidates(k, i, &x, rc);
                for &oi in candidates {
                    let Some((dist, n)) = placed[oi].distance(&x, rc) else {
                        continue;
                    };
                    let depth = rc - dist;
                    if depth <= 0.0 {
                        continue;
                    }
                    let ob = &self.obstacles[oi];
                    let body = &bodies[ob.body];
                    let vrel = s.velocities[i] - body.point_velocity(&x);
                    let vn = vrel.dot(&n);
                    let hard_c = 2.0 * p.contact_damping_ratio * (kc * m).sqrt();
                    let law = node_law(
                        ob,
                        &placed[oi],
                        body,
                        &x,
                        &n,
                        depth,
                        node_length,
                        kc,
                        hard_c,
                    );
                    if law.in_zone {
                        self.zone_depth_mm[oi] = self.zone_depth_mm[oi].max(depth);
                    }
                    let (elastic, damping) = (law.elastic, law.damping);
                    let fnorm = (elastic - damping * vn).max(0.0);
                    let vt = vrel - n * vn;
                    // what the other forces and the contacts already counted leave to stop
                    // (a node on two overlapping shapes must not be stopped twice)
                    let acting = other + total;
                    let other_t = acting - n * acting.dot(&n);
                    let need = -(vt * (m / dt) + other_t);
                    let cap = ob.friction * fnorm;
                    let ff = if need.norm() <= cap {
                        need
                    } else {
                        need * (cap / need.norm())
                    };
                    let fc = n * fnorm + law.tangential + ff;
                    // beyond the elastic force, the normal force and the friction dissipate
                    let dc = n * (fnorm - elastic) + ff;
                    total += fc;
                    fd[i] += dc;
                    bodies[ob.body].apply_force_at(&-fc, &x);
                    bodies[ob.body].record_dissipative_at(&-dc, &x);
                    if contact[i].is_none_or(|(_, d): (usize, f64)| depth > d) {
                        contact[i] = Some((oi, depth));
                    }
                }
                f[i] += total;
            }
            self.spans[k].contact = contact;
            self.forces[k] = f;
            self.dissipative[k] = fd;
        }
        for (pt, d) in self.points.iter().zip(&point_damping) {
            bodies[pt.body].apply_force_at(&pt.force_kn, &pt.position_mm);
            bodies[pt.body].record_dissipative_at(d, &pt.position_mm);
        }
        self.external_force_kn = external;
        self.dissipated_hysteresis_j += lost;
        for s in &self.spans {
            if s.nodes
                .iter()
                .chain(s.velocities.iter())
                .any(|v| !v.iter().all(|c| c.is_finite()))
            {
                return Err(SimError::NotFinite {
                    time_ms,
                    body: format!("belt {}", self.name),
                });
            }
        }
        Ok(())
    }

    /// Advance the nodes by `dt` (semi-implicit Euler); returns the power of gravity (kN
    /// mm/ms) over the step.
    pub(crate) fn integrate(&mut self, dt: f64, gravity: V3) -> f64 {
        let p = &self.params;
        let mut power = 0.0;
        let mut dissipated = 0.0;
        for ((s, f), fd) in self
            .spans
            .iter_mut()
            .zip(&self.forces)
            .zip(&self.dissipative)
        {
            for (i, fi) in f.iter().enumerate().take(s.nodes.len()) {
                let m = node_mass(p, s, i);
                let mi = m * p.mass_scale;
                let v_old = s.velocities[i];
                let v = v_old + fi * (dt / mi);
                power += m * gravity.dot(&(v_old + v)) * 0.5;
                if let Some(d) = fd.get(i) {
                    dissipated -= d.dot(&(v_old + v)) * 0.5 * dt;
                }
                s.velocities[i] = v;
                s.nodes[i] += v * dt;
            }
        }
        self.dissipated_nodes_j += dissipated;
        power
    }

    /// Mesh smoothing after a routing run (paper Fig. A15): every span's nodes redistributed
    /// at equal arc length along its current path, its webbing shared in proportion, at
    /// rest; the span's unstretched length is unchanged.
    pub fn smooth(&mut self) {
        let le = self.params.element_length_mm;
        for k in 0..self.spans.len() {
            let poly = self.span_path(k);
            let total = self.spans[k].webbing_mm();
            let virgin: f64 = self.spans[k].virgin.iter().sum();
            let mut s = mesh_polyline(&poly, le);
            let len: f64 = s.l0.iter().sum();
            for (l, v) in s.l0.iter_mut().zip(&mut s.virgin) {
                *l *= total / len;
                *v *= virgin / len;
            }
            self.spans[k] = s;
            self.forces[k] = vec![V3::zeros(); self.spans[k].nodes.len()];
        }
    }
}

/// A node's contact law on one obstacle at depth `depth` (mm) with outward normal `n`.
struct NodeLaw {
    /// Normal elastic force (kN) and damping coefficient (kN ms/mm).
    elastic: f64,
    damping: f64,
    /// Elastic energy (J).
    energy: f64,
    /// Tangential force of a soft zone's edge (kN): minus the gradient of the energy along
    /// the surface where the zone's share changes.
    tangential: V3,
    /// Wholly inside a soft zone (its depth is the zone's deflection).
    in_zone: bool,
}

/// The law of a node at `x` pressing obstacle `ob` (placed `po`, on `body`): the belt's
/// hard penalty `kc`, or inside a soft zone the zone's (per mm of webbing, `node_length`,
/// bottoming at its stop). Across the zone's edge band the two blend by the share `s` of
/// the contact normal's cosine between `edge_cos` and `min_cos`: `U = s U_zone + (1 - s)
/// U_hard`, the normal force its depth derivative, and the tangential force `-(U_zone -
/// U_hard) ds/dx` (`dc/dx` of the cosine `c = n . a` taken as that of a sphere about the
/// obstacle's centre, `(a - c n) / rho`): webbing pressed deep into the chest must come out
/// to slide onto the rigid shoulder, and a node crossing the edge is not thrown out by a
/// jump of the law.
#[allow(clippy::too_many_arguments)]
fn node_law(
    ob: &Obstacle,
    po: &PlacedObstacle,
    body: &RigidBody,
    x: &V3,
    n: &V3,
    depth: f64,
    node_length: f64,
    kc: f64,
    hard_c: f64,
) -> NodeLaw {
    let hard = NodeLaw {
        elastic: kc * depth,
        damping: hard_c,
        energy: 0.5 * kc * depth * depth,
        tangential: V3::zeros(),
        in_zone: false,
    };
    let Some(z) = &ob.zone else {
        return hard;
    };
    let a = body.rotation.transform_vector(&z.axis_local);
    let c = n.dot(&a);
    let band = z.min_cos - z.edge_cos;
    let share = if band > 0.0 {
        ((c - z.edge_cos) / band).clamp(0.0, 1.0)
    } else if c >= z.min_cos {
        1.0
    } else {
        0.0
    };
    if share == 0.0 {
        return hard;
    }
    let past = (depth - z.stop_depth_mm).max(0.0);
    let k_zone = z.stiffness_kn_per_mm2 * node_length;
    let zone_elastic = k_zone * depth + kc * past;
    let zone_energy = 0.5 * k_zone * depth * depth + 0.5 * kc * past * past;
    let zone_damping =
        z.damping_kn_ms_per_mm2 * node_length + if past > 0.0 { hard_c } else { 0.0 };
    let blend = |zone: f64, hard: f64| share * zone + (1.0 - share) * hard;
    let tangential = if share < 1.0 {
        let rho = (x - po.centre).norm().max(1.0);
        (a - n * c) * ((hard.energy - zone_energy) / (band * rho))
    } else {
        V3::zeros()
    };
    NodeLaw {
        elastic: blend(zone_elastic, hard.elastic),
        damping: blend(zone_damping, hard.damping),
        energy: blend(zone_energy, hard.energy),
        tangential,
        in_zone: share >= 1.0,
    }
}

/// True if `x` is within `clearance` of one of the obstacles.
fn within(placed: &[PlacedObstacle], x: &V3, clearance: f64) -> bool {
    placed.iter().any(|po| {
        po.distance(x, clearance)
            .is_some_and(|(d, _)| d < clearance)
    })
}

/// The least concave function over the points `(s[i], h[i])` (`s` increasing), evaluated
/// at every `s[i]`: the upper hull a string pulled taut over the heights would follow.
fn upper_envelope(s: &[f64], h: &[f64]) -> Vec<f64> {
    let mut hull: Vec<usize> = Vec::new();
    for i in 0..s.len() {
        while hull.len() >= 2 {
            let (a, b) = (hull[hull.len() - 2], hull[hull.len() - 1]);
            // drop b when it lies on or below the chord a -> i
            let cross = (s[b] - s[a]) * (h[i] - h[a]) - (h[b] - h[a]) * (s[i] - s[a]);
            if cross >= 0.0 {
                hull.pop();
            } else {
                break;
            }
        }
        hull.push(i);
    }
    let mut out = Vec::with_capacity(s.len());
    let mut j = 0;
    for i in 0..s.len() {
        while j + 1 < hull.len() && s[hull[j + 1]] < s[i] {
            j += 1;
        }
        let (a, b) = (hull[j], hull[(j + 1).min(hull.len() - 1)]);
        let out_i = if b == a || s[b] <= s[a] {
            h[a].max(h[i])
        } else {
            h[a] + (h[b] - h[a]) * (s[i] - s[a]) / (s[b] - s[a])
        };
        out.push(out_i);
    }
    out
}

/// How far (mm) `x` must move along `dir` to be clear (`None`: it is clear already),
/// stepping 2 mm up to `max_mm`, then bisected to 0.05 mm.
fn sweep_distance(blocked: &impl Fn(&V3) -> bool, x: &V3, dir: V3, max_mm: f64) -> Option<f64> {
    if !blocked(x) {
        return None;
    }
    let step = 2.0;
    let mut hi = step;
    while blocked(&(x + dir * hi)) && hi < max_mm {
        hi += step;
    }
    Some(exit_between(blocked, x, dir, hi - step, hi))
}

/// Where along `dir` from `x` the blocked region ends between `lo` (blocked) and `hi`
/// (clear), bisected to 0.05 mm; the clear side.
fn exit_between(blocked: &impl Fn(&V3) -> bool, x: &V3, dir: V3, lo: f64, hi: f64) -> f64 {
    let (mut lo, mut hi) = (lo, hi);
    while hi - lo > 0.05 {
        let m = 0.5 * (lo + hi);
        if blocked(&(x + dir * m)) {
            lo = m;
        } else {
            hi = m;
        }
    }
    hi
}

/// Physical mass (kg) of node `i` of span `s`: half of each adjacent element's webbing.
fn node_mass(p: &BeltParams, s: &Span, i: usize) -> f64 {
    let material = if p.backbone.is_some() {
        &s.virgin
    } else {
        &s.l0
    };
    p.mass_per_length_kg_per_mm * 0.5 * (material[i] + material[i + 1])
}

/// Add `d` mm of webbing to the span's last (`at_end`) or first element. The node next to
/// it gains or loses half of it as mass; new mass arrives at rest relative to the point it
/// came through, so the node keeps its momentum (an inelastic gain: webbing entering a span
/// brings no kinetic energy nothing paid for); lost mass leaves with its velocity.
fn grow_end(s: &mut Span, at_end: bool, d: f64) {
    let e = if at_end { s.l0.len() - 1 } else { 0 };
    let v = d * s.virgin[e] / s.l0[e];
    grow_end_by(s, at_end, d, v);
}

/// [`grow_end`] with the virgin webbing `v` the `d` mm of unstretched webbing are.
fn grow_end_by(s: &mut Span, at_end: bool, d: f64, v: f64) {
    let n = s.l0.len();
    let (e, node, other) = if at_end {
        (n - 1, s.nodes.len().checked_sub(1), n.checked_sub(2))
    } else {
        (0, (!s.nodes.is_empty()).then_some(0), (n > 1).then_some(1))
    };
    if let (Some(i), Some(o)) = (node, other) {
        let before = s.l0[e] + s.l0[o];
        let after = before + d;
        if d > 0.0 && after > 0.0 {
            s.velocities[i] *= before / after;
        }
    }
    s.l0[e] += d;
    s.virgin[e] += v;
}

/// A span along a polyline: equal elements of about `le` (at least one), stress-free, at rest.
fn mesh_polyline(poly: &[V3], le: f64) -> Span {
    let seg: Vec<f64> = poly.windows(2).map(|w| (w[1] - w[0]).norm()).collect();
    let total: f64 = seg.iter().sum();
    let n = ((total / le).round() as usize).max(1);
    let step = total / n as f64;
    let mut nodes = Vec::with_capacity(n - 1);
    let (mut j, mut acc) = (0usize, 0.0);
    for i in 1..n {
        let target = step * i as f64;
        while j + 1 < seg.len() && acc + seg[j] < target {
            acc += seg[j];
            j += 1;
        }
        let t = if seg[j] > 0.0 {
            (target - acc) / seg[j]
        } else {
            0.0
        };
        nodes.push(poly[j] + (poly[j + 1] - poly[j]) * t.clamp(0.0, 1.0));
    }
    let mut pts = vec![poly[0]];
    pts.extend(nodes.iter().copied());
    pts.push(poly[poly.len() - 1]);
    let l0: Vec<f64> = pts
        .windows(2)
        .map(|w| (w[1] - w[0]).norm().max(1e-6))
        .collect();
    Span {
        velocities: vec![V3::zeros(); nodes.len()],
        contact: vec![None; nodes.len()],
        tension: vec![0.0; l0.len()],
        virgin: l0.clone(),
        nodes,
        l0,
    }
}

/// Split an end element longer than [`SPLIT_ABOVE`] `le`, merge one shorter than
/// [`MERGE_BELOW`] `le` into its neighbour (interior elements keep their material).
///
/// The new node of a split lies on the element's chord with the element's webbing shared in
/// proportion, so both parts keep its strain and the split stores no elastic energy; it is
/// placed where `clear` (out of contact with every obstacle), at the midpoint or the clear
/// point nearest it that leaves both parts at least [`SPLIT_PART_MIN`] `le` long (the
/// stable time step assumes none shorter than [`MERGE_BELOW`] `le`). A chord in contact all along (a ring inside an obstacle, the
/// chord cutting a curved surface) is not split this step: a node created in contact would
/// start with penalty energy nothing paid for.
fn remesh(s: &mut Span, le: f64, a: &BeltPoint, b: &BeltPoint, clear: &impl Fn(&V3) -> bool) {
    // end at b (a bounded number of splits and merges per step: each is one element)
    for _ in 0..64 {
        let i = s.l0.len() - 1;
        let prev = s.nodes.last().copied().unwrap_or(a.position_mm);
        let split = (s.l0[i] > SPLIT_ABOVE * le)
            .then(|| split_point(prev, b.position_mm, s.l0[i], le, clear))
            .flatten();
        if let Some(t) = split {
            // only flow grows an end element: the new node is webbing just out of the
            // point, moving with it (a node created at its neighbour's speed would bring
            // kinetic energy nothing paid for)
            s.nodes.push(prev + (b.position_mm - prev) * t);
            s.velocities.push(b.velocity);
            s.contact.push(None);
            let l = s.l0[i];
            s.l0[i] = l * t;
            s.l0.push(l * (1.0 - t));
            let v = s.virgin[i];
            s.virgin[i] = v * t;
            s.virgin.push(v * (1.0 - t));
            s.tension.push(s.tension[i]);
        } else if s.l0[i] < MERGE_BELOW * le && !s.nodes.is_empty() {
            s.nodes.pop();
            s.velocities.pop();
            s.contact.pop();
            let l = s.l0.pop().unwrap_or(0.0);
            let v = s.virgin.pop().unwrap_or(0.0);
            grow_end_by(s, true, l, v);
            s.tension.pop();
        } else {
            break;
        }
    }
    // end at a
    for _ in 0..64 {
        let next = s.nodes.first().copied().unwrap_or(b.position_mm);
        let split = (s.l0[0] > SPLIT_ABOVE * le)
            .then(|| split_point(a.position_mm, next, s.l0[0], le, clear))
            .flatten();
        if let Some(t) = split {
            s.nodes
                .insert(0, a.position_mm + (next - a.position_mm) * t);
            s.velocities.insert(0, a.velocity);
            s.contact.insert(0, None);
            let l = s.l0[0];
            s.l0[0] = l * (1.0 - t);
            s.l0.insert(0, l * t);
            let v = s.virgin[0];
            s.virgin[0] = v * (1.0 - t);
            s.virgin.insert(0, v * t);
            s.tension.insert(0, s.tension[0]);
        } else if s.l0[0] < MERGE_BELOW * le && !s.nodes.is_empty() {
            s.nodes.remove(0);
            s.velocities.remove(0);
            s.contact.remove(0);
            let l = s.l0.remove(0);
            let v = s.virgin.remove(0);
            grow_end_by(s, false, l, v);
            s.tension.remove(0);
        } else {
            break;
        }
    }
}

/// Where (fraction from `from`) to split the element `from` -> `to` of unstretched length
/// `l0`: the midpoint if `clear`, else the clear point nearest it in steps of a sixteenth
/// of the admitted range (both parts at least [`SPLIT_PART_MIN`] `le`); `None` when none
/// is clear.
fn split_point(from: V3, to: V3, l0: f64, le: f64, clear: &impl Fn(&V3) -> bool) -> Option<f64> {
    let lo = (SPLIT_PART_MIN * le / l0).min(0.5);
    let step = (0.5 - lo) / 8.0;
    (0..=8)
        .flat_map(|j| [0.5 - step * j as f64, 0.5 + step * j as f64])
        .find(|&t| clear(&(from + (to - from) * t)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::na::Q;
    use crate::sim::RigidBody;

    fn point(x: V3) -> BeltPoint {
        let body = BodySet::default().insert(RigidBody::fixed("g", V3::zeros(), Q::identity()));
        let mut p = BeltPoint::new("p", PointKind::Anchor, body, x);
        p.position_mm = x;
        p
    }

    /// On a sphere (where the edge law's `dc/dx = (a - c n) / rho` is exact) the node law's
    /// force, normal plus tangential, is minus the gradient of its energy: inside the zone,
    /// across its edge band and beyond it, at depths short of and past the zone's stop.
    #[test]
    fn node_law_force_is_minus_the_gradient_of_its_energy_across_the_zone_edge() {
        let mut bodies = BodySet::default();
        let body = bodies.insert(RigidBody::fixed("chest", V3::zeros(), Q::identity()));
        let ob = Obstacle {
            name: "sphere".into(),
            body,
            shape: ObstacleShape::Ellipsoid {
                centre_mm: V3::zeros(),
                rotation: Q::identity(),
                semi_axes_mm: V3::new(100.0, 100.0, 100.0),
            },
            friction: 0.0,
            zone: Some(SoftZone {
                axis_local: -V3::x(),
                min_cos: 60f64.to_radians().cos(),
                edge_cos: 75f64.to_radians().cos(),
                stiffness_kn_per_mm2: 0.1 / 150.0,
                damping_kn_ms_per_mm2: 0.0,
                stop_depth_mm: 25.0,
            }),
        };
        let po = ob.place(&bodies);
        let (rc, kc, node_length) = (0.6, 0.5, 25.0);
        let law_at = |x: &V3| {
            let (d, n) = po.distance(x, rc).expect("in reach");
            (
                node_law(&ob, &po, &bodies[body], x, &n, rc - d, node_length, kc, 0.0),
                n,
            )
        };
        let mut in_band = 0;
        for deg in [30.0f64, 62.0, 67.5, 73.0, 80.0] {
            for depth in [10.0, 30.0] {
                let dir = V3::new(-deg.to_radians().cos(), deg.to_radians().sin(), 0.0);
                let x = dir * (100.0 + rc - depth);
                let (law, n) = law_at(&x);
                let force = n * law.elastic + law.tangential;
                let h = 1e-4;
                let grad = V3::from_fn(|k, _| {
                    let mut e = V3::zeros();
                    e[k] = h;
                    (law_at(&(x + e)).0.energy - law_at(&(x - e)).0.energy) / (2.0 * h)
                });
                let err = (force + grad).norm();
                assert!(
                    err <= 1e-5 * force.norm().max(1e-3),
                    "{deg} deg, {depth} mm: force {force:?} against -grad {:?}",
                    -grad
                );
                if law.tangential.norm() > 0.0 {
                    in_band += 1;
                    // the edge pushes the pressed node back toward the soft zone (-x)
                    assert!(law.tangential.x < 0.0, "{deg} deg: {:?}", law.tangential);
                }
            }
        }
        assert_eq!(in_band, 6, "three angles in the band at two depths");
    }

    #[test]
    fn the_upper_envelope_bridges_two_bumps_with_their_common_tangent() {
        // two bumps of height 10 at s = 2 and 8 on a span 0..10: the taut string runs
        // 0 -> 10 over [0, 2], level at 10 between them, then back down to 0
        let s: Vec<f64> = (0..=10).map(f64::from).collect();
        let h = [0.0, 4.0, 10.0, 3.0, 0.0, 0.0, 0.0, 2.0, 10.0, 1.0, 0.0];
        let e = upper_envelope(&s, &h);
        let want = [0.0, 5.0, 10.0, 10.0, 10.0, 10.0, 10.0, 10.0, 10.0, 5.0, 0.0];
        for (i, (a, b)) in e.iter().zip(want).enumerate() {
            assert!((a - b).abs() < 1e-12, "s = {i}: {a} != {b}");
        }
        // never below the heights, and exact on a concave profile
        let h: Vec<f64> = s.iter().map(|x| x * (10.0 - x)).collect();
        assert_eq!(upper_envelope(&s, &h), h);
    }

    #[test]
    fn remeshed_end_elements_stay_within_the_lengths_the_stable_step_assumes() {
        let le = 10.0;
        for first in [3.0, 7.0, 7.6, 12.0, 15.9, 16.5, 24.0, 31.0] {
            for last in [2.0, 7.4, 9.0, 17.0, 40.0] {
                // nodes every le between the two end elements, stress-free
                let (a, b) = (
                    point(V3::zeros()),
                    point(V3::new(first + 50.0 + last, 0.0, 0.0)),
                );
                let nodes: Vec<V3> = (0..6)
                    .map(|i| V3::new(first + le * i as f64, 0.0, 0.0))
                    .collect();
                let mut l0 = vec![first];
                l0.extend([le; 5]);
                l0.push(last);
                let mut s = Span {
                    velocities: vec![V3::zeros(); nodes.len()],
                    contact: vec![None; nodes.len()],
                    virgin: l0.clone(),
                    tension: vec![0.0; l0.len()],
                    nodes,
                    l0,
                };
                let total = s.webbing_mm();
                remesh(&mut s, le, &a, &b, &|_: &V3| true);
                let case = format!("ends {first} / {last}: {:?}", s.l0);
                assert!((s.webbing_mm() - total).abs() < 1e-9, "{case}");
                assert_eq!(s.nodes.len() + 1, s.l0.len(), "{case}");
                assert!(s.l0.iter().all(|&l| l >= MERGE_BELOW * le - 1e-9), "{case}");
                for end in [s.l0[0], s.l0[s.l0.len() - 1]] {
                    assert!(end <= SPLIT_ABOVE * le + 1e-9, "{case}");
                }
                // the nodes lie on the straight belt at the webbing's arc length
                let mut x = 0.0;
                for (n, l) in s.nodes.iter().zip(&s.l0) {
                    x += l;
                    assert!((n.x - x).abs() < 1e-9, "{case}");
                }
            }
        }
    }

    #[test]
    fn a_split_node_is_placed_clear_keeping_the_strain_or_not_made() {
        let le = 10.0;
        let (a, b) = (point(V3::zeros()), point(V3::new(40.0, 0.0, 0.0)));
        let span = || {
            let mut s = mesh_polyline(&[a.position_mm, V3::new(20.0, 0.0, 0.0)], le);
            // the last element, from the node at 10 mm to b at 40 mm, holds 29 mm of webbing
            s.l0 = vec![10.0, 29.0];
            s
        };
        // the midpoint (25 mm) and what is near it is in contact: the nearest clear point
        let mut s = span();
        remesh(&mut s, le, &a, &b, &|x: &V3| x.x > 29.0 || x.x < 20.0);
        let x = s.nodes[1].x;
        assert!(x > 29.0 && x < 31.0, "{x}");
        assert!((s.l0[1] + s.l0[2] - 29.0).abs() < 1e-12);
        let strain = |e: usize, from: f64, to: f64| (to - from) / s.l0[e];
        assert!((strain(1, 10.0, x) - strain(2, x, 40.0)).abs() < 1e-12);
        assert!(s.l0[2] >= SPLIT_PART_MIN * le);
        // in contact all along: no node this step
        let mut s = span();
        remesh(&mut s, le, &a, &b, &|_: &V3| false);
        assert_eq!((s.nodes.len(), s.l0.clone()), (1, vec![10.0, 29.0]));
        // clear: the midpoint, as before
        let mut s = span();
        remesh(&mut s, le, &a, &b, &|_: &V3| true);
        assert_eq!((s.nodes[1].x, s.l0.clone()), (25.0, vec![10.0, 14.5, 14.5]));
    }
}
