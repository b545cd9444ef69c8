//! Plain `[f64; 3]` arithmetic for the hot distance loops (fast in debug builds too).

/// A point or vector (mm).
pub(crate) type P3 = [f64; 3];

#[inline(always)]
pub(crate) fn add(a: P3, b: P3) -> P3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
#[inline(always)]
pub(crate) fn sub(a: P3, b: P3) -> P3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
#[inline(always)]
pub(crate) fn scale(a: P3, s: f64) -> P3 {
    [a[0] * s, a[1] * s, a[2] * s]
}
#[inline(always)]
pub(crate) fn dot(a: P3, b: P3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
#[inline(always)]
pub(crate) fn neg(a: P3) -> P3 {
    [-a[0], -a[1], -a[2]]
}
#[inline(always)]
pub(crate) fn norm2(a: P3) -> f64 {
    dot(a, a)
}
