//! Vectorised batch kernels of SE(3) (internal): exp, log (checked or not), compose, inverse,
//! act and the adjoint, on the block machinery of `simd.rs`.
//!
//! exp is SO(3)'s exp and left-Jacobian apply forms on one rotation vector (the fast paths of
//! `so3/exp.rs` and `so3/jacobian.rs`: their shared θ and sin/cos of θ/2 are computed once in
//! the vectorised loop, and bitwise as each computes them); log is SO(3)'s log and the
//! J_l⁻¹ apply form (below θ = π its coefficient is a polynomial: no sin/cos at all). The group
//! operations need no approximation: their fast path is the scalar arithmetic, valid when
//! every result is finite and the bottom rows (which the scalar functions test too) are.
//! Every lane is bitwise the scalar function.

use core::convert::Infallible;

use super::{Invalid, Mat4, Mat6, Twist};
use crate::Real;
use crate::linalg::matmul;
use crate::simd::{Flat, Lane, all_finite, blocks, blocks1, blocks2, kernel, m9, none};
use crate::so3::jacobian::{Which, apply_fast, inv_apply_below_pi};
use crate::so3::kernels_check::passes;
use crate::so3::{Mat3, Vec3, exp as so3_exp, log as so3_log};

/// The rotation block, translation and bottom row of a flat 4×4 matrix.
#[inline(always)]
fn split16<T: Real>(g: &[T; 16]) -> (Mat3<T>, Vec3<T>, [T; 4]) {
    (
        [[g[0], g[1], g[2]], [g[4], g[5], g[6]], [g[8], g[9], g[10]]],
        [g[3], g[7], g[11]],
        [g[12], g[13], g[14], g[15]],
    )
}

/// `[[r, p], [0, 1]]` flat.
#[inline(always)]
fn join16<T: Real>(r: &Mat3<T>, p: &Vec3<T>) -> [T; 16] {
    let (o, l) = (T::ZERO, T::ONE);
    [
        r[0][0], r[0][1], r[0][2], p[0], r[1][0], r[1][1], r[1][2], p[1], r[2][0], r[2][1],
        r[2][2], p[2], o, o, o, l,
    ]
}

/// R·x, as `so3::act` sums it.
#[inline(always)]
fn rot<T: Real>(r: &Mat3<T>, x: &Vec3<T>) -> Vec3<T> {
    let row = |i: usize| (r[i][0] * x[0] + r[i][1] * x[1]) + r[i][2] * x[2];
    [row(0), row(1), row(2)]
}

/// [`super::exp`].
struct Exp;

impl<T: Real> Lane<T, 6, 0, 0, 16> for Exp {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, xi: &[T; 6], _: &[T; 0], _: &[T; 0]) -> ([T; 16], bool) {
        let (v, w) = ([xi[0], xi[1], xi[2]], [xi[3], xi[4], xi[5]]);
        let (r, t) = so3_exp::fast(w[0], w[1], w[2]);
        let (p, good) = apply_fast(&w, &v, Which::Left);
        (join16(&r, &p), good & so3_exp::in_fast_range(t))
    }
    fn slow(&self, xi: &[T; 6], _: &[T; 0], _: &[T; 0]) -> Result<[T; 16], Infallible> {
        Ok(flat16(&super::exp(xi)))
    }
}

/// [`super::log`]; with a tolerance, [`super::log_checked`]'s test first.
struct Log<T>(Option<T>);

impl<T: Real> Lane<T, 16, 0, 0, 6> for Log<T> {
    type Error = Invalid<T>;
    #[inline(always)]
    fn fast(&self, g: &[T; 16], _: &[T; 0], _: &[T; 0]) -> ([T; 6], bool) {
        let (r, p, bottom) = split16(g);
        let (w, qw, size) = so3_log::fast(&r);
        // θ = |w| ≤ π: J_l⁻¹·p without sin/cos (bitwise the general fast path there).
        let (v, good) = inv_apply_below_pi(&w, &p);
        let good = good & so3_log::in_fast_range(qw, size) & all_finite(&bottom);
        ([v[0], v[1], v[2], w[0], w[1], w[2]], good)
    }
    #[inline(always)]
    fn accept(&self, g: &[T; 16], _: &[T; 0], _: &[T; 0]) -> bool {
        let Some(tol) = self.0 else {
            return true;
        };
        // `super::check` on finite input (the fast range): the rotation test, then the bottom row.
        let (r, _, b) = split16(g);
        let bottom = b[0]
            .abs()
            .max(b[1].abs())
            .max(b[2].abs())
            .max((b[3] - T::ONE).abs());
        passes(&m9(&r), tol) & (bottom <= tol)
    }
    fn slow(&self, g: &[T; 16], _: &[T; 0], _: &[T; 0]) -> Result<[T; 6], Invalid<T>> {
        let m = mat4(g);
        match self.0 {
            Some(tol) => super::log_checked(&m, tol),
            None => Ok(super::log(&m)),
        }
    }
}

/// A flat 4×4 matrix.
#[inline(always)]
fn mat4<T: Real>(g: &[T; 16]) -> Mat4<T> {
    core::array::from_fn(|i| core::array::from_fn(|j| g[4 * i + j]))
}

/// [`super::compose`].
struct Compose;

impl<T: Real> Lane<T, 16, 16, 0, 16> for Compose {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, a: &[T; 16], b: &[T; 16], _: &[T; 0]) -> ([T; 16], bool) {
        let ((ra, pa, ba), (rb, pb, bb)) = (split16(a), split16(b));
        let q = rot(&ra, &pb);
        let out = join16(
            &matmul(&ra, &rb),
            &[q[0] + pa[0], q[1] + pa[1], q[2] + pa[2]],
        );
        (out, all_finite(&out) & all_finite(&ba) & all_finite(&bb))
    }
    fn slow(&self, a: &[T; 16], b: &[T; 16], _: &[T; 0]) -> Result<[T; 16], Infallible> {
        Ok(flat16(&super::compose(&mat4(a), &mat4(b))))
    }
}

/// [`super::inverse`].
struct Inverse;

impl<T: Real> Lane<T, 16, 0, 0, 16> for Inverse {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, g: &[T; 16], _: &[T; 0], _: &[T; 0]) -> ([T; 16], bool) {
        let (r, p, bottom) = split16(g);
        let rt = [
            [r[0][0], r[1][0], r[2][0]],
            [r[0][1], r[1][1], r[2][1]],
            [r[0][2], r[1][2], r[2][2]],
        ];
        let q = rot(&rt, &p);
        let out = join16(&rt, &[-q[0], -q[1], -q[2]]);
        (out, all_finite(&out) & all_finite(&bottom))
    }
    fn slow(&self, g: &[T; 16], _: &[T; 0], _: &[T; 0]) -> Result<[T; 16], Infallible> {
        Ok(flat16(&super::inverse(&mat4(g))))
    }
}

/// [`super::act`].
struct Act;

impl<T: Real> Lane<T, 16, 3, 0, 3> for Act {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, g: &[T; 16], x: &[T; 3], _: &[T; 0]) -> ([T; 3], bool) {
        let (r, p, bottom) = split16(g);
        let q = rot(&r, x);
        let y = [q[0] + p[0], q[1] + p[1], q[2] + p[2]];
        (y, all_finite(&y) & all_finite(&bottom))
    }
    fn slow(&self, g: &[T; 16], x: &[T; 3], _: &[T; 0]) -> Result<[T; 3], Infallible> {
        Ok(super::act(&mat4(g), x))
    }
}

/// [`super::adjoint`].
struct Adjoint;

impl<T: Real> Lane<T, 16, 0, 0, 36> for Adjoint {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, g: &[T; 16], _: &[T; 0], _: &[T; 0]) -> ([T; 36], bool) {
        let (r, p, _) = split16(g);
        let q = matmul(&crate::so3::hat(&p), &r);
        let o = T::ZERO;
        #[rustfmt::skip]
        let out = [
            r[0][0], r[0][1], r[0][2], q[0][0], q[0][1], q[0][2],
            r[1][0], r[1][1], r[1][2], q[1][0], q[1][1], q[1][2],
            r[2][0], r[2][1], r[2][2], q[2][0], q[2][1], q[2][2],
            o, o, o, r[0][0], r[0][1], r[0][2],
            o, o, o, r[1][0], r[1][1], r[1][2],
            o, o, o, r[2][0], r[2][1], r[2][2],
        ];
        (out, all_finite(g))
    }
    fn slow(&self, g: &[T; 16], _: &[T; 0], _: &[T; 0]) -> Result<[T; 36], Infallible> {
        Ok(flat36(&super::adjoint(&mat4(g))))
    }
}

#[inline(always)]
fn flat16<T: Real>(g: &Mat4<T>) -> [T; 16] {
    core::array::from_fn(|k| g[k / 4][k % 4])
}

#[inline(always)]
fn flat36<T: Real>(m: &Mat6<T>) -> [T; 36] {
    core::array::from_fn(|k| m[k / 6][k % 6])
}

#[inline(always)]
fn exp_blocks<T: Real, const L: usize>(xi: &[Twist<T>], out: &mut [Mat4<T>]) {
    blocks1::<T, _, L, 6, 16>(&Exp, xi, out.flat_mut())
}

#[inline(always)]
fn log_blocks<T: Real, const L: usize>(
    g: &[Mat4<T>],
    out: &mut [Twist<T>],
    tol: Option<T>,
) -> Result<(), (usize, Invalid<T>)> {
    let n = g.len();
    // One loop per case, so that the test of `tol` is outside the lanes.
    match tol {
        Some(t) => blocks::<T, _, L, 16, 0, 0, 6>(&Log(Some(t)), g.flat(), none(n), none(n), out),
        None => blocks::<T, _, L, 16, 0, 0, 6>(&Log(None), g.flat(), none(n), none(n), out),
    }
}

#[inline(always)]
fn compose_blocks<T: Real, const L: usize>(a: &[Mat4<T>], b: &[Mat4<T>], out: &mut [Mat4<T>]) {
    blocks2::<T, _, L, 16, 16, 16>(&Compose, a.flat(), b.flat(), out.flat_mut())
}

/// Inverse: f64 element by element (in-cache, AVX2: 5.0 against 7.2 ns by structure of
/// arrays), f32 by blocks (6.9 against 7.2 ns).
#[inline(always)]
fn inverse_blocks<T: Real, const L: usize>(g: &[Mat4<T>], out: &mut [Mat4<T>]) {
    if !T::IS_F64 {
        return blocks1::<T, _, L, 16, 16>(&Inverse, g.flat(), out.flat_mut());
    }
    for (gi, oi) in g.flat::<16>().iter().zip(out.flat_mut::<16>()) {
        let (m, good) = <Inverse as Lane<T, 16, 0, 0, 16>>::fast(&Inverse, gi, &[], &[]);
        *oi = if good {
            m
        } else {
            flat16(&super::inverse(&mat4(gi)))
        };
    }
}

#[inline(always)]
fn act_blocks<T: Real, const L: usize>(g: &[Mat4<T>], x: &[Vec3<T>], out: &mut [Vec3<T>]) {
    blocks2::<T, _, L, 16, 3, 3>(&Act, g.flat(), x, out)
}

/// The adjoint element by element: its 36 results transposed back from structure of arrays cost
/// more than they save (in-cache, AVX2: 9.9 against 14.7 ns f64, 10.3 against 13.1 ns f32).
#[inline(always)]
fn adjoint_blocks<T: Real, const L: usize>(g: &[Mat4<T>], out: &mut [Mat6<T>]) {
    for (gi, oi) in g.flat::<16>().iter().zip(out.flat_mut::<36>()) {
        let (m, good) = <Adjoint as Lane<T, 16, 0, 0, 36>>::fast(&Adjoint, gi, &[], &[]);
        *oi = if good {
            m
        } else {
            flat36(&super::adjoint(&mat4(gi)))
        };
    }
}

kernel! {
    /// `out[i] = exp(xi[i])` for equal-length slices.
    pub(crate) fn exp_slice<T>(xi: &[Twist<T>], out: &mut [Mat4<T>]) -> ()
        = exp_blocks in exp_builds,
        lanes f32/f64: baseline 8/8, avx2 16/4, avx512 32/8,
}

kernel! {
    /// `out[i] = log(g[i])`, after `check(g[i], tol)` when a tolerance is given; the first
    /// invalid element stops the loop.
    pub(crate) fn log_slice<T>(g: &[Mat4<T>], out: &mut [Twist<T>], tol: Option<T>)
        -> Result<(), (usize, Invalid<T>)>
        = log_blocks in log_builds,
        lanes f32/f64: baseline 16/8, avx2 16/4, avx512 32/16,
}

kernel! {
    /// `out[i] = compose(a[i], b[i])`.
    pub(crate) fn compose_slice<T>(a: &[Mat4<T>], b: &[Mat4<T>], out: &mut [Mat4<T>]) -> ()
        = compose_blocks in compose_builds,
        lanes f32/f64: baseline 8/4, avx2 8/4, avx512 0/8,
}

kernel! {
    /// `out[i] = inverse(g[i])`.
    pub(crate) fn inverse_slice<T>(g: &[Mat4<T>], out: &mut [Mat4<T>]) -> ()
        = inverse_blocks in inverse_builds,
        lanes f32/f64: baseline 8/4, avx2 8/4, avx512 0/0,
}

kernel! {
    /// `out[i] = act(g[i], x[i])`.
    pub(crate) fn act_slice<T>(g: &[Mat4<T>], x: &[Vec3<T>], out: &mut [Vec3<T>]) -> ()
        = act_blocks in act_builds,
        lanes f32/f64: baseline 8/4, avx2 8/4, avx512 16/8,
}

kernel! {
    /// `out[i] = adjoint(g[i])` (element by element: the lane counts are not used, only the
    /// builds' instruction sets).
    pub(crate) fn adjoint_slice<T>(g: &[Mat4<T>], out: &mut [Mat6<T>]) -> ()
        = adjoint_blocks in adjoint_builds,
        lanes f32/f64: baseline 8/4, avx2 8/4, avx512 16/8,
}

#[cfg(test)]
mod tests {
    //! Every compiled build against the scalar functions, bitwise (see `so3/kernels.rs`).
    use super::*;
    use crate::simd::testing::{assert_bitwise, lengths, matrices, vectors};

    /// Motions from rotations of every kind (see `matrices`) and translations of every kind
    /// (see `vectors`), with a NaN or a 2 in the bottom row of every 13th.
    fn motions<T: Real>(n: usize, seed: u64, kind: Option<u8>) -> Vec<Mat4<T>> {
        let r = matrices::<T>(n, seed, kind);
        let p = vectors::<T>(n, seed + 1);
        (0..n)
            .map(|i| {
                let mut g = super::super::assemble(&r[i], &p[i]);
                match i % 13 {
                    4 => g[3][1] = T::NAN,
                    9 => g[3][3] = T::TWO,
                    _ => {}
                }
                g
            })
            .collect()
    }

    fn check_type<T: Real>() {
        for n in lengths() {
            let seed = 3 * n as u64;
            let w = vectors::<T>(n, seed + 1);
            let v = vectors::<T>(n, seed + 2);
            let xi: Vec<Twist<T>> = (0..n)
                .map(|i| {
                    let z = if i % 11 == 3 { T::ZERO } else { T::ONE };
                    [
                        v[i][0],
                        v[i][1],
                        v[i][2],
                        w[i][0] * z,
                        w[i][1] * z,
                        w[i][2] * z,
                    ]
                })
                .collect();
            let mut g = vec![[[T::ZERO; 4]; 4]; n];
            for (name, f) in exp_builds::all::<T>() {
                f(&xi, &mut g);
                assert_bitwise(g.flat::<16>(), |i| flat16(&super::super::exp(&xi[i])), name);
            }
            let a = motions::<T>(n, seed + 3, Some(3));
            let b = motions::<T>(n, seed + 4, Some(2));
            for (name, f) in compose_builds::all::<T>() {
                f(&a, &b, &mut g);
                let want = |i: usize| flat16(&super::super::compose(&a[i], &b[i]));
                assert_bitwise(g.flat::<16>(), want, name);
            }
            for (name, f) in inverse_builds::all::<T>() {
                f(&a, &mut g);
                assert_bitwise(
                    g.flat::<16>(),
                    |i| flat16(&super::super::inverse(&a[i])),
                    name,
                );
            }
            let mut y = vec![[T::ZERO; 3]; n];
            for (name, f) in act_builds::all::<T>() {
                f(&b, &v, &mut y);
                assert_bitwise(&y, |i| super::super::act(&b[i], &v[i]), name);
            }
            let mut ad = vec![[[T::ZERO; 6]; 6]; n];
            for (name, f) in adjoint_builds::all::<T>() {
                f(&a, &mut ad);
                assert_bitwise(
                    ad.flat::<36>(),
                    |i| flat36(&super::super::adjoint(&a[i])),
                    name,
                );
            }
            for kind in [None, Some(0), Some(1), Some(2), Some(3)] {
                let mut m = motions::<T>(n, seed + 5, kind);
                // Exact se3::exp outputs too (pure translations and rotations, R = I).
                for (k, x) in xi.iter().enumerate().take(n / 3) {
                    m[3 * k] = super::super::exp(x);
                }
                for tol in [None, Some(T::ROTATION_TOL)] {
                    for (name, f) in log_builds::all::<T>() {
                        let mut out = vec![[T::ZERO; 6]; n];
                        let got = f(&m, &mut out, tol);
                        let want = |i: usize| match tol {
                            Some(t) => super::super::log_checked(&m[i], t),
                            None => Ok(super::super::log(&m[i])),
                        };
                        let first = (0..n).find_map(|i| want(i).err().map(|e| (i, e)));
                        let upto = first.map_or(n, |(i, _)| i);
                        assert_bitwise(&out[..upto], |i| want(i).unwrap(), name);
                        match first {
                            None => assert!(got.is_ok(), "{name} n={n}"),
                            Some((i, e)) => assert_eq!(got, Err((i, e)), "{name} n={n}"),
                        }
                    }
                }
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
