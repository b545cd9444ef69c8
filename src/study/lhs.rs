//! Plain random Latin hypercubes: the sampler's starting design and the baseline it must beat.

use super::error::StudyError;
use super::estimates::RuleSettings;
use super::params::ParamSpace;
use super::rules::Realizer;
use super::unit::{ContinuousCoord, UnitPoint};
use crate::rng::Rng;

/// A random LHS of `n` points: each continuous column holds one value in each of the `n`
/// strata `[k/n, (k+1)/n)` (uniform inside it), each categorical column holds the levels
/// as evenly as possible (`i mod k`, shuffled).
pub fn latin_hypercube(
    n: usize,
    continuous_dims: usize,
    level_counts: &[usize],
    rng: &mut Rng,
) -> Vec<UnitPoint> {
    let mut points = vec![
        UnitPoint {
            continuous: vec![0.0; continuous_dims],
            levels: vec![0; level_counts.len()],
        };
        n
    ];
    let mut perm: Vec<usize> = (0..n).collect();
    for c in 0..continuous_dims {
        rng.shuffle(&mut perm);
        for (p, &k) in points.iter_mut().zip(&perm) {
            p.continuous[c] = ((k as f64 + rng.next_f64()) / n as f64).min(1.0);
        }
    }
    for (c, &k) in level_counts.iter().enumerate() {
        let mut col: Vec<u32> = (0..n).map(|i| (i % k.max(1)) as u32).collect();
        rng.shuffle(&mut col);
        for (p, l) in points.iter_mut().zip(col) {
            p.levels[c] = l;
        }
    }
    points
}

/// A random LHS of `n` study points for `space` (seeded; the comparison baseline).
pub fn random_lhs(
    space: &ParamSpace,
    rules: &RuleSettings,
    n: usize,
    seed: u64,
) -> Result<Vec<UnitPoint>, StudyError> {
    let realizer = Realizer::new(space, rules)?;
    let mut rng = Rng::new(seed);
    Ok(latin_hypercube(
        n,
        ContinuousCoord::COUNT,
        &realizer.level_counts(),
        &mut rng,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_stratum_holds_exactly_one_value() {
        let mut rng = Rng::new(3);
        let n = 17;
        let pts = latin_hypercube(n, 4, &[3, 2], &mut rng);
        for c in 0..4 {
            let mut strata: Vec<usize> = pts
                .iter()
                .map(|p| (p.continuous[c] * n as f64) as usize)
                .collect();
            strata.sort();
            assert_eq!(strata, (0..n).collect::<Vec<_>>());
        }
        let ones = pts.iter().filter(|p| p.levels[1] == 1).count();
        assert_eq!(ones, 8);
        let twos = pts.iter().filter(|p| p.levels[0] == 2).count();
        assert_eq!(twos, 5);
    }
}
