//! Vectorised batch kernels of the SO(3) parametrisations (internal): quaternions both ways,
//! rotation vector → quaternion, MRP and Gibbs vectors both ways, on the block machinery of
//! `simd.rs`.
//!
//! Matrix → parameters: Shepperd's quaternion with the pivot chosen by selects
//! (`quat_matrix::shepperd_fast`), valid where its scalar part is positive (the half-turn sign
//! rule and non-finite input go to the scalar function). Parameters → matrix: the quaternion's
//! matrix after an unscaled normalisation, valid where the largest component is between
//! [`SMALL`](crate::real::Internal::SMALL) and [`BIG`](crate::real::Internal::BIG) (the scalar
//! functions' scaled norms are exact there). No new approximation except in
//! [`super::quat_from_rotvec`], whose fast path is exp's (polynomial sin/cos), and in
//! [`super::rotvec_from_quat`], whose is log's θ/|v| with the finer polynomial atan; every lane
//! is bitwise the scalar function. Matrix → parameters take `check="raise"`'s rotation test
//! fused in (`kernels_check::checked1`) when given a tolerance.

use core::convert::Infallible;

use super::kernels_check::{CheckResult, checked1};
use super::quat_matrix::{matrix, shepperd_fast};
use super::quaternion::rotvec_from_quat_fast;
use super::{Invalid, Mat3, Quat, Vec3, exp};
use crate::Real;
use crate::simd::{Flat, Lane, all_finite, blocks, blocks1, kernel, m9, mat3, none};

/// max |xᵢ| (finite input).
#[inline(always)]
fn max_abs<T: Real, const N: usize>(x: &[T; N]) -> T {
    x.iter().fold(T::ZERO, |m, v| m.max(v.abs()))
}

/// Whether the scaled norms of `x` (norm3, norm4, unit4) scale nothing: every value finite and
/// the largest between SMALL and BIG.
#[inline(always)]
fn unscaled<T: Real, const N: usize>(x: &[T; N]) -> bool {
    let m = max_abs(x);
    all_finite(x) & (m >= T::SMALL) & (m <= T::BIG)
}

/// |q| unscaled, summed as `norm4`/`unit4` sum it.
#[inline(always)]
fn norm4<T: Real>(q: &[T; 4]) -> T {
    (((q[0] * q[0] + q[1] * q[1]) + q[2] * q[2]) + q[3] * q[3]).sqrt()
}

/// [`super::to_quat`], canonical (w ≥ 0) or with the largest component positive.
struct ToQuat<const CANONICAL: bool>;

impl<T: Real, const CANONICAL: bool> Lane<T, 9, 0, 0, 4> for ToQuat<CANONICAL> {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, m: &[T; 9], _: &[T; 0], _: &[T; 0]) -> ([T; 4], bool) {
        let q = shepperd_fast(&mat3(m));
        let n = norm4(&q);
        let u = [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
        let good = all_finite(m) & (q[0] > T::ZERO) & unscaled(&q);
        if CANONICAL {
            return (u, good);
        }
        // The first component of largest magnitude made positive (as the scalar loop picks it).
        let (mut big, mut lead) = (u[0].abs(), u[0]);
        for &c in &u[1..] {
            let take = c.abs() > big;
            big = if take { c.abs() } else { big };
            lead = if take { c } else { lead };
        }
        let s = if lead < T::ZERO { -T::ONE } else { T::ONE };
        ([u[0] * s, u[1] * s, u[2] * s, u[3] * s], good)
    }
    fn slow(&self, m: &[T; 9], _: &[T; 0], _: &[T; 0]) -> Result<[T; 4], Infallible> {
        Ok(super::to_quat(&mat3(m), CANONICAL))
    }
}

/// [`super::from_quat`] (the zero quaternion is the scalar function's error).
struct FromQuat;

impl<T: Real> Lane<T, 4, 0, 0, 9> for FromQuat {
    type Error = Invalid<T>;
    #[inline(always)]
    fn fast(&self, q: &[T; 4], _: &[T; 0], _: &[T; 0]) -> ([T; 9], bool) {
        let n = norm4(q);
        let r = matrix(q[0] / n, q[1] / n, q[2] / n, q[3] / n);
        (m9(&r), unscaled(q))
    }
    fn slow(&self, q: &[T; 4], _: &[T; 0], _: &[T; 0]) -> Result<[T; 9], Invalid<T>> {
        super::from_quat(q).map(|r| m9(&r))
    }
}

/// [`super::quat_from_rotvec`] (exp's fast path up to the quaternion).
struct QuatFromRotvec;

impl<T: Real> Lane<T, 3, 0, 0, 4> for QuatFromRotvec {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, w: &[T; 3], _: &[T; 0], _: &[T; 0]) -> ([T; 4], bool) {
        let (q, t) = exp::fast_quat(w[0], w[1], w[2]);
        (q, exp::in_fast_range(t))
    }
    fn slow(&self, w: &[T; 3], _: &[T; 0], _: &[T; 0]) -> Result<[T; 4], Infallible> {
        Ok(super::quaternion::quat_from_rotvec_slow(w))
    }
}

/// [`super::rotvec_from_quat`] (the zero quaternion is the scalar function's error).
struct RotvecFromQuat;

impl<T: Real> Lane<T, 4, 0, 0, 3> for RotvecFromQuat {
    type Error = Invalid<T>;
    #[inline(always)]
    fn fast(&self, q: &[T; 4], _: &[T; 0], _: &[T; 0]) -> ([T; 3], bool) {
        rotvec_from_quat_fast(q)
    }
    fn slow(&self, q: &[T; 4], _: &[T; 0], _: &[T; 0]) -> Result<[T; 3], Invalid<T>> {
        super::rotvec_from_quat(q)
    }
}

/// [`super::to_mrp`]: v/(|q| + w) of Shepperd's quaternion.
struct ToMrp;

impl<T: Real> Lane<T, 9, 0, 0, 3> for ToMrp {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, m: &[T; 9], _: &[T; 0], _: &[T; 0]) -> ([T; 3], bool) {
        let q = shepperd_fast(&mat3(m));
        let d = norm4(&q) + q[0];
        let good = all_finite(m) & (q[0] > T::ZERO) & unscaled(&q);
        ([q[1] / d, q[2] / d, q[3] / d], good)
    }
    fn slow(&self, m: &[T; 9], _: &[T; 0], _: &[T; 0]) -> Result<[T; 3], Infallible> {
        Ok(super::to_mrp(&mat3(m)))
    }
}

/// [`super::to_gibbs`]: v/w of Shepperd's quaternion.
struct ToGibbs;

impl<T: Real> Lane<T, 9, 0, 0, 3> for ToGibbs {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, m: &[T; 9], _: &[T; 0], _: &[T; 0]) -> ([T; 3], bool) {
        let q = shepperd_fast(&mat3(m));
        let good = all_finite(m) & (q[0] > T::ZERO);
        ([q[1] / q[0], q[2] / q[0], q[3] / q[0]], good)
    }
    fn slow(&self, m: &[T; 9], _: &[T; 0], _: &[T; 0]) -> Result<[T; 3], Infallible> {
        Ok(super::to_gibbs(&mat3(m)))
    }
}

/// [`super::from_mrp`]: the shadow set above |p| = 1, then the quaternion (1 − |p|², 2p).
struct FromMrp;

impl<T: Real> Lane<T, 3, 0, 0, 9> for FromMrp {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, p: &[T; 3], _: &[T; 0], _: &[T; 0]) -> ([T; 9], bool) {
        let (p0, n) = (p, (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt());
        let shadow = n > T::ONE;
        let p: [T; 3] = core::array::from_fn(|k| if shadow { -(p[k] / n) / n } else { p[k] });
        let n2 = (p[0] * p[0] + p[1] * p[1]) + p[2] * p[2];
        let r = matrix(T::ONE - n2, T::TWO * p[0], T::TWO * p[1], T::TWO * p[2]);
        (m9(&r), unscaled(p0))
    }
    fn slow(&self, p: &[T; 3], _: &[T; 0], _: &[T; 0]) -> Result<[T; 9], Infallible> {
        Ok(m9(&super::from_mrp(p)))
    }
}

/// [`super::from_gibbs`]: the matrix of the quaternion (1, g).
struct FromGibbs;

impl<T: Real> Lane<T, 3, 0, 0, 9> for FromGibbs {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, g: &[T; 3], _: &[T; 0], _: &[T; 0]) -> ([T; 9], bool) {
        let q = [T::ONE, g[0], g[1], g[2]];
        let n = norm4(&q);
        let r = matrix(T::ONE / n, g[0] / n, g[1] / n, g[2] / n);
        // |q| ≥ 1, so only the upper end of the unscaled range can fail.
        (m9(&r), all_finite(g) & (max_abs(&q) <= T::BIG))
    }
    fn slow(&self, g: &[T; 3], _: &[T; 0], _: &[T; 0]) -> Result<[T; 9], Infallible> {
        Ok(m9(&super::from_gibbs(g)))
    }
}

#[inline(always)]
fn to_quat_blocks<T: Real, const L: usize>(
    r: &[Mat3<T>],
    out: &mut [Quat<T>],
    canonical: bool,
    tol: Option<T>,
) -> CheckResult<T> {
    if canonical {
        checked1::<T, _, L, 4>(&ToQuat::<true>, r.flat(), out, tol)
    } else {
        checked1::<T, _, L, 4>(&ToQuat::<false>, r.flat(), out, tol)
    }
}

#[inline(always)]
fn from_quat_blocks<T: Real, const L: usize>(
    q: &[Quat<T>],
    out: &mut [Mat3<T>],
) -> Result<(), (usize, Invalid<T>)> {
    let n = q.len();
    blocks::<T, _, L, 4, 0, 0, 9>(&FromQuat, q, none(n), none(n), out.flat_mut())
}

#[inline(always)]
fn rotvec_from_quat_blocks<T: Real, const L: usize>(
    q: &[Quat<T>],
    out: &mut [Vec3<T>],
) -> Result<(), (usize, Invalid<T>)> {
    let n = q.len();
    blocks::<T, _, L, 4, 0, 0, 3>(&RotvecFromQuat, q, none(n), none(n), out)
}

#[inline(always)]
fn quat_from_rotvec_blocks<T: Real, const L: usize>(w: &[Vec3<T>], out: &mut [Quat<T>]) {
    blocks1::<T, _, L, 3, 4>(&QuatFromRotvec, w, out)
}

/// Which matrix → vector parametrisation.
#[derive(Clone, Copy)]
pub(crate) enum ToVector {
    /// [`super::to_mrp`].
    Mrp,
    /// [`super::to_gibbs`].
    Gibbs,
}

#[inline(always)]
fn to_vector_blocks<T: Real, const L: usize>(
    r: &[Mat3<T>],
    out: &mut [Vec3<T>],
    to: ToVector,
    tol: Option<T>,
) -> CheckResult<T> {
    match to {
        ToVector::Mrp => checked1::<T, _, L, 3>(&ToMrp, r.flat(), out, tol),
        ToVector::Gibbs => checked1::<T, _, L, 3>(&ToGibbs, r.flat(), out, tol),
    }
}

#[inline(always)]
fn from_vector_blocks<T: Real, const L: usize>(p: &[Vec3<T>], out: &mut [Mat3<T>], from: ToVector) {
    match from {
        ToVector::Mrp => blocks1::<T, _, L, 3, 9>(&FromMrp, p, out.flat_mut()),
        ToVector::Gibbs => blocks1::<T, _, L, 3, 9>(&FromGibbs, p, out.flat_mut()),
    }
}

kernel! {
    /// `out[i] = to_quat(r[i], canonical)`, `r[i]` tested first when `tol` is given (the first
    /// failure stops it).
    pub(crate) fn to_quat_slice<T>(r: &[Mat3<T>], out: &mut [Quat<T>], canonical: bool,
        tol: Option<T>) -> CheckResult<T>
        = to_quat_blocks in to_quat_builds,
        lanes f32/f64: baseline 8/4, avx2 16/8, avx512 32/16,
}

kernel! {
    /// `out[i] = from_quat(q[i])`; the first zero quaternion stops the loop.
    pub(crate) fn from_quat_slice<T>(q: &[Quat<T>], out: &mut [Mat3<T>])
        -> Result<(), (usize, Invalid<T>)>
        = from_quat_blocks in from_quat_builds,
        lanes f32/f64: baseline 8/4, avx2 16/8, avx512 0/0,
}

kernel! {
    /// `out[i] = rotvec_from_quat(q[i])`; stops at the first zero quaternion.
    pub(crate) fn rotvec_from_quat_slice<T>(q: &[Quat<T>], out: &mut [Vec3<T>])
        -> Result<(), (usize, Invalid<T>)>
        = rotvec_from_quat_blocks in rotvec_from_quat_builds,
        lanes f32/f64: baseline 8/4, avx2 16/8, avx512 32/16,
}

kernel! {
    /// `out[i] = quat_from_rotvec(w[i])`.
    pub(crate) fn quat_from_rotvec_slice<T>(w: &[Vec3<T>], out: &mut [Quat<T>]) -> ()
        = quat_from_rotvec_blocks in quat_from_rotvec_builds,
        lanes f32/f64: baseline 8/8, avx2 16/4, avx512 32/8,
}

kernel! {
    /// `out[i]` = the MRP or Gibbs vector of `r[i]`, `r[i]` tested first when `tol` is given.
    pub(crate) fn to_vector_slice<T>(r: &[Mat3<T>], out: &mut [Vec3<T>], to: ToVector,
        tol: Option<T>) -> CheckResult<T>
        = to_vector_blocks in to_vector_builds,
        lanes f32/f64: baseline 8/4, avx2 16/8, avx512 32/16,
}

kernel! {
    /// `out[i]` = the rotation of the MRP or Gibbs vector `p[i]`.
    pub(crate) fn from_vector_slice<T>(p: &[Vec3<T>], out: &mut [Mat3<T>], from: ToVector) -> ()
        = from_vector_blocks in from_vector_builds,
        lanes f32/f64: baseline 8/4, avx2 16/8, avx512 32/16,
}

#[cfg(test)]
mod tests {
    //! Every compiled build against the scalar functions, bitwise (see `kernels.rs`).
    use super::*;
    use crate::simd::testing::{assert_bitwise, lengths, matrices, vectors};
    use crate::so3::check::rotation_test;
    use crate::so3::kernels_check::testing::assert_checked;

    fn check_type<T: Real>() {
        for n in lengths() {
            let seed = 5 * n as u64;
            let r = matrices::<T>(n, seed + 1, Some((n % 4) as u8));
            let w = vectors::<T>(n, seed + 2);
            // Quaternions and parameter vectors of every size, zeros and non-finite included.
            let q: Vec<Quat<T>> = (0..n)
                .map(|i| {
                    let s = T::from_f64([1.0, 1e-200, 1e200, 0.0, 3.0][i % 5]);
                    [w[i][0] * s, w[i][1] * s, w[i][2] * s, T::from_f64(0.5) * s]
                })
                .collect();
            let p: Vec<Vec3<T>> = (0..n)
                .map(|i| {
                    let s = T::from_f64([0.3, 1.0, 1e-200, 7.0, 1e300][i % 5]);
                    [w[i][0] * s, w[i][1] * s, w[i][2] * s]
                })
                .collect();
            let mut o4 = vec![[T::ZERO; 4]; n];
            let mut o3 = vec![[T::ZERO; 3]; n];
            let mut m = vec![[[T::ZERO; 3]; 3]; n];
            let tested = |m: &Mat3<T>, tol: Option<T>| tol.map_or(Ok(()), |t| rotation_test(m, t));
            // One bad matrix, the last: a failure in a later block than the first.
            let mut late = matrices::<T>(n, seed + 3, None);
            if let Some(m) = late.last_mut() {
                *m = m.map(|row| row.map(|x| x * T::from_f64(1.5)));
            }
            for (r, tol) in [
                (&r, None),
                (&r, Some(T::ROTATION_TOL)),
                (&late, Some(T::ROTATION_TOL)),
            ] {
                for canonical in [true, false] {
                    for (name, f) in to_quat_builds::all::<T>() {
                        let got = f(r, &mut o4, canonical, tol);
                        let want = |i| {
                            tested(&r[i], tol).map(|()| super::super::to_quat(&r[i], canonical))
                        };
                        assert_checked(got, &o4, want, &format!("to_quat {name} {tol:?}"));
                    }
                }
            }
            for (name, f) in from_quat_builds::all::<T>() {
                let got = f(&q, &mut m);
                let first = (0..n).find(|&i| super::super::from_quat(&q[i]).is_err());
                let upto = first.unwrap_or(n);
                let want = |i: usize| m9(&super::super::from_quat(&q[i]).unwrap());
                assert_bitwise(&m.flat::<9>()[..upto], want, name);
                assert_eq!(got.err().map(|e| e.0), first, "{name}");
            }
            // Negative scalar parts, signed zeros, identities and q_w = 0 beside the above.
            let qs: Vec<Quat<T>> = (0..n)
                .map(|i| match i % 6 {
                    1 => q[i].map(|x| -x),
                    2 => [-q[i][0], -T::ZERO, q[i][2], T::ZERO],
                    3 => [q[i][0], T::ZERO, -T::ZERO, T::ZERO],
                    4 => [T::ZERO, q[i][1], q[i][2], q[i][3]],
                    _ => q[i],
                })
                .collect();
            for (name, f) in rotvec_from_quat_builds::all::<T>() {
                let got = f(&qs, &mut o3);
                let first = (0..n).find(|&i| super::super::rotvec_from_quat(&qs[i]).is_err());
                let upto = first.unwrap_or(n);
                let want = |i: usize| super::super::rotvec_from_quat(&qs[i]).unwrap();
                assert_bitwise(&o3[..upto], want, name);
                assert_eq!(got.err().map(|e| e.0), first, "{name}");
            }
            for (name, f) in quat_from_rotvec_builds::all::<T>() {
                f(&w, &mut o4);
                assert_bitwise(&o4, |i| super::super::quat_from_rotvec(&w[i]), name);
            }
            for (to, fr, fv) in [
                (
                    ToVector::Mrp,
                    super::super::to_mrp as fn(&Mat3<T>) -> Vec3<T>,
                    super::super::from_mrp as fn(&Vec3<T>) -> Mat3<T>,
                ),
                (
                    ToVector::Gibbs,
                    super::super::to_gibbs,
                    super::super::from_gibbs,
                ),
            ] {
                for (name, f) in to_vector_builds::all::<T>() {
                    for (r, tol) in [
                        (&r, None),
                        (&r, Some(T::ROTATION_TOL)),
                        (&late, Some(T::ROTATION_TOL)),
                    ] {
                        let got = f(r, &mut o3, to, tol);
                        let want = |i| tested(&r[i], tol).map(|()| fr(&r[i]));
                        assert_checked(got, &o3, want, &format!("to_vector {name} {tol:?}"));
                    }
                }
                for (name, f) in from_vector_builds::all::<T>() {
                    f(&p, &mut m, to);
                    assert_bitwise(m.flat::<9>(), |i| m9(&fv(&p[i])), name);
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
