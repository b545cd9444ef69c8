//! Plain `[f64; 3]` arithmetic for the hot distance loops (fast in debug builds too).

/// A point or vector (mm).
pub type P3 = [f64; 3];

#[inline(always)]
pub fn add(a: P3, b: P3) -> P3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
#[inline(always)]
pub fn sub(a: P3, b: P3) -> P3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
#[inline(always)]
pub fn scale(a: P3, s: f64) -> P3 {
    [a[0] * s, a[1] * s, a[2] * s]
}
#[inline(always)]
pub fn dot(a: P3, b: P3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
#[inline(always)]
pub fn neg(a: P3) -> P3 {
    [-a[0], -a[1], -a[2]]
}
#[inline(always)]
pub fn norm2(a: P3) -> f64 {
    dot(a, a)
}
