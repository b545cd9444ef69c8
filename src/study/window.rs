//! Lap belt guide position windows as 2-D regions of the seatpan frame (Appendix B, Fig. A3).
//!
//! Table II makes guide positions 16 (x) and 17 (z) depend on each other: a window is a set
//! of convex polygons in `(x_mm, z_mm)`, each with its own guide angle range (the wide guide's
//! three regions). A unit pair `(u_x, u_z)` maps into the window conditionally: `u_x` over
//! the window's x extent (the union of the polygons' x projections), then `u_z` over the
//! vertical slice of the window at that x (the slices of the polygons stacked bottom to
//! top). So every sampled position lies inside the window and an LHS column of `u_x` stays
//! stratified in x.

use serde::{Deserialize, Serialize};

use super::params::Interval;

/// One convex region of a lap guide window.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LapRegion {
    /// Name shown in reports (e.g. "aft").
    pub name: String,
    /// Convex polygon, vertices `[x_mm, z_mm]` in the seatpan frame, in order (either sense).
    pub polygon_xz_mm: Vec<[f64; 2]>,
    /// Guide angle range in this region, deg; `[0, 0]` for slipring guides (no angle).
    pub angle_deg: Interval,
}

/// A lap guide position window: one or more convex regions (their union).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LapWindow {
    /// The regions, in the order `region_at` tests them.
    pub regions: Vec<LapRegion>,
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// True if `poly` (>= 3 finite vertices) is convex with non-zero area.
pub(crate) fn is_convex(poly: &[[f64; 2]]) -> bool {
    let n = poly.len();
    if n < 3 || poly.iter().flatten().any(|v| !v.is_finite()) {
        return false;
    }
    let (mut pos, mut neg) = (false, false);
    for i in 0..n {
        let c = cross(poly[i], poly[(i + 1) % n], poly[(i + 2) % n]);
        pos |= c > 1e-12;
        neg |= c < -1e-12;
    }
    pos != neg
}

/// Point in a convex polygon (boundary included, 1e-9 mm tolerance).
fn contains(poly: &[[f64; 2]], p: [f64; 2]) -> bool {
    let n = poly.len();
    let (mut pos, mut neg) = (false, false);
    for i in 0..n {
        let c = cross(poly[i], poly[(i + 1) % n], p);
        pos |= c > 1e-9;
        neg |= c < -1e-9;
    }
    !(pos && neg)
}

/// Clip a convex polygon to the half-plane `s * coord(axis) <= s * bound` (Sutherland-Hodgman).
fn clip_half(poly: &[[f64; 2]], axis: usize, bound: f64, s: f64) -> Vec<[f64; 2]> {
    let inside = |p: &[f64; 2]| s * (p[axis] - bound) <= 0.0;
    let mut out = Vec::new();
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if inside(&a) {
            out.push(a);
        }
        if inside(&a) != inside(&b) {
            let t = (bound - a[axis]) / (b[axis] - a[axis]);
            out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
        }
    }
    out
}

/// The `[z_lo, z_hi]` slice of a convex polygon at `x`, if `x` lies in its projection.
fn slice(poly: &[[f64; 2]], x: f64) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (x0, x1) = (a[0].min(b[0]), a[0].max(b[0]));
        if x < x0 - 1e-9 || x > x1 + 1e-9 {
            continue;
        }
        let z = if (b[0] - a[0]).abs() < 1e-12 {
            lo = lo.min(a[1].min(b[1]));
            hi = hi.max(a[1].max(b[1]));
            continue;
        } else {
            a[1] + (x - a[0]) / (b[0] - a[0]) * (b[1] - a[1])
        };
        lo = lo.min(z);
        hi = hi.max(z);
    }
    (lo <= hi).then_some((lo, hi))
}

/// A window clipped to the space's x/z box, ready to map unit pairs.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedWindow {
    /// Clipped polygons (empty ones dropped), with the index of their region.
    polys: Vec<(usize, Vec<[f64; 2]>)>,
    /// Disjoint x intervals of the union's projection, ascending.
    xs: Vec<Interval>,
}

impl ResolvedWindow {
    /// Clip every region of `w` to `x` x `z`; `None` if nothing is left.
    pub fn new(w: &LapWindow, x: &Interval, z: &Interval) -> Option<Self> {
        let mut polys = Vec::new();
        for (k, r) in w.regions.iter().enumerate() {
            let mut p = r.polygon_xz_mm.clone();
            p = clip_half(&p, 0, x.max, 1.0);
            p = clip_half(&p, 0, x.min, -1.0);
            p = clip_half(&p, 1, z.max, 1.0);
            p = clip_half(&p, 1, z.min, -1.0);
            if !p.is_empty() {
                polys.push((k, p));
            }
        }
        let mut proj: Vec<Interval> = polys
            .iter()
            .map(|(_, p)| {
                let lo = p.iter().map(|v| v[0]).fold(f64::INFINITY, f64::min);
                let hi = p.iter().map(|v| v[0]).fold(f64::NEG_INFINITY, f64::max);
                Interval::new(lo, hi)
            })
            .collect();
        proj.sort_by(|a, b| a.min.total_cmp(&b.min));
        let mut xs: Vec<Interval> = Vec::new();
        for iv in proj {
            match xs.last_mut() {
                Some(last) if iv.min <= last.max + 1e-9 => last.max = last.max.max(iv.max),
                _ => xs.push(iv),
            }
        }
        (!xs.is_empty()).then_some(ResolvedWindow { polys, xs })
    }

    /// Total x extent (min of the first, max of the last projection interval).
    pub fn x_extent(&self) -> Interval {
        Interval::new(self.xs[0].min, self.xs[self.xs.len() - 1].max)
    }

    /// True if some x value or some z value can vary (for the active mask): `(x, z)`.
    pub fn varies(&self) -> (bool, bool) {
        let x = self.xs.iter().map(|i| i.width()).sum::<f64>() > 0.0;
        let z = self.polys.iter().any(|(_, p)| {
            let lo = p.iter().map(|v| v[1]).fold(f64::INFINITY, f64::min);
            let hi = p.iter().map(|v| v[1]).fold(f64::NEG_INFINITY, f64::max);
            hi > lo
        });
        (x, z)
    }

    /// Region indices present after clipping.
    pub fn regions(&self) -> impl Iterator<Item = usize> + '_ {
        self.polys.iter().map(|(k, _)| *k)
    }

    /// Map `(u_x, u_z)` in [0, 1]^2 to `(x_mm, z_mm, region index)` inside the window.
    pub fn map(&self, ux: f64, uz: f64) -> (f64, f64, usize) {
        // x over the concatenated projection intervals.
        let total: f64 = self.xs.iter().map(|i| i.width()).sum();
        let mut x = self.xs[0].min;
        if total > 0.0 {
            let mut t = ux.clamp(0.0, 1.0) * total;
            for iv in &self.xs {
                x = iv.min + t.min(iv.width());
                if t <= iv.width() {
                    break;
                }
                t -= iv.width();
            }
        }
        // z over the stacked slices at x (overlaps trimmed so each z has one region).
        let mut slices: Vec<(f64, f64, usize)> = self
            .polys
            .iter()
            .filter_map(|(k, p)| slice(p, x).map(|(lo, hi)| (lo, hi, *k)))
            .collect();
        slices.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut pieces: Vec<(f64, f64, usize)> = Vec::new();
        let mut top = f64::NEG_INFINITY;
        for (lo, hi, k) in slices {
            let lo = lo.max(top);
            if hi >= lo {
                pieces.push((lo, hi, k));
                top = hi;
            }
        }
        let Some(first) = pieces.first().copied() else {
            // Unreachable: x lies in some polygon's projection.
            return (x, self.polys[0].1[0][1], self.polys[0].0);
        };
        let total: f64 = pieces.iter().map(|p| p.1 - p.0).sum();
        if total <= 0.0 {
            return (x, first.0, first.2);
        }
        let mut t = uz.clamp(0.0, 1.0) * total;
        for (lo, hi, k) in &pieces {
            if t <= hi - lo {
                return (x, lo + t, *k);
            }
            t -= hi - lo;
        }
        let last = pieces[pieces.len() - 1];
        (x, last.1, last.2)
    }
}

impl LapWindow {
    /// The first region containing `(x_mm, z_mm)`, if any.
    pub fn region_at(&self, x_mm: f64, z_mm: f64) -> Option<usize> {
        self.regions
            .iter()
            .position(|r| contains(&r.polygon_xz_mm, [x_mm, z_mm]))
    }

    /// The region's angle range containing the position (`None` outside the window).
    pub fn angle_range_at(&self, x_mm: f64, z_mm: f64) -> Option<Interval> {
        self.region_at(x_mm, z_mm)
            .map(|k| self.regions[k].angle_deg)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri() -> LapWindow {
        LapWindow {
            regions: vec![
                LapRegion {
                    name: "low".into(),
                    polygon_xz_mm: vec![[0.0, 0.0], [10.0, 0.0], [10.0, 5.0], [0.0, 10.0]],
                    angle_deg: Interval::new(0.0, 10.0),
                },
                LapRegion {
                    name: "high".into(),
                    polygon_xz_mm: vec![[0.0, 10.0], [10.0, 5.0], [10.0, 8.0], [0.0, 20.0]],
                    angle_deg: Interval::new(20.0, 30.0),
                },
            ],
        }
    }

    #[test]
    fn mapped_points_lie_in_the_window_and_their_region() {
        let w = tri();
        let r = ResolvedWindow::new(&w, &Interval::new(-5.0, 50.0), &Interval::new(-5.0, 50.0))
            .unwrap();
        assert_eq!(r.x_extent(), Interval::new(0.0, 10.0));
        for i in 0..=20 {
            for j in 0..=20 {
                let (x, z, k) = r.map(i as f64 / 20.0, j as f64 / 20.0);
                assert!(contains(&w.regions[k].polygon_xz_mm, [x, z]), "{x} {z} {k}");
            }
        }
        // u_z = 1 at x = 0 reaches the top of the high region.
        let (_, z, k) = r.map(0.0, 1.0);
        assert_eq!((z, k), (20.0, 1));
    }

    #[test]
    fn clipping_to_the_space_box_keeps_points_inside_it() {
        let r = ResolvedWindow::new(&tri(), &Interval::new(2.0, 8.0), &Interval::new(1.0, 9.0))
            .unwrap();
        for i in 0..=10 {
            let (x, z, _) = r.map(i as f64 / 10.0, 1.0 - i as f64 / 10.0);
            assert!((2.0..=8.0).contains(&x) && (1.0 - 1e-9..=9.0 + 1e-9).contains(&z));
        }
    }

    #[test]
    fn convexity_check() {
        assert!(is_convex(&tri().regions[0].polygon_xz_mm));
        assert!(!is_convex(&[
            [0.0, 0.0],
            [1.0, 0.0],
            [0.2, 0.2],
            [0.0, 1.0]
        ]));
        assert!(!is_convex(&[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]));
    }
}
