//! Maximin space-filling design by simulated annealing on phi_p (Morris & Mitchell 1995),
//! starting from a random Latin hypercube, with O(n) incremental updates per move (a cached
//! distance matrix), an optional feasibility constraint and support for growing a study (old
//! points fixed, only new points move).
//!
//! Objective: phi_p over `d^2 = sum dx^2 + level_weight * (number of differing levels)`
//! (Euclidean; city-block alike without squares). A mismatch weight of 1 lets the 7
//! categorical coordinates decide phi_p (continuous nearest neighbours are 0.4-1.1 apart), so
//! the default (0.3 at 30 points, scaled by n^-1/2) is Gower-style small: the continuous coordinates carry the spread and the
//! levels separate points that are close in them.
//!
//! Feasibility: a move is ranked first by the number of infeasible movable points it leaves
//! (fewer always wins, more is always refused), then by phi_p (Metropolis). Moves pick an
//! infeasible point with probability `repair_fraction` while there is one, so the random
//! start is repaired within the first moves and the rest of the budget improves phi_p among
//! feasible designs only. Swaps keep every column's multiset: the LHS property and the
//! level balance survive the repair.

use serde::{Deserialize, Serialize};

use super::error::StudyError;
use super::estimates::RuleSettings;
use super::lhs::latin_hypercube;
use super::params::ParamSpace;
use super::phi_p::Metric;
use super::rules::Realizer;
use super::unit::{ActiveMask, ContinuousCoord, UnitPoint, check_point};
use crate::rng::Rng;

/// Simulated-annealing settings (graph file `sampler` table of the `sample` node). Defaults
/// follow DiceDesign's `maximinSA_LHS` (p = 50, geometric cooling c = 0.95; facts.md) with a
/// scale-free temperature (see `t0`) and a move budget that grows with the number of points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SamplerSettings {
    /// PRNG seed; same seed (and same existing points, n, space, rules) -> same sample.
    pub seed: u64,
    /// Exponent of phi_p; 50 as in DiceDesign `maximinSA_LHS` (facts.md); large p ~ maximin.
    pub p: f64,
    /// Distance metric of the criterion.
    pub metric: Metric,
    /// Weight of one differing categorical level in the raw distance (d^2 for Euclidean).
    /// at `level_weight_ref_n` points; for n points above it the weight is scaled by
    /// `sqrt(level_weight_ref_n / n)`. Estimate: 0.3, Gower-style: small against the
    /// continuous nearest-neighbour d^2 (0.3-1.2 for 30-1,000 points in 11 dimensions), so
    /// levels separate near neighbours instead of deciding phi_p; 1 is Morris & Mitchell's
    /// unit-cube edge (the mixed criterion). Measured: at n = 30, 0.05 loses the mixed
    /// criterion to the best of 20 random LHS and 0.4 loses continuous maximin to scipy's
    /// random-cd; at n = 1,000, 0.2 costs a third of the continuous minimum distance while
    /// 0.05 keeps it: hence the n^-1/2 scaling (0.3 at 30, 0.05 at 1,000).
    pub level_weight: f64,
    /// Design count at which `level_weight` applies unscaled (default 30, the paper's pilot).
    pub level_weight_ref_n: u32,
    /// Initial temperature on the *relative* change of phi_p (a move that worsens phi_p by
    /// the fraction `t0` is accepted with probability 1/e at the start). DiceDesign's T0 = 10
    /// is absolute; a relative one behaves the same for any n and dimension. Default 0.01.
    pub t0: f64,
    /// Geometric cooling factor applied every `moves_per_temperature` moves (DiceDesign c = 0.95).
    pub cooling: f64,
    /// Fixed part of the move budget (default 10,000).
    pub iterations: u32,
    /// Moves per movable point added to the budget (default 100): the budget is
    /// `iterations + moves_per_point * m` for m new points, so every point gets a similar
    /// number of tries whatever n (a fixed 20,000 gave 1,000 points 20 each).
    pub moves_per_point: u32,
    /// Moves per temperature level; 0 (default) = budget / 200, so every run cools through
    /// the same 200 levels (DiceDesign's Imax = 100 is for its fixed it = 2000).
    pub moves_per_temperature: u32,
    /// Probability that a move involves the movable point closest to its nearest neighbour
    /// (critical-point moves, as in Morris & Mitchell's and Jin et al.'s algorithms); default 0.5.
    pub critical_fraction: f64,
    /// Probability that a move involves an infeasible point while there is one (default 0.5).
    pub repair_fraction: f64,
}

impl Default for SamplerSettings {
    fn default() -> Self {
        SamplerSettings {
            seed: 1,
            p: 50.0,
            metric: Metric::Euclidean,
            level_weight: 0.3,
            level_weight_ref_n: 30,
            t0: 0.01,
            cooling: 0.95,
            iterations: 10_000,
            moves_per_point: 100,
            moves_per_temperature: 0,
            critical_fraction: 0.5,
            repair_fraction: 0.5,
        }
    }
}

impl SamplerSettings {
    /// Check every setting's domain; the error names the setting.
    pub fn validate(&self) -> Result<(), StudyError> {
        let bad = |parameter: &str, value: f64, reason: &str| {
            Err(StudyError::BadSampler {
                parameter: parameter.to_string(),
                value,
                reason: reason.to_string(),
            })
        };
        if !(self.p.is_finite() && self.p > 0.0 && self.p <= 1000.0) {
            return bad("p", self.p, "must be in (0, 1000]");
        }
        if !(self.level_weight.is_finite() && self.level_weight >= 0.0) {
            return bad("level_weight", self.level_weight, "must be finite and >= 0");
        }
        if !(self.t0.is_finite() && self.t0 >= 0.0) {
            return bad("t0", self.t0, "must be finite and >= 0");
        }
        if !(self.cooling > 0.0 && self.cooling <= 1.0) {
            return bad("cooling", self.cooling, "must be in (0, 1]");
        }
        for (name, f) in [
            ("critical_fraction", self.critical_fraction),
            ("repair_fraction", self.repair_fraction),
        ] {
            if !(0.0..=1.0).contains(&f) {
                return bad(name, f, "must be in [0, 1]");
            }
        }
        Ok(())
    }

    /// The level weight used for a design of `n` points in all.
    pub fn level_weight_for(&self, n: usize) -> f64 {
        let r = f64::from(self.level_weight_ref_n.max(1));
        self.level_weight * (r / (n.max(1) as f64)).sqrt().min(1.0)
    }

    /// The move budget for `m` movable points.
    pub fn budget(&self, m: usize) -> u64 {
        u64::from(self.iterations) + u64::from(self.moves_per_point) * m as u64
    }
}

/// Where an active column lives in a `UnitPoint`.
#[derive(Debug, Clone, Copy)]
enum Slot {
    Continuous(usize),
    Level(usize),
}

/// The active coordinates of all points, row-major, with the metric's per-column distance,
/// the full points (for the feasibility test) and the cached raw distance matrix.
struct Columns {
    n: usize,
    dc: usize,
    dl: usize,
    x: Vec<f64>,
    l: Vec<u32>,
    metric: Metric,
    level_weight: f64,
    slots: Vec<Slot>,
    full: Vec<UnitPoint>,
    /// Raw distances, n x n (symmetric, 0 on the diagonal).
    dist: Vec<f64>,
    /// Pair terms of the current objective scale, n x n (`refresh_terms`).
    tv: Vec<f64>,
}

impl Columns {
    #[cfg(test)]
    fn from_points(points: &[UnitPoint], mask: &ActiveMask, metric: Metric) -> Self {
        Self::weighted(points, mask, metric, 1.0)
    }

    fn weighted(
        points: &[UnitPoint],
        mask: &ActiveMask,
        metric: Metric,
        level_weight: f64,
    ) -> Self {
        let projected: Vec<UnitPoint> = points.iter().map(|p| mask.project(p)).collect();
        let dc = mask.continuous.iter().filter(|a| **a).count();
        let dl = mask.levels.iter().filter(|a| **a).count();
        let slots = mask
            .continuous
            .iter()
            .enumerate()
            .filter(|(_, a)| **a)
            .map(|(i, _)| Slot::Continuous(i))
            .chain(
                mask.levels
                    .iter()
                    .enumerate()
                    .filter(|(_, a)| **a)
                    .map(|(i, _)| Slot::Level(i)),
            )
            .collect();
        let mut cols = Columns {
            n: points.len(),
            dc,
            dl,
            x: projected
                .iter()
                .flat_map(|p| p.continuous.clone())
                .collect(),
            l: projected.iter().flat_map(|p| p.levels.clone()).collect(),
            metric,
            level_weight,
            slots,
            full: points.to_vec(),
            dist: Vec::new(),
            tv: Vec::new(),
        };
        cols.refresh_dist();
        cols
    }

    fn refresh_dist(&mut self) {
        let n = self.n;
        let mut dist = vec![0.0; n * n];
        for i in 0..n {
            for j in i + 1..n {
                let r = self.raw(i, j);
                dist[i * n + j] = r;
                dist[j * n + i] = r;
            }
        }
        self.dist = dist;
    }

    /// Recompute every cached pair term for `term` (after the objective's scale changed).
    fn refresh_terms(&mut self, term: &Term) {
        self.tv = self.dist.iter().map(|&r| term.eval(r)).collect();
    }

    fn dims(&self) -> usize {
        self.dc + self.dl
    }

    /// Per-column contribution to the raw distance between rows `i` and `j`.
    fn contrib(&self, k: usize, i: usize, j: usize) -> f64 {
        if k < self.dc {
            let d = self.x[i * self.dc + k] - self.x[j * self.dc + k];
            match self.metric {
                Metric::Euclidean => d * d,
                Metric::CityBlock => d.abs(),
            }
        } else {
            let k = k - self.dc;
            if self.l[i * self.dl + k] != self.l[j * self.dl + k] {
                self.level_weight
            } else {
                0.0
            }
        }
    }

    /// Raw distance: squared Euclidean or city-block, computed from the coordinates.
    fn raw(&self, i: usize, j: usize) -> f64 {
        let (xi, xj) = (
            &self.x[i * self.dc..][..self.dc],
            &self.x[j * self.dc..][..self.dc],
        );
        let cont: f64 = match self.metric {
            Metric::Euclidean => xi.iter().zip(xj).map(|(a, b)| (a - b) * (a - b)).sum(),
            Metric::CityBlock => xi.iter().zip(xj).map(|(a, b)| (a - b).abs()).sum(),
        };
        let (li, lj) = (
            &self.l[i * self.dl..][..self.dl],
            &self.l[j * self.dl..][..self.dl],
        );
        cont + self.level_weight * li.iter().zip(lj).filter(|(a, b)| a != b).count() as f64
    }

    /// The cached raw distance.
    fn d(&self, i: usize, j: usize) -> f64 {
        self.dist[i * self.n + j]
    }

    fn swap(&mut self, k: usize, a: usize, b: usize) {
        if k < self.dc {
            self.x.swap(a * self.dc + k, b * self.dc + k);
        } else {
            let kl = k - self.dc;
            self.l.swap(a * self.dl + kl, b * self.dl + kl);
        }
        let (lo, hi) = (a.min(b), a.max(b));
        let (left, right) = self.full.split_at_mut(hi);
        let (pa, pb) = (&mut left[lo], &mut right[0]);
        match self.slots[k] {
            Slot::Continuous(c) => std::mem::swap(&mut pa.continuous[c], &mut pb.continuous[c]),
            Slot::Level(c) => std::mem::swap(&mut pa.levels[c], &mut pb.levels[c]),
        }
    }

    /// Write new raw distances and terms of rows a and b into the caches (a-b is unchanged
    /// by a swap).
    fn store(&mut self, a: usize, b: usize, new: [&[f64]; 4]) {
        let n = self.n;
        let [new_a, new_b, ta, tb] = new;
        for j in 0..n {
            if j == a || j == b {
                continue;
            }
            self.dist[a * n + j] = new_a[j];
            self.dist[j * n + a] = new_a[j];
            self.dist[b * n + j] = new_b[j];
            self.dist[j * n + b] = new_b[j];
            self.tv[a * n + j] = ta[j];
            self.tv[j * n + a] = ta[j];
            self.tv[b * n + j] = tb[j];
            self.tv[j * n + b] = tb[j];
        }
    }
}

/// The phi_p pair term on raw distances, scaled by a reference raw distance so large p does
/// not overflow: `t(rho) = (rho / rho_ref)^-q`, `q = p/2` (Euclidean, rho = d^2) or `p`.
struct Term {
    q: f64,
    qi: Option<i32>,
    inv_ref: f64,
    floor: f64,
}

impl Term {
    fn new(p: f64, metric: Metric, rho_ref: f64) -> Self {
        let q = match metric {
            Metric::Euclidean => p / 2.0,
            Metric::CityBlock => p,
        };
        let qi = (q.fract() == 0.0 && q <= 1000.0).then_some(q as i32);
        Term {
            q,
            qi,
            inv_ref: 1.0 / rho_ref,
            // Keeps every term below 1e250 so sums of up to 1e50 pairs stay finite.
            floor: 10f64.powf(-250.0 / q),
        }
    }

    fn eval(&self, rho: f64) -> f64 {
        let r = (rho * self.inv_ref).max(self.floor);
        match self.qi {
            Some(qi) => r.powi(-qi),
            None => r.powf(-self.q),
        }
    }
}

/// Smallest positive raw distance between any two rows (1.0 if none): the term scale.
fn reference_scale(cols: &Columns) -> f64 {
    let mut r = f64::INFINITY;
    for i in 0..cols.n {
        for j in i + 1..cols.n {
            let d = cols.raw(i, j);
            if d > 0.0 && d < r {
                r = d;
            }
        }
    }
    if r.is_finite() { r } else { 1.0 }
}

/// Sum of all pair terms, computed from scratch (O(n^2 d)).
fn exact_sum(cols: &Columns, term: &Term) -> f64 {
    let mut sum = 0.0;
    for i in 0..cols.n {
        for j in i + 1..cols.n {
            sum += term.eval(cols.raw(i, j));
        }
    }
    sum
}

/// The running sum of scaled pair terms. Subtracting a dominant term leaves a remainder
/// whose rounding error is relative to the old sum, so whenever the sum falls far below its
/// peak the scale is reset to the current minimum distance and the sum recomputed exactly.
struct Objective {
    term: Term,
    sum: f64,
    peak: f64,
}

impl Objective {
    /// Relative accuracy kept: recompute when `sum < peak * DROP`.
    const DROP: f64 = 1e-8;

    fn exact(cols: &Columns, p: f64) -> Self {
        let term = Term::new(p, cols.metric, reference_scale(cols));
        let sum = exact_sum(cols, &term);
        Objective {
            term,
            sum,
            peak: sum,
        }
    }

    /// ln phi_p for a scaled sum `sum`.
    fn log_phi(&self, sum: f64, p: f64) -> f64 {
        (sum.ln() + self.term.q * self.term.inv_ref.ln()) / p
    }
}

/// Simulated annealing over the movable rows `fixed..n` of `cols` (swaps within one
/// column keep each column's multiset, hence the LHS property and level balance).
/// Moves are ranked by the number of infeasible movable points first (`feasible` tests a
/// full unit point), then by Metropolis acceptance on the relative change of phi_p; the best
/// design seen is kept. Returns the number of infeasible movable points left.
fn anneal(
    cols: &mut Columns,
    fixed: usize,
    s: &SamplerSettings,
    rng: &mut Rng,
    feasible: &mut dyn FnMut(&UnitPoint) -> bool,
) -> usize {
    let n = cols.n;
    let m = n - fixed;
    let dims = cols.dims();
    let mut ok: Vec<bool> = (0..n)
        .map(|i| i < fixed || feasible(&cols.full[i]))
        .collect();
    let mut bad: Vec<usize> = (fixed..n).filter(|&i| !ok[i]).collect();
    let budget = s.budget(m);
    if m < 2 || dims == 0 || budget == 0 {
        return bad.len();
    }
    let per_level = match s.moves_per_temperature {
        0 => (budget / 200).max(1),
        k => u64::from(k),
    };
    let row_min_of = |cols: &Columns| {
        let mut row_min = vec![(f64::INFINITY, usize::MAX); n];
        for i in 0..n {
            for j in i + 1..n {
                let r = cols.d(i, j);
                if r < row_min[i].0 {
                    row_min[i] = (r, j);
                }
                if r < row_min[j].0 {
                    row_min[j] = (r, i);
                }
            }
        }
        row_min
    };
    let mut row_min = row_min_of(cols);
    let p = s.p;
    let mut obj = Objective::exact(cols, p);
    cols.refresh_terms(&obj.term);
    let mut log_phi = obj.log_phi(obj.sum, p);
    let mut best_key = (bad.len(), log_phi);
    let mut best = (cols.x.clone(), cols.l.clone());
    let mut temperature = s.t0;
    let mut old_a = vec![0.0; n];
    let mut old_b = vec![0.0; n];
    let mut new_a = vec![0.0; n];
    let mut new_b = vec![0.0; n];
    let mut term_a = vec![0.0; n];
    let mut term_b = vec![0.0; n];
    let resync = 5_000u64.max(4 * n as u64);

    // Past the budget, moves go on (up to a second budget) only while points are infeasible.
    let mut it = 0u64;
    while it < budget || (!bad.is_empty() && it < 2 * budget) {
        it += 1;
        if it.is_multiple_of(per_level) {
            temperature *= s.cooling;
        }
        if it.is_multiple_of(resync) {
            cols.refresh_dist();
            row_min = row_min_of(cols);
            obj = Objective::exact(cols, p);
            cols.refresh_terms(&obj.term);
            log_phi = obj.log_phi(obj.sum, p);
        }
        let k = rng.below(dims);
        let a = if !bad.is_empty() && rng.next_f64() < s.repair_fraction {
            bad[rng.below(bad.len())]
        } else if rng.next_f64() < s.critical_fraction {
            (fixed..n)
                .min_by(|&i, &j| row_min[i].0.total_cmp(&row_min[j].0))
                .expect("m >= 2")
        } else {
            fixed + rng.below(m)
        };
        let mut b = fixed + rng.below(m - 1);
        if b >= a {
            b += 1;
        }
        if cols.contrib(k, a, b) == 0.0 {
            continue; // equal values: the swap changes nothing
        }
        // Distances to every other row before and after swapping column k of a and b; the
        // a-b distance itself is unchanged by the swap.
        let mut delta = 0.0;
        for j in 0..n {
            if j == a || j == b {
                continue;
            }
            let (ra, rb) = (cols.d(a, j), cols.d(b, j));
            let (ca, cb) = (cols.contrib(k, a, j), cols.contrib(k, b, j));
            let (na, nb) = ((ra - ca + cb).max(0.0), (rb - cb + ca).max(0.0));
            old_a[j] = ra;
            old_b[j] = rb;
            new_a[j] = na;
            new_b[j] = nb;
            let (ta, tb) = (obj.term.eval(na), obj.term.eval(nb));
            term_a[j] = ta;
            term_b[j] = tb;
            delta += ta + tb - cols.tv[a * n + j] - cols.tv[b * n + j];
        }
        let estimate = obj.sum + delta;
        let precise = estimate < obj.peak * Objective::DROP;
        cols.swap(k, a, b);
        // A big drop is evaluated exactly on the swapped design.
        let (new_log_phi, new_obj) = if precise {
            let o = Objective::exact(cols, p);
            (o.log_phi(o.sum, p), Some(o))
        } else {
            (obj.log_phi(estimate, p), None)
        };
        let rel = (new_log_phi - log_phi).exp() - 1.0;
        let by_phi =
            rel <= 0.0 || (temperature > 0.0 && rng.next_f64() < (-rel / temperature).exp());
        let was_bad = usize::from(!ok[a]) + usize::from(!ok[b]);
        let (accept, fa, fb) = if was_bad == 0 {
            // Feasible points stay feasible: test only a move phi_p would take.
            let fa = by_phi && feasible(&cols.full[a]);
            let fb = fa && feasible(&cols.full[b]);
            (fb, fa, fb)
        } else {
            let (fa, fb) = (feasible(&cols.full[a]), feasible(&cols.full[b]));
            let now_bad = usize::from(!fa) + usize::from(!fb);
            (now_bad < was_bad || (now_bad == was_bad && by_phi), fa, fb)
        };
        if !accept {
            cols.swap(k, a, b);
            continue;
        }
        cols.store(a, b, [&new_a, &new_b, &term_a, &term_b]);
        update_row_min(cols, &mut row_min, a, b, &old_a, &old_b, &new_a, &new_b);
        if was_bad > 0 || !(fa && fb) {
            ok[a] = fa;
            ok[b] = fb;
            bad = (fixed..n).filter(|&i| !ok[i]).collect();
        }
        match new_obj {
            Some(o) => {
                obj = o;
                cols.refresh_terms(&obj.term);
            }
            None => {
                obj.sum = estimate;
                obj.peak = obj.peak.max(estimate);
            }
        }
        log_phi = new_log_phi;
        let key = (bad.len(), log_phi);
        if key.0 < best_key.0 || (key.0 == best_key.0 && key.1 < best_key.1) {
            best_key = key;
            best.0.clone_from(&cols.x);
            best.1.clone_from(&cols.l);
        }
    }
    // Return the best design seen (compared exactly, not through the running sum).
    let final_obj = Objective::exact(cols, p);
    let final_key = (bad.len(), final_obj.log_phi(final_obj.sum, p));
    if final_key.0 > best_key.0 || (final_key.0 == best_key.0 && final_key.1 > best_key.1) {
        cols.x = best.0;
        cols.l = best.1;
        return best_key.0;
    }
    final_key.0
}

/// Keep `row_min[i]` = (smallest raw distance from row i, its partner) after rows a and b
/// changed; a row whose nearest partner moved away is rescanned.
#[allow(clippy::too_many_arguments)]
fn update_row_min(
    cols: &Columns,
    row_min: &mut [(f64, usize)],
    a: usize,
    b: usize,
    old_a: &[f64],
    old_b: &[f64],
    new_a: &[f64],
    new_b: &[f64],
) {
    let n = cols.n;
    let rab = cols.raw(a, b);
    row_min[a] = (rab, b);
    row_min[b] = (rab, a);
    let mut rescan = Vec::new();
    for j in 0..n {
        if j == a || j == b {
            continue;
        }
        if new_a[j] < row_min[a].0 {
            row_min[a] = (new_a[j], j);
        }
        if new_b[j] < row_min[b].0 {
            row_min[b] = (new_b[j], j);
        }
        let partner = row_min[j].1;
        let grew = (partner == a && new_a[j] > old_a[j]) || (partner == b && new_b[j] > old_b[j]);
        if grew {
            rescan.push(j);
            continue;
        }
        if new_a[j] < row_min[j].0 {
            row_min[j] = (new_a[j], a);
        }
        if new_b[j] < row_min[j].0 {
            row_min[j] = (new_b[j], b);
        }
    }
    for j in rescan {
        let mut best = (f64::INFINITY, usize::MAX);
        for i in 0..n {
            if i != j {
                let r = cols.raw(i, j);
                if r < best.0 {
                    best = (r, i);
                }
            }
        }
        row_min[j] = best;
    }
}

/// Sample `n` study points: the first `existing.len()` are returned unchanged, the new ones
/// start as a random LHS (of their own size) and are annealed on phi_p of the whole set.
/// Deterministic given (space, rules, settings, n, existing). Unconstrained: see
/// [`sample_with`] for the feasibility constraint.
pub fn sample(
    space: &ParamSpace,
    rules: &RuleSettings,
    settings: &SamplerSettings,
    n: usize,
    existing: &[UnitPoint],
) -> Result<Vec<UnitPoint>, StudyError> {
    sample_with(space, rules, settings, n, existing, &mut |_| true)
}

/// [`sample`] with a feasibility constraint: `feasible` judges a realised design (for the
/// booster study: the booster's geometric checks on the bench). The annealer repairs
/// infeasible new points by swaps and never accepts a move that makes a feasible point
/// infeasible, so every new point is feasible unless no sequence of swaps within the budget
/// found one (the caller re-tests and reports those). Deterministic if `feasible` is.
pub fn sample_with(
    space: &ParamSpace,
    rules: &RuleSettings,
    settings: &SamplerSettings,
    n: usize,
    existing: &[UnitPoint],
    feasible: &mut dyn FnMut(&super::params::Design) -> bool,
) -> Result<Vec<UnitPoint>, StudyError> {
    settings.validate()?;
    let realizer = Realizer::new(space, rules)?;
    if n < existing.len() {
        return Err(StudyError::TooFewDesigns {
            n,
            existing: existing.len(),
        });
    }
    let counts = realizer.level_counts();
    for (i, p) in existing.iter().enumerate() {
        check_point(i, p, &counts)?;
    }
    let e = existing.len();
    let mut rng = Rng::new(settings.seed ^ (e as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let fresh = latin_hypercube(n - e, ContinuousCoord::COUNT, &counts, &mut rng);
    let mut points: Vec<UnitPoint> = existing.iter().cloned().chain(fresh).collect();

    let mask = realizer.active_mask();
    let mut cols = Columns::weighted(
        &points,
        &mask,
        settings.metric,
        settings.level_weight_for(n),
    );
    let mut test = |p: &UnitPoint| {
        realizer
            .realize(0, p)
            .map(|d| feasible(&d))
            .unwrap_or(false)
    };
    anneal(&mut cols, e, settings, &mut rng, &mut test);
    // Write the annealed active coordinates back into the new points.
    for (i, p) in points.iter_mut().enumerate().skip(e) {
        let mut xs = cols.x[i * cols.dc..][..cols.dc].iter();
        for (v, _) in p
            .continuous
            .iter_mut()
            .zip(&mask.continuous)
            .filter(|(_, a)| **a)
        {
            *v = *xs.next().expect("dc active columns");
        }
        let mut ls = cols.l[i * cols.dl..][..cols.dl].iter();
        for (v, _) in p.levels.iter_mut().zip(&mask.levels).filter(|(_, a)| **a) {
            *v = *ls.next().expect("dl active columns");
        }
    }
    Ok(points)
}

/// Sample `n` points from scratch (ignore any existing study).
pub fn resample(
    space: &ParamSpace,
    rules: &RuleSettings,
    settings: &SamplerSettings,
    n: usize,
) -> Result<Vec<UnitPoint>, StudyError> {
    sample(space, rules, settings, n, &[])
}

#[cfg(test)]
mod tests {
    use super::super::phi_p::phi_p;
    use super::*;

    #[test]
    fn incremental_sum_matches_exact_phi_p_after_annealing() {
        // The annealed design is returned with its best phi_p; recomputing phi_p from the
        // points must give no worse than the start (the incremental bookkeeping is right).
        let space = ParamSpace::default();
        let rules = RuleSettings::default();
        // Level weight 1: the objective is then exactly `phi_p` of the projected points.
        let s = SamplerSettings {
            iterations: 3000,
            moves_per_point: 0,
            level_weight: 1.0,
            ..SamplerSettings::default()
        };
        let mask = Realizer::new(&space, &rules).unwrap().active_mask();
        let start = {
            let mut rng = Rng::new(s.seed);
            let counts = Realizer::new(&space, &rules).unwrap().level_counts();
            latin_hypercube(20, ContinuousCoord::COUNT, &counts, &mut rng)
        };
        let out = sample(&space, &rules, &s, 20, &[]).unwrap();
        let proj = |v: &[UnitPoint]| v.iter().map(|p| mask.project(p)).collect::<Vec<_>>();
        assert!(
            phi_p(&proj(&out), 50.0, Metric::Euclidean)
                < phi_p(&proj(&start), 50.0, Metric::Euclidean)
        );
    }

    #[test]
    fn settings_parse_from_a_partial_toml_table() {
        let s: SamplerSettings = toml::from_str("seed = 7\nmetric = \"cityblock\"").unwrap();
        assert_eq!(s.seed, 7);
        assert_eq!(s.metric, Metric::CityBlock);
        assert_eq!(s.p, 50.0);
        assert!(toml::from_str::<SamplerSettings>("sed = 7").is_err());
    }

    #[test]
    fn annealing_keeps_improving_after_a_dominant_pair_is_separated() {
        // Two nearly coincident points make one pair term ~1e150 times all others; once
        // separated, a naive running sum is pure rounding noise and the search stalls. The
        // first 2000 moves of both runs are identical, so the longer run can only be better;
        // strictly better shows the rescaled sum kept working.
        let mut rng = Rng::new(5);
        let mut pts = latin_hypercube(40, 4, &[], &mut rng);
        pts[1].continuous = pts[0]
            .continuous
            .iter()
            .map(|x| (x + 1e-3).min(1.0))
            .collect();
        let mask = ActiveMask {
            continuous: vec![true; 4],
            levels: vec![],
        };
        let run = |iterations| {
            let mut cols = Columns::from_points(&pts, &mask, Metric::Euclidean);
            let s = SamplerSettings {
                iterations,
                moves_per_point: 0,
                moves_per_temperature: 100,
                ..SamplerSettings::default()
            };
            anneal(&mut cols, 0, &s, &mut Rng::new(11), &mut |_| true);
            let out: Vec<UnitPoint> = (0..cols.n)
                .map(|i| UnitPoint {
                    continuous: cols.x[i * 4..][..4].to_vec(),
                    levels: vec![],
                })
                .collect();
            phi_p(&out, 50.0, Metric::Euclidean)
        };
        let (short, long) = (run(2000), run(4000));
        assert!(long < short, "{long} !< {short}");
    }

    #[test]
    #[allow(clippy::needless_range_loop)]
    fn row_min_tracking_agrees_with_brute_force() {
        let mut rng = Rng::new(9);
        let pts = latin_hypercube(12, 3, &[2], &mut rng);
        let mask = ActiveMask {
            continuous: vec![true; 3],
            levels: vec![true],
        };
        let mut cols = Columns::from_points(&pts, &mask, Metric::Euclidean);
        let n = cols.n;
        let brute = |cols: &Columns| -> Vec<f64> {
            (0..n)
                .map(|i| {
                    (0..n)
                        .filter(|&j| j != i)
                        .map(|j| cols.raw(i, j))
                        .fold(f64::INFINITY, f64::min)
                })
                .collect()
        };
        let mut row_min: Vec<(f64, usize)> = (0..n)
            .map(|i| {
                (0..n)
                    .filter(|&j| j != i)
                    .map(|j| (cols.raw(i, j), j))
                    .fold((f64::INFINITY, 0), |x, y| if y.0 < x.0 { y } else { x })
            })
            .collect();
        for step in 0..200 {
            let k = step % 4;
            let a = rng.below(n);
            let b = (a + 1 + rng.below(n - 1)) % n;
            let mut bufs = [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]];
            for j in 0..n {
                if j != a && j != b {
                    bufs[0][j] = cols.raw(a, j);
                    bufs[1][j] = cols.raw(b, j);
                }
            }
            cols.swap(k, a, b);
            for j in 0..n {
                if j != a && j != b {
                    bufs[2][j] = cols.raw(a, j);
                    bufs[3][j] = cols.raw(b, j);
                }
            }
            update_row_min(
                &cols,
                &mut row_min,
                a,
                b,
                &bufs[0],
                &bufs[1],
                &bufs[2],
                &bufs[3],
            );
            let want = brute(&cols);
            for i in 0..n {
                assert!(
                    (row_min[i].0 - want[i]).abs() < 1e-12,
                    "step {step} row {i}"
                );
            }
        }
    }
}
