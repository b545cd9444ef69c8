//! Space-filling design by simulated annealing over Latin hypercube columns, starting from a
//! random Latin hypercube, with O(n) incremental updates per move (cached distance and
//! discrepancy matrices), an optional feasibility constraint and support for growing a study
//! (old points fixed, only new points move).
//!
//! Objective (smaller is better), a weighted sum of the logarithms of three criteria:
//! - phi_p (Morris & Mitchell 1995) over the *continuous* active coordinates: the maximin
//!   spread a metamodel's inputs need (weight 1);
//! - phi_p over the continuous coordinates *and* the categorical levels, a differing level
//!   counting 1 (a unit-cube edge; the mixed criterion of `phi_p.rs`), weight
//!   `mixed_weight`;
//! - the centred L2 discrepancy (Hickernell 1998; squared, as scipy's
//!   `qmc.discrepancy(method="CD")` reports it) of the continuous coordinates, weight
//!   `discrepancy_weight`: maximin alone pushes points towards the faces of the cube.
//!
//! The earlier single criterion (one phi_p with a categorical mismatch adding a weighted
//! constant to d^2) let 7 level columns decide phi_p or, weighted down, let the continuous
//! design win at the levels' cost; separate terms let each be good. A level swap changes
//! only the mixed term, so the levels are arranged on the continuous design for free.
//!
//! Feasibility: a move is ranked first by the number of infeasible movable points it leaves
//! (fewer always wins, more is always refused), then by the objective (Metropolis). Moves
//! pick an infeasible point with probability `repair_fraction` while there is one, so the
//! random start is repaired within the first moves and the rest of the budget improves the
//! objective among feasible designs only. Swaps keep every column's multiset: the LHS
//! property and the level balance survive the repair.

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
    /// Distance metric of both phi_p criteria.
    pub metric: Metric,
    /// Weight of ln phi_p over continuous + categorical coordinates (mismatch = 1) against
    /// ln phi_p over the continuous ones (weight 1). Tuned, default 0.3: a level swap
    /// changes only this term, so the levels are arranged on the continuous design almost
    /// for free; measured at n = 30 (seed 1, default budget) 0.3 and 0.5 give the same mixed
    /// criterion (0.52) while 0.5 costs 0.3 % of continuous phi_p.
    pub mixed_weight: f64,
    /// Weight of ln CD2 (centred L2 discrepancy of the continuous coordinates, squared)
    /// against ln phi_p over the continuous ones (weight 1). Tuned, default 0.5: without it
    /// the maximin design's CD2 is 13-74 % above scipy's random-cd LHS (n = 30-1,000);
    /// measured at n = 30 and 100, 0.3 leaves CD2 2.6-4.4 % higher and phi_p 0.7-1.0 % lower
    /// than 0.5 (`scripts/bench-sampler-vs-scipy-smt.sh`).
    pub discrepancy_weight: f64,
    /// Initial temperature on the *relative* change of the objective's exponential (a move
    /// that worsens phi_p by the fraction `t0` is accepted with probability 1/e at the start).
    /// DiceDesign's T0 = 10 is absolute; a relative one behaves the same for any n and
    /// dimension. Default 0.01.
    pub t0: f64,
    /// Geometric cooling factor applied every `moves_per_temperature` moves (DiceDesign c = 0.95).
    pub cooling: f64,
    /// Fixed part of the move budget (default 10,000).
    pub iterations: u32,
    /// Moves per movable point added to the budget: the budget is `iterations +
    /// moves_per_point * m` for m new points, capped by `max_pair_updates`. Default 3,000:
    /// at n = 30 and 100 it lowers phi_p 0.6-1.5 % against 1,000 (the old fixed 20,000 gave
    /// 1,000 points 20 moves each).
    pub moves_per_point: u32,
    /// Cap on the budget's cost in pair updates, moves x points (a move costs O(n)), so a
    /// large study's run time stays bounded. Default 75e6: 250,000 moves at n = 300, 75,000
    /// at n = 1,000 (about 2-3 s of one core, constrained); the cap binds from n = 157.
    pub max_pair_updates: u64,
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
            mixed_weight: 0.3,
            discrepancy_weight: 0.5,
            t0: 0.01,
            cooling: 0.95,
            iterations: 10_000,
            moves_per_point: 3_000,
            max_pair_updates: 75_000_000,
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
        for (name, w) in [
            ("mixed_weight", self.mixed_weight),
            ("discrepancy_weight", self.discrepancy_weight),
        ] {
            if !(w.is_finite() && (0.0..=100.0).contains(&w)) {
                return bad(name, w, "must be in [0, 100]");
            }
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

    /// The move budget for `m` movable points among `n` in all.
    pub fn budget(&self, m: usize, n: usize) -> u64 {
        let want = u64::from(self.iterations) + u64::from(self.moves_per_point) * m as u64;
        want.min(self.max_pair_updates / (n.max(1) as u64))
    }
}

/// Where an active column lives in a `UnitPoint`.
#[derive(Debug, Clone, Copy)]
enum Slot {
    Continuous(usize),
    Level(usize),
}

/// Centred L2 discrepancy factor of one coordinate pair (Hickernell 1998), >= 1.
#[inline]
fn cd_pair(a: f64, b: f64) -> f64 {
    1.0 + 0.5 * (a - 0.5).abs() + 0.5 * (b - 0.5).abs() - 0.5 * (a - b).abs()
}

/// Centred L2 discrepancy factor of one coordinate, > 0.
#[inline]
fn cd_single(a: f64) -> f64 {
    let z = (a - 0.5).abs();
    1.0 + 0.5 * z - 0.5 * z * z
}

/// The active coordinates of all points, row-major, the full points (for the feasibility
/// test) and the cached n x n matrices of raw distances and discrepancy products.
struct Columns {
    n: usize,
    dc: usize,
    dl: usize,
    x: Vec<f64>,
    l: Vec<u32>,
    metric: Metric,
    slots: Vec<Slot>,
    full: Vec<UnitPoint>,
    /// Continuous raw distances (d^2 or city-block), n x n, 0 on the diagonal.
    dist: Vec<f64>,
    /// Numbers of differing levels, n x n (the mixed raw distance is `dist + mism`).
    mism: Vec<u8>,
    /// CD2 products: `g[i]` = prod_k cd_single, `h[i n + j]` = prod_k cd_pair.
    g: Vec<f64>,
    h: Vec<f64>,
}

impl Columns {
    fn new(points: &[UnitPoint], mask: &ActiveMask, metric: Metric) -> Self {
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
            slots,
            full: points.to_vec(),
            dist: Vec::new(),
            mism: Vec::new(),
            g: Vec::new(),
            h: Vec::new(),
        };
        cols.refresh();
        cols
    }

    /// Recompute every cached matrix from the coordinates.
    fn refresh(&mut self) {
        let n = self.n;
        let mut dist = vec![0.0; n * n];
        let mut mism = vec![0u8; n * n];
        let mut h = vec![0.0; n * n];
        for i in 0..n {
            for j in i..n {
                let (c, m, hij) = (self.raw(i, j), self.mismatches(i, j), self.cd_h(i, j));
                dist[i * n + j] = c;
                dist[j * n + i] = c;
                mism[i * n + j] = m as u8;
                mism[j * n + i] = m as u8;
                h[i * n + j] = hij;
                h[j * n + i] = hij;
            }
        }
        self.g = (0..n)
            .map(|i| {
                self.x[i * self.dc..][..self.dc]
                    .iter()
                    .map(|&a| cd_single(a))
                    .product()
            })
            .collect();
        self.dist = dist;
        self.mism = mism;
        self.h = h;
    }

    fn dims(&self) -> usize {
        self.dc + self.dl
    }

    /// Per-column continuous contribution of values `a`, `b` to the raw distance.
    #[inline]
    fn cont(&self, a: f64, b: f64) -> f64 {
        let d = a - b;
        match self.metric {
            Metric::Euclidean => d * d,
            Metric::CityBlock => d.abs(),
        }
    }

    /// Continuous raw distance: squared Euclidean or city-block, from the coordinates.
    fn raw(&self, i: usize, j: usize) -> f64 {
        let (xi, xj) = (
            &self.x[i * self.dc..][..self.dc],
            &self.x[j * self.dc..][..self.dc],
        );
        xi.iter().zip(xj).map(|(a, b)| self.cont(*a, *b)).sum()
    }

    /// Number of differing levels of rows i and j.
    fn mismatches(&self, i: usize, j: usize) -> f64 {
        let (li, lj) = (
            &self.l[i * self.dl..][..self.dl],
            &self.l[j * self.dl..][..self.dl],
        );
        li.iter().zip(lj).filter(|(a, b)| a != b).count() as f64
    }

    /// Mixed raw distance from the coordinates.
    fn raw_mixed(&self, i: usize, j: usize) -> f64 {
        self.raw(i, j) + self.mismatches(i, j)
    }

    /// CD2 pair product of rows i and j from the coordinates.
    fn cd_h(&self, i: usize, j: usize) -> f64 {
        let (xi, xj) = (
            &self.x[i * self.dc..][..self.dc],
            &self.x[j * self.dc..][..self.dc],
        );
        xi.iter().zip(xj).map(|(a, b)| cd_pair(*a, *b)).product()
    }

    /// The cached continuous raw distance.
    fn d(&self, i: usize, j: usize) -> f64 {
        self.dist[i * self.n + j]
    }

    /// True if swapping column k of rows a and b changes nothing.
    fn same(&self, k: usize, a: usize, b: usize) -> bool {
        if k < self.dc {
            self.x[a * self.dc + k] == self.x[b * self.dc + k]
        } else {
            let k = k - self.dc;
            self.l[a * self.dl + k] == self.l[b * self.dl + k]
        }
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

    #[inline]
    fn eval(&self, rho: f64) -> f64 {
        let r = (rho * self.inv_ref).max(self.floor);
        match self.qi {
            // p = 50 Euclidean (the default), unrolled: `powi` is a library call.
            Some(25) => {
                let r2 = r * r;
                let r4 = r2 * r2;
                let r8 = r4 * r4;
                1.0 / (r8 * r8 * r8 * r)
            }
            Some(qi) => r.powi(-qi),
            None => r.powf(-self.q),
        }
    }
}

/// The running sum of scaled phi_p pair terms of one distance. Subtracting a dominant term
/// leaves a remainder whose rounding error is relative to the old sum, so whenever the sum
/// falls far below its peak the scale is reset to the current minimum distance and the sum
/// recomputed exactly.
struct PhiSum {
    term: Term,
    sum: f64,
    peak: f64,
}

impl PhiSum {
    /// Relative accuracy kept: recompute when `sum < peak * DROP`.
    const DROP: f64 = 1e-8;

    /// From scratch (O(n^2 d)) on the raw distances `raw(i, j)`.
    fn exact(n: usize, p: f64, metric: Metric, raw: impl Fn(usize, usize) -> f64) -> Self {
        let mut r = f64::INFINITY;
        for i in 0..n {
            for j in i + 1..n {
                let d = raw(i, j);
                if d > 0.0 && d < r {
                    r = d;
                }
            }
        }
        let term = Term::new(p, metric, if r.is_finite() { r } else { 1.0 });
        let mut sum = 0.0;
        for i in 0..n {
            for j in i + 1..n {
                sum += term.eval(raw(i, j));
            }
        }
        PhiSum {
            term,
            sum,
            peak: sum,
        }
    }

    fn continuous(cols: &Columns, p: f64) -> Self {
        Self::exact(cols.n, p, cols.metric, |i, j| cols.raw(i, j))
    }

    fn mixed(cols: &Columns, p: f64) -> Self {
        Self::exact(cols.n, p, cols.metric, |i, j| cols.raw_mixed(i, j))
    }

    /// ln phi_p for a scaled sum `sum`.
    fn log_phi(&self, sum: f64, p: f64) -> f64 {
        (sum.ln() + self.term.q * self.term.inv_ref.ln()) / p
    }
}

/// Running sums of the CD2 formula: `CD2 = (13/12)^d - 2/n sum g + 1/n^2 sum h`.
struct Cd {
    c0: f64,
    sum_g: f64,
    sum_h: f64,
}

impl Cd {
    fn exact(cols: &Columns) -> Self {
        Cd {
            c0: (13.0f64 / 12.0).powi(cols.dc as i32),
            sum_g: cols.g.iter().sum(),
            sum_h: cols.h.iter().sum(),
        }
    }

    fn ln(&self, n: usize, sum_g: f64, sum_h: f64) -> f64 {
        let n = n as f64;
        (self.c0 - 2.0 / n * sum_g + sum_h / (n * n))
            .max(1e-300)
            .ln()
    }
}

/// The three criteria's running state and the objective they make.
struct Objective {
    wc: f64,
    wm: f64,
    wd: f64,
    p: f64,
    cont: PhiSum,
    mixed: PhiSum,
    cd: Cd,
}

impl Objective {
    /// From the coordinates (phi_p sums) and the caches (CD2 sums).
    fn exact(cols: &Columns, s: &SamplerSettings) -> Self {
        let has_cont = cols.dc > 0;
        Objective {
            wc: if has_cont { 1.0 } else { 0.0 },
            // With no continuous coordinate the mixed criterion is all there is.
            wm: if has_cont { s.mixed_weight } else { 1.0 },
            wd: if has_cont { s.discrepancy_weight } else { 0.0 },
            p: s.p,
            cont: PhiSum::continuous(cols, s.p),
            mixed: PhiSum::mixed(cols, s.p),
            cd: Cd::exact(cols),
        }
    }

    /// The objective for running sums (continuous, mixed, CD g, CD h).
    fn value(&self, n: usize, sc: f64, sm: f64, sg: f64, sh: f64) -> f64 {
        let mut v = 0.0;
        if self.wc > 0.0 {
            v += self.wc * self.cont.log_phi(sc, self.p);
        }
        if self.wm > 0.0 {
            v += self.wm * self.mixed.log_phi(sm, self.p);
        }
        if self.wd > 0.0 {
            v += self.wd * self.cd.ln(n, sg, sh);
        }
        v
    }

    fn current(&self, n: usize) -> f64 {
        self.value(
            n,
            self.cont.sum,
            self.mixed.sum,
            self.cd.sum_g,
            self.cd.sum_h,
        )
    }
}

/// Per-move scratch rows: the new continuous raw distances, level mismatches and CD2
/// products of rows a and b.
struct Scratch {
    new_a: Vec<f64>,
    new_b: Vec<f64>,
    mm_a: Vec<u8>,
    mm_b: Vec<u8>,
    ha: Vec<f64>,
    hb: Vec<f64>,
}

impl Scratch {
    fn new(n: usize) -> Self {
        Scratch {
            new_a: vec![0.0; n],
            new_b: vec![0.0; n],
            mm_a: vec![0; n],
            mm_b: vec![0; n],
            ha: vec![0.0; n],
            hb: vec![0.0; n],
        }
    }
}

/// The running sums after swapping column k of rows a and b (the swap not yet made), with
/// the new rows in `w`: (continuous sum, mixed sum, CD g sum, CD h sum). Pair terms are
/// evaluated from the cached raw distances, not cached themselves: every cached n x n
/// matrix costs strided column writes on each accepted move.
fn evaluate(
    cols: &Columns,
    obj: &Objective,
    k: usize,
    a: usize,
    b: usize,
    w: &mut Scratch,
) -> (f64, f64, f64, f64) {
    let n = cols.n;
    let (tc, tm) = (&obj.cont.term, &obj.mixed.term);
    let with_mixed = obj.wm > 0.0;
    let (mut dc, mut dm, mut dh) = (0.0, 0.0, 0.0);
    let mut dg = 0.0;
    let (row_a, row_b) = (&cols.dist[a * n..][..n], &cols.dist[b * n..][..n]);
    let (mis_a, mis_b) = (&cols.mism[a * n..][..n], &cols.mism[b * n..][..n]);
    if k < cols.dc {
        let (va, vb) = (cols.x[a * cols.dc + k], cols.x[b * cols.dc + k]);
        let with_cd = obj.wd > 0.0;
        let (h_a, h_b) = (&cols.h[a * n..][..n], &cols.h[b * n..][..n]);
        for j in 0..n {
            if j == a || j == b {
                continue;
            }
            let xj = cols.x[j * cols.dc + k];
            let (ca, cb) = (cols.cont(va, xj), cols.cont(vb, xj));
            let (ra, rb) = (row_a[j], row_b[j]);
            let (na, nb) = ((ra - ca + cb).max(0.0), (rb - cb + ca).max(0.0));
            w.new_a[j] = na;
            w.new_b[j] = nb;
            dc += tc.eval(na) + tc.eval(nb) - tc.eval(ra) - tc.eval(rb);
            if with_mixed {
                let (ia, ib) = (f64::from(mis_a[j]), f64::from(mis_b[j]));
                dm += tm.eval(na + ia) + tm.eval(nb + ib) - tm.eval(ra + ia) - tm.eval(rb + ib);
            }
            if with_cd {
                let r = cd_pair(vb, xj) / cd_pair(va, xj);
                let (ha, hb) = (h_a[j], h_b[j]);
                let (na, nb) = (ha * r, hb / r);
                w.ha[j] = na;
                w.hb[j] = nb;
                dh += na + nb - ha - hb;
            }
        }
        if with_cd {
            let r = cd_single(vb) / cd_single(va);
            dg = cols.g[a] * (r - 1.0) + cols.g[b] * (1.0 / r - 1.0);
            let r = cd_pair(vb, vb) / cd_pair(va, va);
            w.ha[a] = h_a[a] * r;
            w.hb[b] = h_b[b] / r;
            dh = 2.0 * dh + (w.ha[a] - h_a[a]) + (w.hb[b] - h_b[b]);
        }
    } else {
        let kl = k - cols.dc;
        let (la, lb) = (cols.l[a * cols.dl + kl], cols.l[b * cols.dl + kl]);
        for j in 0..n {
            if j == a || j == b {
                continue;
            }
            let lj = cols.l[j * cols.dl + kl];
            let (ca, cb) = (u8::from(la != lj), u8::from(lb != lj));
            let (ia, ib) = (mis_a[j], mis_b[j]);
            // Row a loses its mismatch with j in column k (ca) and takes b's (cb).
            let (na, nb) = (ia - ca + cb, ib - cb + ca);
            w.mm_a[j] = na;
            w.mm_b[j] = nb;
            if with_mixed && ca != cb {
                let (ra, rb) = (row_a[j], row_b[j]);
                dm += tm.eval(ra + f64::from(na)) + tm.eval(rb + f64::from(nb))
                    - tm.eval(ra + f64::from(ia))
                    - tm.eval(rb + f64::from(ib));
            }
        }
    }
    (
        obj.cont.sum + dc,
        obj.mixed.sum + dm,
        obj.cd.sum_g + dg,
        obj.cd.sum_h + dh,
    )
}

/// Write the new rows a and b into the caches after an accepted swap of column k (the a-b
/// entries are unchanged by a swap).
fn store(cols: &mut Columns, k: usize, a: usize, b: usize, w: &Scratch, with_cd: bool) {
    fn set<T: Copy>(m: &mut [T], n: usize, i: usize, skip: usize, row: &[T]) {
        for (j, &v) in row.iter().enumerate() {
            if j != i && j != skip {
                m[i * n + j] = v;
                m[j * n + i] = v;
            }
        }
    }
    let n = cols.n;
    if k < cols.dc {
        set(&mut cols.dist, n, a, b, &w.new_a);
        set(&mut cols.dist, n, b, a, &w.new_b);
        if with_cd {
            set(&mut cols.h, n, a, b, &w.ha);
            set(&mut cols.h, n, b, a, &w.hb);
            cols.h[a * n + a] = w.ha[a];
            cols.h[b * n + b] = w.hb[b];
            // g from the swapped coordinates (two rows, O(d)).
            for i in [a, b] {
                cols.g[i] = cols.x[i * cols.dc..][..cols.dc]
                    .iter()
                    .map(|&v| cd_single(v))
                    .product();
            }
        }
    } else {
        set(&mut cols.mism, n, a, b, &w.mm_a);
        set(&mut cols.mism, n, b, a, &w.mm_b);
    }
}

/// Simulated annealing over the movable rows `fixed..n` of `cols` (swaps within one
/// column keep each column's multiset, hence the LHS property and level balance).
/// Moves are ranked by the number of infeasible movable points first (`feasible` tests a
/// full unit point), then by Metropolis acceptance on the relative change of the
/// objective's exponential; the best design seen is kept. Returns the number of infeasible
/// movable points left.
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
    let budget = s.budget(m, n);
    if m < 2 || dims == 0 || budget == 0 {
        return bad.len();
    }
    let per_level = match s.moves_per_temperature {
        0 => (budget / 200).max(1),
        k => u64::from(k),
    };
    // Critical points by the continuous distance (none without a continuous coordinate).
    let critical = if cols.dc > 0 {
        s.critical_fraction
    } else {
        0.0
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
    let mut obj = Objective::exact(cols, s);
    let with_cd = obj.wd > 0.0;
    let mut value = obj.current(n);
    let mut best_key = (bad.len(), value);
    let mut best = (cols.x.clone(), cols.l.clone());
    let mut temperature = s.t0;
    let mut w = Scratch::new(n);
    let resync = 5_000u64.max(25 * n as u64);

    // Past the budget, moves go on (up to a second budget) only while points are infeasible.
    let mut it = 0u64;
    while it < budget || (!bad.is_empty() && it < 2 * budget) {
        it += 1;
        if it.is_multiple_of(per_level) {
            temperature *= s.cooling;
        }
        if it.is_multiple_of(resync) {
            cols.refresh();
            row_min = row_min_of(cols);
            obj = Objective::exact(cols, s);
            value = obj.current(n);
        }
        let k = rng.below(dims);
        let a = if !bad.is_empty() && rng.next_f64() < s.repair_fraction {
            bad[rng.below(bad.len())]
        } else if rng.next_f64() < critical {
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
        if cols.same(k, a, b) {
            continue; // equal values: the swap changes nothing
        }
        let (sc, sm, sg, sh) = evaluate(cols, &obj, k, a, b, &mut w);
        let precise = sc < obj.cont.peak * PhiSum::DROP || sm < obj.mixed.peak * PhiSum::DROP;
        cols.swap(k, a, b);
        // A big drop is evaluated exactly on the swapped design.
        let (new_value, new_obj) = if precise {
            let o = Objective {
                cont: PhiSum::continuous(cols, s.p),
                mixed: PhiSum::mixed(cols, s.p),
                cd: Cd {
                    c0: obj.cd.c0,
                    sum_g: sg,
                    sum_h: sh,
                },
                ..obj
            };
            (o.current(n), Some(o))
        } else {
            (obj.value(n, sc, sm, sg, sh), None)
        };
        let rel = (new_value - value).exp() - 1.0;
        let by_obj =
            rel <= 0.0 || (temperature > 0.0 && rng.next_f64() < (-rel / temperature).exp());
        let was_bad = usize::from(!ok[a]) + usize::from(!ok[b]);
        let (accept, fa, fb) = if was_bad == 0 {
            // Feasible points stay feasible: test only a move the objective would take.
            let fa = by_obj && feasible(&cols.full[a]);
            let fb = fa && feasible(&cols.full[b]);
            (fb, fa, fb)
        } else {
            let (fa, fb) = (feasible(&cols.full[a]), feasible(&cols.full[b]));
            let now_bad = usize::from(!fa) + usize::from(!fb);
            (now_bad < was_bad || (now_bad == was_bad && by_obj), fa, fb)
        };
        if !accept {
            cols.swap(k, a, b);
            continue;
        }
        // Row minima from the old cached distances and the new rows, then the caches.
        let rescan = (k < cols.dc).then(|| update_row_min(&cols.dist, n, &mut row_min, a, b, &w));
        store(cols, k, a, b, &w, with_cd);
        for j in rescan.into_iter().flatten() {
            let row = &cols.dist[j * n..][..n];
            row_min[j] = row.iter().enumerate().filter(|(i, _)| *i != j).fold(
                (f64::INFINITY, usize::MAX),
                |m, (i, &r)| {
                    if r < m.0 { (r, i) } else { m }
                },
            );
        }
        if was_bad > 0 || !(fa && fb) {
            ok[a] = fa;
            ok[b] = fb;
            bad = (fixed..n).filter(|&i| !ok[i]).collect();
        }
        match new_obj {
            Some(o) => {
                obj = o;
            }
            None => {
                obj.cont.sum = sc;
                obj.cont.peak = obj.cont.peak.max(sc);
                obj.mixed.sum = sm;
                obj.mixed.peak = obj.mixed.peak.max(sm);
                obj.cd.sum_g = sg;
                obj.cd.sum_h = sh;
            }
        }
        value = new_value;
        let key = (bad.len(), value);
        if key.0 < best_key.0 || (key.0 == best_key.0 && key.1 < best_key.1) {
            best_key = key;
            best.0.clone_from(&cols.x);
            best.1.clone_from(&cols.l);
        }
    }
    // Return the best design seen (compared exactly, not through the running sums).
    cols.refresh();
    let final_obj = Objective::exact(cols, s);
    let final_key = (bad.len(), final_obj.current(n));
    if final_key.0 > best_key.0 || (final_key.0 == best_key.0 && final_key.1 > best_key.1) {
        cols.x = best.0;
        cols.l = best.1;
        return best_key.0;
    }
    final_key.0
}

/// Update `row_min[i]` = (smallest continuous raw distance from row i, its partner) for
/// rows a and b changing from their cached distances in `mat` (n x n, not yet updated) to
/// `w.new_a`, `w.new_b`. Returns the rows whose nearest partner moved away: the caller
/// rescans them once the caches hold the new distances.
fn update_row_min(
    mat: &[f64],
    n: usize,
    row_min: &mut [(f64, usize)],
    a: usize,
    b: usize,
    w: &Scratch,
) -> Vec<usize> {
    let (new_a, new_b) = (&w.new_a, &w.new_b);
    let (old_a, old_b) = (&mat[a * n..][..n], &mat[b * n..][..n]);
    let rab = mat[a * n + b];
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
    rescan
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
    let mut cols = Columns::new(&points, &mask, settings.metric);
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
    use super::super::phi_p::{centred_l2_discrepancy as cd2, phi_p};
    use super::*;

    fn mask(dc: usize, dl: usize) -> ActiveMask {
        ActiveMask {
            continuous: vec![true; dc],
            levels: vec![true; dl],
        }
    }

    #[test]
    fn incremental_caches_and_sums_match_a_fresh_computation() {
        // Random accepted swaps through evaluate/store: every cache and running sum equals the
        // one computed from scratch on the swapped design.
        let mut rng = Rng::new(4);
        let pts = latin_hypercube(15, 4, &[2, 3], &mut rng);
        let s = SamplerSettings::default();
        let mut cols = Columns::new(&pts, &mask(4, 2), Metric::Euclidean);
        let mut obj = Objective::exact(&cols, &s);
        let mut w = Scratch::new(cols.n);
        for step in 0..300 {
            let k = rng.below(cols.dims());
            let a = rng.below(15);
            let b = (a + 1 + rng.below(14)) % 15;
            if cols.same(k, a, b) {
                continue;
            }
            let (sc, sm, sg, sh) = evaluate(&cols, &obj, k, a, b, &mut w);
            cols.swap(k, a, b);
            store(&mut cols, k, a, b, &w, true);
            // As the annealer does: a sum fallen far below its peak is recomputed exactly.
            (obj.cd.sum_g, obj.cd.sum_h) = (sg, sh);
            if sc < obj.cont.peak * PhiSum::DROP || sm < obj.mixed.peak * PhiSum::DROP {
                obj.cont = PhiSum::continuous(&cols, s.p);
                obj.mixed = PhiSum::mixed(&cols, s.p);
            } else {
                (obj.cont.sum, obj.mixed.sum) = (sc, sm);
                obj.cont.peak = obj.cont.peak.max(sc);
                obj.mixed.peak = obj.mixed.peak.max(sm);
            }
            let (sc, sm) = (obj.cont.sum, obj.mixed.sum);
            let fresh = Columns::new(&cols.full, &mask(4, 2), Metric::Euclidean);
            let close = |x: &[f64], y: &[f64]| {
                x.iter()
                    .zip(y)
                    .all(|(a, b)| (a - b).abs() <= 1e-9 * b.abs().max(1e-12))
            };
            assert!(close(&cols.dist, &fresh.dist), "step {step}: dist");
            assert_eq!(cols.mism, fresh.mism, "step {step}: mismatches");
            assert!(close(&cols.h, &fresh.h), "step {step}: cd pairs");
            assert!(close(&cols.g, &fresh.g), "step {step}: cd singles");
            let sums = |c: &Columns| {
                let o = Objective::exact(c, &s);
                (o.cd.sum_g, o.cd.sum_h)
            };
            let (eg, eh) = sums(&fresh);
            assert!(
                (sg - eg).abs() < 1e-9 && (sh - eh).abs() < 1e-9,
                "step {step}"
            );
            let want: f64 = (0..15)
                .flat_map(|i| (i + 1..15).map(move |j| (i, j)))
                .map(|(i, j)| obj.cont.term.eval(fresh.raw(i, j)))
                .sum();
            // Rounding is relative to the largest sum since the last exact evaluation.
            let tol = |want: f64, peak: f64| 1e-9 * want + 1e-12 * peak;
            assert!(
                (sc - want).abs() <= tol(want, obj.cont.peak),
                "step {step}: {sc} vs {want}"
            );
            let want: f64 = (0..15)
                .flat_map(|i| (i + 1..15).map(move |j| (i, j)))
                .map(|(i, j)| obj.mixed.term.eval(fresh.raw_mixed(i, j)))
                .sum();
            assert!(
                (sm - want).abs() <= tol(want, obj.mixed.peak),
                "step {step}: {sm} vs {want}"
            );
            // The CD2 the sums make is the textbook formula's.
            let got = (obj.cd.c0 - 2.0 / 15.0 * sg + sh / 225.0).ln();
            assert!((got - cd2(&cols.full).ln()).abs() < 1e-9, "step {step}");
        }
    }

    #[test]
    fn annealing_lowers_all_three_criteria_from_the_random_start() {
        let space = ParamSpace::default();
        let rules = RuleSettings::default();
        let s = SamplerSettings::default();
        let realizer = Realizer::new(&space, &rules).unwrap();
        let mask = realizer.active_mask();
        let start = {
            let mut rng = Rng::new(s.seed);
            latin_hypercube(
                40,
                ContinuousCoord::COUNT,
                &realizer.level_counts(),
                &mut rng,
            )
        };
        let out = sample(&space, &rules, &s, 40, &[]).unwrap();
        let proj = |v: &[UnitPoint], levels: bool| {
            v.iter()
                .map(|p| {
                    let mut q = mask.project(p);
                    if !levels {
                        q.levels.clear();
                    }
                    q
                })
                .collect::<Vec<_>>()
        };
        for levels in [false, true] {
            let (a, b) = (proj(&out, levels), proj(&start, levels));
            assert!(
                phi_p(&a, 50.0, Metric::Euclidean) < 0.9 * phi_p(&b, 50.0, Metric::Euclidean),
                "levels {levels}"
            );
        }
        assert!(cd2(&proj(&out, false)) < 0.9 * cd2(&proj(&start, false)));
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
    fn the_budget_grows_with_n_until_the_pair_update_cap() {
        let s = SamplerSettings::default();
        assert!(s.budget(100, 100) > s.budget(30, 30));
        let cap = s.max_pair_updates / 5000;
        assert_eq!(s.budget(5000, 5000), cap);
        assert!(s.budget(100, 100) < s.max_pair_updates / 100);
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
        let run = |iterations| {
            let mut cols = Columns::new(&pts, &mask(4, 0), Metric::Euclidean);
            let s = SamplerSettings {
                iterations,
                moves_per_point: 0,
                moves_per_temperature: 100,
                discrepancy_weight: 0.0,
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
        let mut cols = Columns::new(&pts, &mask(3, 1), Metric::Euclidean);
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
        let mut w = Scratch::new(n);
        for step in 0..200 {
            let k = step % 3;
            let a = rng.below(n);
            let b = (a + 1 + rng.below(n - 1)) % n;
            let before = cols.dist.clone();
            cols.swap(k, a, b);
            for j in 0..n {
                if j != a && j != b {
                    w.new_a[j] = cols.raw(a, j);
                    w.new_b[j] = cols.raw(b, j);
                }
            }
            let rescan = update_row_min(&before, n, &mut row_min, a, b, &w);
            cols.refresh();
            for j in rescan {
                row_min[j] = (0..n)
                    .filter(|&i| i != j)
                    .map(|i| (cols.raw(i, j), i))
                    .fold((f64::INFINITY, 0), |x, y| if y.0 < x.0 { y } else { x });
            }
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
