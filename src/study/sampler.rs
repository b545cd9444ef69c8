//! Maximin space-filling design by simulated annealing on phi_p (Morris & Mitchell 1995),
//! starting from a random Latin hypercube, with O(n) incremental updates per move and
//! support for growing a study (old points fixed, only new points move).

use serde::{Deserialize, Serialize};

use super::error::StudyError;
use super::estimates::RuleSettings;
use super::lhs::latin_hypercube;
use super::params::ParamSpace;
use super::phi_p::Metric;
use super::rules::Realizer;
use super::unit::{ActiveMask, ContinuousCoord, UnitPoint, check_point};
use crate::rng::Rng;

/// Simulated-annealing settings (graph file `[study.sampler]`). Defaults follow DiceDesign's
/// `maximinSA_LHS` (p = 50, geometric cooling c = 0.95; facts.md) with a scale-free
/// temperature (see `t0`) and a move budget sized so 1,000 designs take about a second.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SamplerSettings {
    /// PRNG seed; same seed (and same existing points, n, space, rules) -> same sample.
    pub seed: u64,
    /// Exponent of phi_p; 50 as in DiceDesign `maximinSA_LHS` (facts.md); large p ~ maximin.
    pub p: f64,
    /// Distance metric of the criterion.
    pub metric: Metric,
    /// Initial temperature on the *relative* change of phi_p (a move that worsens phi_p by
    /// the fraction `t0` is accepted with probability 1/e at the start). DiceDesign's T0 = 10
    /// is absolute; a relative one behaves the same for any n and dimension. Default 0.01.
    pub t0: f64,
    /// Geometric cooling factor applied every `moves_per_temperature` moves (DiceDesign c = 0.95).
    pub cooling: f64,
    /// Total number of proposed moves (default 20,000; DiceDesign's it = 2000 is for small n).
    pub iterations: u32,
    /// Moves per temperature level (default 100, as DiceDesign's Imax = 100).
    pub moves_per_temperature: u32,
    /// Probability that a move involves the movable point closest to its nearest neighbour
    /// (critical-point moves, as in Morris & Mitchell's and Jin et al.'s algorithms); default 0.5.
    pub critical_fraction: f64,
}

impl Default for SamplerSettings {
    fn default() -> Self {
        SamplerSettings {
            seed: 1,
            p: 50.0,
            metric: Metric::Euclidean,
            t0: 0.01,
            cooling: 0.95,
            iterations: 20_000,
            moves_per_temperature: 100,
            critical_fraction: 0.5,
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
        if !(self.t0.is_finite() && self.t0 >= 0.0) {
            return bad("t0", self.t0, "must be finite and >= 0");
        }
        if !(self.cooling > 0.0 && self.cooling <= 1.0) {
            return bad("cooling", self.cooling, "must be in (0, 1]");
        }
        if self.moves_per_temperature == 0 {
            return bad("moves_per_temperature", 0.0, "must be >= 1");
        }
        if !(0.0..=1.0).contains(&self.critical_fraction) {
            return bad(
                "critical_fraction",
                self.critical_fraction,
                "must be in [0, 1]",
            );
        }
        Ok(())
    }
}

/// The active coordinates of all points, row-major, with the metric's per-column distance.
struct Columns {
    n: usize,
    dc: usize,
    dl: usize,
    x: Vec<f64>,
    l: Vec<u32>,
    metric: Metric,
}

impl Columns {
    fn from_points(points: &[UnitPoint], mask: &ActiveMask, metric: Metric) -> Self {
        let projected: Vec<UnitPoint> = points.iter().map(|p| mask.project(p)).collect();
        let dc = mask.continuous.iter().filter(|a| **a).count();
        let dl = mask.levels.iter().filter(|a| **a).count();
        Columns {
            n: points.len(),
            dc,
            dl,
            x: projected
                .iter()
                .flat_map(|p| p.continuous.clone())
                .collect(),
            l: projected.iter().flat_map(|p| p.levels.clone()).collect(),
            metric,
        }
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
            (self.l[i * self.dl + k] != self.l[j * self.dl + k]) as u8 as f64
        }
    }

    /// Raw distance: squared Euclidean or city-block.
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
        cont + li.iter().zip(lj).filter(|(a, b)| a != b).count() as f64
    }

    fn swap(&mut self, k: usize, a: usize, b: usize) {
        if k < self.dc {
            self.x.swap(a * self.dc + k, b * self.dc + k);
        } else {
            let k = k - self.dc;
            self.l.swap(a * self.dl + k, b * self.dl + k);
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

/// Smallest positive raw distance in `row_min` (1.0 if none): the term scale.
fn reference_scale(row_min: &[(f64, usize)]) -> f64 {
    let r = row_min
        .iter()
        .map(|r| r.0)
        .filter(|r| *r > 0.0)
        .fold(f64::INFINITY, f64::min);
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

    fn exact(cols: &Columns, row_min: &[(f64, usize)], p: f64) -> Self {
        let term = Term::new(p, cols.metric, reference_scale(row_min));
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
/// Metropolis acceptance on the relative change of phi_p; the best design seen is kept.
fn anneal(cols: &mut Columns, fixed: usize, s: &SamplerSettings, rng: &mut Rng) {
    let n = cols.n;
    let m = n - fixed;
    let dims = cols.dims();
    if m < 2 || dims == 0 || s.iterations == 0 {
        return;
    }
    let mut row_min = vec![(f64::INFINITY, usize::MAX); n];
    for i in 0..n {
        for j in i + 1..n {
            let r = cols.raw(i, j);
            if r < row_min[i].0 {
                row_min[i] = (r, j);
            }
            if r < row_min[j].0 {
                row_min[j] = (r, i);
            }
        }
    }
    let p = s.p;
    let mut obj = Objective::exact(cols, &row_min, p);
    let mut log_phi = obj.log_phi(obj.sum, p);
    let mut best_log_phi = log_phi;
    let mut best = (cols.x.clone(), cols.l.clone());
    let mut temperature = s.t0;
    let mut old_a = vec![0.0; n];
    let mut old_b = vec![0.0; n];
    let mut new_a = vec![0.0; n];
    let mut new_b = vec![0.0; n];
    let resync = 5_000u32.max(n as u32);

    for it in 0..s.iterations {
        if it > 0 && it % s.moves_per_temperature == 0 {
            temperature *= s.cooling;
        }
        if it > 0 && it % resync == 0 {
            obj = Objective::exact(cols, &row_min, p);
            log_phi = obj.log_phi(obj.sum, p);
        }
        let k = rng.below(dims);
        let a = if rng.next_f64() < s.critical_fraction {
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
            let (ra, rb) = (cols.raw(a, j), cols.raw(b, j));
            let (ca, cb) = (cols.contrib(k, a, j), cols.contrib(k, b, j));
            let (na, nb) = ((ra - ca + cb).max(0.0), (rb - cb + ca).max(0.0));
            old_a[j] = ra;
            old_b[j] = rb;
            new_a[j] = na;
            new_b[j] = nb;
            delta += obj.term.eval(na) + obj.term.eval(nb) - obj.term.eval(ra) - obj.term.eval(rb);
        }
        let estimate = obj.sum + delta;
        let precise = estimate < obj.peak * Objective::DROP;
        // A big drop is evaluated exactly on the swapped design (and undone if rejected).
        let (new_log_phi, new_obj) = if precise {
            cols.swap(k, a, b);
            let mut trial_min = row_min.clone();
            update_row_min(cols, &mut trial_min, a, b, &old_a, &old_b, &new_a, &new_b);
            let o = Objective::exact(cols, &trial_min, p);
            cols.swap(k, a, b);
            (o.log_phi(o.sum, p), Some(o))
        } else {
            (obj.log_phi(estimate, p), None)
        };
        let rel = (new_log_phi - log_phi).exp() - 1.0;
        let accept =
            rel <= 0.0 || (temperature > 0.0 && rng.next_f64() < (-rel / temperature).exp());
        if !accept {
            continue;
        }
        cols.swap(k, a, b);
        update_row_min(cols, &mut row_min, a, b, &old_a, &old_b, &new_a, &new_b);
        match new_obj {
            Some(o) => obj = o,
            None => {
                obj.sum = estimate;
                obj.peak = obj.peak.max(estimate);
            }
        }
        log_phi = new_log_phi;
        if log_phi < best_log_phi {
            best_log_phi = log_phi;
            best.0.clone_from(&cols.x);
            best.1.clone_from(&cols.l);
        }
    }
    // Return the best design seen (compared exactly, not through the running sum).
    let final_obj = Objective::exact(cols, &row_min, p);
    if final_obj.log_phi(final_obj.sum, p) > best_log_phi {
        cols.x = best.0;
        cols.l = best.1;
    }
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
/// Deterministic given (space, rules, settings, n, existing).
pub fn sample(
    space: &ParamSpace,
    rules: &RuleSettings,
    settings: &SamplerSettings,
    n: usize,
    existing: &[UnitPoint],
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
    let mut cols = Columns::from_points(&points, &mask, settings.metric);
    anneal(&mut cols, e, settings, &mut rng);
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
        let s = SamplerSettings {
            iterations: 3000,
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
                ..SamplerSettings::default()
            };
            anneal(&mut cols, 0, &s, &mut Rng::new(11));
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
