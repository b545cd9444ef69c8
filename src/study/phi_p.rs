//! The Morris & Mitchell (1995) space-filling criterion phi_p and the minimum distance, for
//! mixed continuous/categorical points.
//!
//! Categorical coordinates contribute 0 to a distance if the two levels are equal and 1 if
//! they differ (a unit-cube edge), which makes the criterion mixed-variable: Euclidean
//! `d^2 = sum dx^2 + #differing levels`, city-block `d = sum |dx| + #differing levels`.

use serde::{Deserialize, Serialize};

use super::unit::UnitPoint;

/// Inter-point distance used by the criterion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Metric {
    /// L2 distance.
    Euclidean,
    /// L1 (rectangular) distance.
    #[serde(rename = "cityblock")]
    CityBlock,
}

/// The metric's "raw" distance: squared distance for Euclidean, distance for city-block
/// (the sampler works on this to avoid square roots).
pub(crate) fn raw_distance(a: &UnitPoint, b: &UnitPoint, metric: Metric) -> f64 {
    let mismatches = a
        .levels
        .iter()
        .zip(&b.levels)
        .filter(|(x, y)| x != y)
        .count() as f64;
    let cont: f64 = match metric {
        Metric::Euclidean => a
            .continuous
            .iter()
            .zip(&b.continuous)
            .map(|(x, y)| (x - y) * (x - y))
            .sum(),
        Metric::CityBlock => a
            .continuous
            .iter()
            .zip(&b.continuous)
            .map(|(x, y)| (x - y).abs())
            .sum(),
    };
    cont + mismatches
}

/// Distance between two points under `metric` (categorical mismatch counts 1).
pub fn distance(a: &UnitPoint, b: &UnitPoint, metric: Metric) -> f64 {
    let raw = raw_distance(a, b, metric);
    match metric {
        Metric::Euclidean => raw.sqrt(),
        Metric::CityBlock => raw,
    }
}

/// All pairwise distances, sorted ascending.
fn sorted_distances(points: &[UnitPoint], metric: Metric) -> Vec<f64> {
    let mut d = Vec::with_capacity(points.len() * points.len().saturating_sub(1) / 2);
    for i in 0..points.len() {
        for j in i + 1..points.len() {
            d.push(distance(&points[i], &points[j], metric));
        }
    }
    d.sort_by(f64::total_cmp);
    d
}

/// phi_p = (sum over distinct distances d_i of J_i * d_i^-p)^(1/p), J_i the number of pairs
/// at distance d_i (Morris & Mitchell 1995; facts.md). Smaller is more space-filling; as p
/// grows it ranks designs by their minimum distance. Computed scaled by the minimum distance
/// so that large p does not overflow; `inf` if two points coincide, 0 for fewer than 2 points.
pub fn phi_p(points: &[UnitPoint], p: f64, metric: Metric) -> f64 {
    let d = sorted_distances(points, metric);
    let Some(&d_min) = d.first() else {
        return 0.0;
    };
    if d_min <= 0.0 {
        return f64::INFINITY;
    }
    // Group equal distances: (d_i, J_i).
    let mut sum = 0.0;
    let mut k = 0;
    while k < d.len() {
        let di = d[k];
        let mut j = 0usize;
        while k < d.len() && d[k] == di {
            j += 1;
            k += 1;
        }
        sum += j as f64 * (di / d_min).powf(-p);
    }
    sum.powf(1.0 / p) / d_min
}

/// Smallest pairwise distance (`inf` for fewer than 2 points).
pub fn min_distance(points: &[UnitPoint], metric: Metric) -> f64 {
    sorted_distances(points, metric)
        .first()
        .copied()
        .unwrap_or(f64::INFINITY)
}

/// Centred L2 discrepancy of the points' continuous coordinates (Hickernell 1998), squared,
/// as scipy's `qmc.discrepancy(method="CD")` reports it: `(13/12)^d - 2/n sum_i prod_k (1 +
/// |z_ik|/2 - z_ik^2/2) + 1/n^2 sum_ij prod_k (1 + |z_ik|/2 + |z_jk|/2 - |x_ik - x_jk|/2)`,
/// `z = x - 1/2`. Smaller is more uniform; 0 for no points.
pub fn centred_l2_discrepancy(points: &[UnitPoint]) -> f64 {
    let Some(first) = points.first() else {
        return 0.0;
    };
    let n = points.len() as f64;
    let d = first.continuous.len() as i32;
    let single: f64 = points
        .iter()
        .map(|p| {
            p.continuous
                .iter()
                .map(|&a| {
                    let z = (a - 0.5).abs();
                    1.0 + 0.5 * z - 0.5 * z * z
                })
                .product::<f64>()
        })
        .sum();
    let mut pair = 0.0;
    for p in points {
        for q in points {
            pair += p
                .continuous
                .iter()
                .zip(&q.continuous)
                .map(|(&a, &b)| {
                    1.0 + 0.5 * (a - 0.5).abs() + 0.5 * (b - 0.5).abs() - 0.5 * (a - b).abs()
                })
                .product::<f64>();
        }
    }
    (13.0f64 / 12.0).powi(d) - 2.0 / n * single + pair / (n * n)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pt(c: &[f64], l: &[u32]) -> UnitPoint {
        UnitPoint {
            continuous: c.to_vec(),
            levels: l.to_vec(),
        }
    }

    #[test]
    fn categorical_mismatch_counts_one() {
        let a = pt(&[0.0, 0.0], &[0, 1]);
        let b = pt(&[0.3, 0.4], &[0, 2]);
        assert!((distance(&a, &b, Metric::Euclidean) - (0.25f64 + 1.0).sqrt()).abs() < 1e-15);
        assert!((distance(&a, &b, Metric::CityBlock) - 1.7).abs() < 1e-15);
    }

    #[test]
    fn equal_distances_grouped_equal_the_pair_sum() {
        // Unit square corners: 4 pairs at 1, 2 at sqrt 2.
        let pts: Vec<_> = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]
            .iter()
            .map(|c| pt(c, &[]))
            .collect();
        let expect = (4.0 + 2.0 * 2f64.powf(-1.0)).powf(1.0 / 2.0);
        assert!((phi_p(&pts, 2.0, Metric::Euclidean) - expect).abs() < 1e-14);
    }

    #[test]
    fn centred_l2_discrepancy_matches_scipy() {
        // scipy.stats.qmc.discrepancy(x, method="CD") of these four points (scipy 1.x).
        let x = [
            [0.1, 0.7, 0.35],
            [0.9, 0.2, 0.55],
            [0.4, 0.95, 0.05],
            [0.6, 0.45, 0.8],
        ];
        let pts: Vec<_> = x.iter().map(|c| pt(c, &[])).collect();
        assert!((centred_l2_discrepancy(&pts) - 0.06358620500578649).abs() < 1e-15);
        // Two points (0, 1) in 1-D: 13/12 - (2/2)(1.125 + 1.125) + (1.5 + 1.5 + 2 * 1) / 4.
        let two = [pt(&[0.0], &[]), pt(&[1.0], &[])];
        assert!((centred_l2_discrepancy(&two) - 1.0 / 12.0).abs() < 1e-15);
    }

    #[test]
    fn coincident_points_give_infinity() {
        let pts = vec![pt(&[0.5], &[]), pt(&[0.5], &[])];
        assert_eq!(phi_p(&pts, 10.0, Metric::Euclidean), f64::INFINITY);
    }
}
