//! Vectorised batch kernels of SE(2) (internal): exp, log, compose, inverse and act, on the
//! block machinery of `simd.rs`. exp's and log's fast paths are SO(2)'s (polynomial sin/cos and
//! atan; sin/cos of θ/2 for V(θ) and its inverse); the scalar [`super::exp`] and [`super::log`]
//! run them too. The group operations are the scalar
//! arithmetic, valid when every result and the bottom rows (which the scalar functions test)
//! are finite. Every lane is bitwise the scalar function.

use core::convert::Infallible;

use super::{Twist2, assemble, sinc};
use crate::se3::Invalid;
use crate::simd::{Flat, Lane, all_finite, blocks, blocks1, blocks2, kernel, m9, mat3, none};
use crate::so3::Mat3;
use crate::{Real, poly, so2};

/// [`super::exp`]'s fast path, and whether it applies (finite input, |θ| within the
/// polynomials' range).
#[inline(always)]
pub(crate) fn exp_fast<T: Real>(xi: &Twist2<T>) -> (Mat3<T>, bool) {
    let t = xi[2];
    let (r, good) = so2::kernels::exp_fast(t);
    let h = t * T::HALF;
    let (sh, _) = poly::sincos_any(h);
    let a = sinc(t, r[1][0]);
    let bt = sh * sinc(h, sh);
    let (vx, vy) = (xi[0], xi[1]);
    let g = assemble(&r, &[a * vx - bt * vy, bt * vx + a * vy]);
    (g, good & all_finite(xi))
}

/// [`super::log`]'s fast path, and whether it applies: θ by SO(2)'s, sin/cos of θ/2 by the
/// polynomials (finite input; not at a zero sine or ±π, see `so2::kernels::log_fast`).
#[inline(always)]
pub(crate) fn log_fast<T: Real>(g: &Mat3<T>) -> (Twist2<T>, bool) {
    let r = [[g[0][0], g[0][1]], [g[1][0], g[1][1]]];
    let (t, good) = so2::kernels::log_fast(&r);
    let h = t * T::HALF;
    let (sh, ch) = poly::sincos_any(h);
    let al = ch / sinc(h, sh);
    let (p0, p1) = (g[0][2], g[1][2]);
    let xi = [al * p0 + h * p1, al * p1 - h * p0, t];
    (xi, good & all_finite(&m9(g)))
}

/// The rotation, translation and bottom row of a flat 3×3 motion.
#[inline(always)]
fn split9<T: Real>(g: &[T; 9]) -> ([T; 4], [T; 2], [T; 3]) {
    ([g[0], g[1], g[3], g[4]], [g[2], g[5]], [g[6], g[7], g[8]])
}

/// R·x as `so2::act` sums it (R flat, row-major).
#[inline(always)]
fn rot<T: Real>(r: &[T; 4], x: &[T; 2]) -> [T; 2] {
    [r[0] * x[0] + r[1] * x[1], r[2] * x[0] + r[3] * x[1]]
}

/// `[[r, p], [0, 0, 1]]` flat.
#[inline(always)]
fn join9<T: Real>(r: &[T; 4], p: &[T; 2]) -> [T; 9] {
    let (o, l) = (T::ZERO, T::ONE);
    [r[0], r[1], p[0], r[2], r[3], p[1], o, o, l]
}

/// [`super::exp`].
struct Exp;

impl<T: Real> Lane<T, 3, 0, 0, 9> for Exp {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, xi: &[T; 3], _: &[T; 0], _: &[T; 0]) -> ([T; 9], bool) {
        let (g, good) = exp_fast(xi);
        (m9(&g), good)
    }
    fn slow(&self, xi: &[T; 3], _: &[T; 0], _: &[T; 0]) -> Result<[T; 9], Infallible> {
        Ok(m9(&super::exp(xi)))
    }
}

/// [`super::log`], unchecked or after [`super::check`] with a tolerance.
struct Log<T>(Option<T>);

impl<T: Real> Lane<T, 9, 0, 0, 3> for Log<T> {
    type Error = Invalid<T>;
    #[inline(always)]
    fn fast(&self, g: &[T; 9], _: &[T; 0], _: &[T; 0]) -> ([T; 3], bool) {
        log_fast(&mat3(g))
    }
    #[inline(always)]
    fn accept(&self, g: &[T; 9], _: &[T; 0], _: &[T; 0]) -> bool {
        match self.0 {
            // `super::check` on finite input (the fast range).
            Some(tol) => {
                let (r, _, b) = split9(g);
                let (det, defect) = so2::diagnostics(&[[r[0], r[1]], [r[2], r[3]]]);
                let bottom = b[0].abs().max(b[1].abs()).max((b[2] - T::ONE).abs());
                !(det <= T::ZERO || defect > tol) & (bottom <= tol)
            }
            None => true,
        }
    }
    fn slow(&self, g: &[T; 9], _: &[T; 0], _: &[T; 0]) -> Result<[T; 3], Invalid<T>> {
        match self.0 {
            Some(tol) => super::log_checked(&mat3(g), tol),
            None => Ok(super::log(&mat3(g))),
        }
    }
}

/// [`super::compose`].
struct Compose;

impl<T: Real> Lane<T, 9, 9, 0, 9> for Compose {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, a: &[T; 9], b: &[T; 9], _: &[T; 0]) -> ([T; 9], bool) {
        let ((ra, pa, ba), (rb, pb, bb)) = (split9(a), split9(b));
        let q = rot(&ra, &pb);
        let r = [
            ra[0] * rb[0] + ra[1] * rb[2],
            ra[0] * rb[1] + ra[1] * rb[3],
            ra[2] * rb[0] + ra[3] * rb[2],
            ra[2] * rb[1] + ra[3] * rb[3],
        ];
        let out = join9(&r, &[q[0] + pa[0], q[1] + pa[1]]);
        (out, all_finite(&out) & all_finite(&ba) & all_finite(&bb))
    }
    fn slow(&self, a: &[T; 9], b: &[T; 9], _: &[T; 0]) -> Result<[T; 9], Infallible> {
        Ok(m9(&super::compose(&mat3(a), &mat3(b))))
    }
}

/// [`super::inverse`].
struct Inverse;

impl<T: Real> Lane<T, 9, 0, 0, 9> for Inverse {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, g: &[T; 9], _: &[T; 0], _: &[T; 0]) -> ([T; 9], bool) {
        let (r, p, b) = split9(g);
        let rt = [r[0], r[2], r[1], r[3]];
        let q = rot(&rt, &p);
        let out = join9(&rt, &[-q[0], -q[1]]);
        (out, all_finite(&out) & all_finite(&b))
    }
    fn slow(&self, g: &[T; 9], _: &[T; 0], _: &[T; 0]) -> Result<[T; 9], Infallible> {
        Ok(m9(&super::inverse(&mat3(g))))
    }
}

/// [`super::act`].
struct Act;

impl<T: Real> Lane<T, 9, 2, 0, 2> for Act {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, g: &[T; 9], x: &[T; 2], _: &[T; 0]) -> ([T; 2], bool) {
        let (r, p, b) = split9(g);
        let q = rot(&r, x);
        let y = [q[0] + p[0], q[1] + p[1]];
        (y, all_finite(&y) & all_finite(&b))
    }
    fn slow(&self, g: &[T; 9], x: &[T; 2], _: &[T; 0]) -> Result<[T; 2], Infallible> {
        Ok(super::act(&mat3(g), x))
    }
}

#[inline(always)]
fn exp_blocks<T: Real, const L: usize>(xi: &[Twist2<T>], out: &mut [Mat3<T>]) {
    blocks1::<T, _, L, 3, 9>(&Exp, xi, out.flat_mut())
}

#[inline(always)]
fn log_blocks<T: Real, const L: usize>(
    g: &[Mat3<T>],
    out: &mut [Twist2<T>],
    tol: Option<T>,
) -> Result<(), (usize, Invalid<T>)> {
    let n = g.len();
    // One loop per case, so that the test of `tol` is outside the lanes.
    match tol {
        Some(t) => blocks::<T, _, L, 9, 0, 0, 3>(&Log(Some(t)), g.flat(), none(n), none(n), out),
        None => blocks::<T, _, L, 9, 0, 0, 3>(&Log(None), g.flat(), none(n), none(n), out),
    }
}

#[inline(always)]
fn compose_blocks<T: Real, const L: usize>(a: &[Mat3<T>], b: &[Mat3<T>], out: &mut [Mat3<T>]) {
    blocks2::<T, _, L, 9, 9, 9>(&Compose, a.flat(), b.flat(), out.flat_mut())
}

#[inline(always)]
fn inverse_blocks<T: Real, const L: usize>(g: &[Mat3<T>], out: &mut [Mat3<T>]) {
    blocks1::<T, _, L, 9, 9>(&Inverse, g.flat(), out.flat_mut())
}

#[inline(always)]
fn act_blocks<T: Real, const L: usize>(g: &[Mat3<T>], x: &[[T; 2]], out: &mut [[T; 2]]) {
    blocks2::<T, _, L, 9, 2, 2>(&Act, g.flat(), x, out)
}

kernel! {
    /// `out[i] = exp(xi[i])`.
    pub(crate) fn exp_slice<T>(xi: &[Twist2<T>], out: &mut [Mat3<T>]) -> ()
        = exp_blocks in exp_builds,
        lanes f32/f64: baseline 8/8, avx2 16/8, avx512 32/16,
}

kernel! {
    /// `out[i] = log(g[i])`, after `check(g[i], tol)` when a tolerance is given; the first
    /// invalid element stops the loop.
    pub(crate) fn log_slice<T>(g: &[Mat3<T>], out: &mut [Twist2<T>], tol: Option<T>)
        -> Result<(), (usize, Invalid<T>)>
        = log_blocks in log_builds,
        lanes f32/f64: baseline 8/4, avx2 16/8, avx512 32/16,
}

kernel! {
    /// `out[i] = compose(a[i], b[i])`.
    pub(crate) fn compose_slice<T>(a: &[Mat3<T>], b: &[Mat3<T>], out: &mut [Mat3<T>]) -> ()
        = compose_blocks in compose_builds,
        lanes f32/f64: baseline 8/4, avx2 8/4, avx512 0/0,
}

kernel! {
    /// `out[i] = inverse(g[i])`.
    pub(crate) fn inverse_slice<T>(g: &[Mat3<T>], out: &mut [Mat3<T>]) -> ()
        = inverse_blocks in inverse_builds,
        lanes f32/f64: baseline 8/4, avx2 16/8, avx512 32/16,
}

kernel! {
    /// `out[i] = act(g[i], x[i])`.
    pub(crate) fn act_slice<T>(g: &[Mat3<T>], x: &[[T; 2]], out: &mut [[T; 2]]) -> ()
        = act_blocks in act_builds,
        lanes f32/f64: baseline 8/4, avx2 16/8, avx512 32/16,
}

#[cfg(test)]
mod tests {
    //! Every compiled build against the scalar functions, bitwise (see `so3/kernels.rs`).
    use super::*;
    use crate::simd::testing::{angles, assert_bitwise, lengths, uniform};

    fn check_type<T: Real>() {
        for n in lengths() {
            let t = angles::<T>(n, n as u64 + 1);
            let mut next = uniform(n as u64 + 2);
            let xi: Vec<Twist2<T>> = (0..n)
                .map(|i| {
                    let s = if i % 9 == 2 { 1e300 } else { 3.0 };
                    [T::from_f64(next() * s), T::from_f64(next()), t[i]]
                })
                .collect();
            let mut a: Vec<Mat3<T>> = xi.iter().map(super::super::exp).collect();
            let b: Vec<Mat3<T>> = xi.iter().rev().map(super::super::exp).collect();
            for (k, g) in a.iter_mut().enumerate() {
                match k % 11 {
                    3 => g[2][0] = T::NAN,
                    7 => g[0][2] = T::INFINITY,
                    _ => {}
                }
            }
            let x: Vec<[T; 2]> = xi.iter().map(|v| [v[0], v[1]]).collect();
            let mut m = vec![[[T::ZERO; 3]; 3]; n];
            for (name, f) in exp_builds::all::<T>() {
                f(&xi, &mut m);
                assert_bitwise(m.flat::<9>(), |i| m9(&super::super::exp(&xi[i])), name);
            }
            for (name, f) in compose_builds::all::<T>() {
                for (p, q) in [(&a, &b), (&b, &a)] {
                    f(p, q, &mut m);
                    let want = |i: usize| m9(&super::super::compose(&p[i], &q[i]));
                    assert_bitwise(m.flat::<9>(), want, name);
                }
            }
            for (name, f) in inverse_builds::all::<T>() {
                f(&a, &mut m);
                assert_bitwise(m.flat::<9>(), |i| m9(&super::super::inverse(&a[i])), name);
            }
            let mut bad = a.clone();
            for (k, g) in bad.iter_mut().enumerate() {
                match k % 8 {
                    1 => g[0][0] = g[0][0] * T::from_f64(1.5),
                    5 => g[2][1] = T::from_f64(0.25),
                    6 => {
                        *g = [
                            [-T::ONE, T::ZERO, T::ONE],
                            [T::ZERO, -T::ONE, T::ZERO],
                            g[2],
                        ]
                    }
                    _ => {}
                }
            }
            for tol in [None, Some(T::ROTATION_TOL)] {
                for (name, f) in log_builds::all::<T>() {
                    for m in [&a, &bad] {
                        let mut out = vec![[T::ZERO; 3]; n];
                        let got = f(m, &mut out, tol);
                        let want = |i: usize| match tol {
                            Some(t) => super::super::log_checked(&m[i], t),
                            None => Ok(super::super::log(&m[i])),
                        };
                        let first = (0..n).find_map(|i| want(i).err().map(|e| (i, e)));
                        let upto = first.map_or(n, |(i, _)| i);
                        assert_bitwise(&out[..upto], |i| want(i).unwrap(), name);
                        assert_eq!(got.err(), first, "{name}");
                    }
                }
            }
            let mut y = vec![[T::ZERO; 2]; n];
            for (name, f) in act_builds::all::<T>() {
                f(&a, &x, &mut y);
                assert_bitwise(&y, |i| super::super::act(&a[i], &x[i]), name);
            }
        }
    }

    #[test]
    fn every_build_equals_the_scalar_functions_bitwise_f64() {
        check_type::<f64>();
    }

    #[test]
    fn every_build_equals_the_scalar_functions_bitwise_f32() {
        check_type::<f32>();
    }
}
