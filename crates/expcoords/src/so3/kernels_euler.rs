//! Vectorised batch kernels of Euler and Davenport angles (internal), on the block machinery
//! of `simd.rs`.
//!
//! from_euler / from_davenport: the product of the elementary quaternions
//! (cos(θₖ/2), sin(θₖ/2)·nₖ) in the frame's order (Solà et al. eq. 12), then its matrix
//! (eq. 115), with the compensated polynomial sin/cos (`poly::sincos_fine_any`, within 1 eps
//! of libm; the plain `poly::sincos`, ≤ 2 ulp, broke the 4-eps round-trip bound of
//! `davenport.rs`'s test at 5 eps) of the half angles:
//! `davenport::from_davenport_fast`, which the scalar function runs first, so the results are
//! bitwise its. Lanes with a half angle beyond `SINCOS_MAX` (2^19 f64, 2^11 f32) or non-finite
//! are recomputed by the scalar function (libm's sin/cos; NaN).
//!
//! Accuracy against the 50-digit oracle (`tests/oracle_euler.py`; the bound of
//! `tests/test_euler_lock.py`, 4 eps, is unchanged): on 1440 angle triples over the 24
//! sequences (a quarter beyond ±π) the worst entrywise error is 2.31 eps (f64) and 2.82 eps32,
//! as with libm (mean 0.899 → 0.897, 0.887 → 0.886).

use core::convert::Infallible;

use super::davenport::{
    Davenport, from_davenport_fast, from_davenport_slow, to_davenport_fast, to_davenport_slow,
};
use super::kernels_check::{checked1, good};
use super::{Invalid, Mat3, Vec3};
use crate::Real;
use crate::simd::{CHUNK, Flat, Lane, blocks1, kernel, m9, mat3};

/// [`super::from_davenport`] in this frame.
struct FromDavenport<'a, T>(&'a Davenport<T>);

impl<T: Real> Lane<T, 3, 0, 0, 9> for FromDavenport<'_, T> {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, a: &[T; 3], _: &[T; 0], _: &[T; 0]) -> ([T; 9], bool) {
        let (r, ok) = from_davenport_fast(self.0, a);
        (m9(&r), ok)
    }
    fn slow(&self, a: &[T; 3], _: &[T; 0], _: &[T; 0]) -> Result<[T; 9], Infallible> {
        Ok(m9(&from_davenport_slow(self.0, a)))
    }
}

/// [`super::to_davenport_locked`] in this frame: the angles and the lock flag (1 or 0).
struct ToDavenport<'a, T>(&'a Davenport<T>);

impl<T: Real> Lane<T, 9, 0, 0, 4> for ToDavenport<'_, T> {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, m: &[T; 9], _: &[T; 0], _: &[T; 0]) -> ([T; 4], bool) {
        let (a, ok) = to_davenport_fast(&mat3(m), self.0);
        ([a[0], a[1], a[2], T::ZERO], ok)
    }
    fn slow(&self, m: &[T; 9], _: &[T; 0], _: &[T; 0]) -> Result<[T; 4], Infallible> {
        let (a, locked) = to_davenport_slow(&mat3(m), self.0);
        Ok([a[0], a[1], a[2], if locked { T::ONE } else { T::ZERO }])
    }
}

/// to_davenport by chunks: angles and flags into a buffer (each matrix tested first with
/// `tol`, `kernels_check::checked1`), then the angles out; whether any element was exactly at
/// the lock, or the first element that is not a rotation (the angles before it written).
#[inline(always)]
fn to_davenport_blocks<T: Real, const L: usize>(
    frame: &Davenport<T>,
    r: &[Mat3<T>],
    out: &mut [Vec3<T>],
    tol: Option<T>,
) -> Result<bool, (usize, Invalid<T>)> {
    let mut buf = [[T::ZERO; 4]; CHUNK];
    let mut locked = false;
    for (base, (r, out)) in r.chunks(CHUNK).zip(out.chunks_mut(CHUNK)).enumerate() {
        let buf = &mut buf[..r.len()];
        let res = checked1::<T, _, L, 4>(&ToDavenport(frame), r.flat(), buf, tol);
        let n = good(&res, r.len());
        for (o, b) in out[..n].iter_mut().zip(buf.iter()) {
            *o = [b[0], b[1], b[2]];
            locked |= b[3] == T::ONE;
        }
        res.map_err(|(i, e)| (base * CHUNK + i, e))?;
    }
    Ok(locked)
}

#[inline(always)]
fn from_davenport_blocks<T: Real, const L: usize>(
    frame: &Davenport<T>,
    angles: &[Vec3<T>],
    out: &mut [Mat3<T>],
) {
    blocks1::<T, _, L, 3, 9>(&FromDavenport(frame), angles, out.flat_mut())
}

kernel! {
    /// `out[i] = from_davenport(frame, angles[i])` for equal-length slices.
    pub(crate) fn from_davenport_slice<T>(frame: &Davenport<T>, angles: &[Vec3<T>],
        out: &mut [Mat3<T>]) -> ()
        = from_davenport_blocks in from_davenport_builds,
        lanes f32/f64: baseline 8/8, avx2 16/4, avx512 32/8,
}

kernel! {
    /// `out[i] = to_davenport(r[i], frame)`, `r[i]` tested first when `tol` is given; whether
    /// any element is exactly at the lock, or the first failure.
    pub(crate) fn to_davenport_slice<T>(frame: &Davenport<T>, r: &[Mat3<T>],
        out: &mut [Vec3<T>], tol: Option<T>) -> Result<bool, (usize, Invalid<T>)>
        = to_davenport_blocks in to_davenport_builds,
        lanes f32/f64: baseline 8/4, avx2 16/8, avx512 32/16,
}

#[cfg(test)]
mod tests {
    //! Every compiled build against the scalar functions, bitwise (see `kernels.rs`), on angle
    //! triples with ±0, ±π, subnormal, 2·SINCOS_MAX, huge, NaN and ±∞ lanes, for Euler frames
    //! of both orders and a general Davenport frame.
    use super::*;
    use crate::simd::testing::{angles, assert_bitwise, lengths, matrices};
    use crate::so3::check::rotation_test;
    use crate::so3::kernels_check::testing::assert_checked;

    fn check_type<T: Real>() {
        let s = T::from_f64(0.5f64.sqrt());
        let frames = [
            super::super::EulerSeq::parse("ZYX").unwrap().frame::<T>(),
            super::super::EulerSeq::parse("xzx").unwrap().frame::<T>(),
            Davenport::new(
                &[
                    [s, s, T::ZERO],
                    [T::ZERO, T::ZERO, T::ONE],
                    [s, -s, T::ZERO],
                ],
                true,
            )
            .unwrap(),
        ];
        for n in lengths() {
            let (x, y, z) = (angles::<T>(n, 1), angles::<T>(n, 2), angles::<T>(n, 3));
            let a: Vec<Vec3<T>> = (0..n)
                .map(|i| [x[i], y[(i + 3) % n], z[(i + 5) % n]])
                .collect();
            let mut m = vec![[[T::ZERO; 3]; 3]; n];
            let r = matrices::<T>(n, n as u64 + 9, Some((n % 4) as u8));
            // Rotations at and near the locks too: from_euler of the angles with the middle
            // one replaced by the lock (0) or 1e-30 away from it.
            let near: Vec<Vec3<T>> = a
                .iter()
                .enumerate()
                .map(|(i, x)| [x[0], T::from_f64([0.0, 1e-30, 0.3][i % 3]), x[2]])
                .collect();
            let mut v = vec![[T::ZERO; 3]; n];
            for f in &frames {
                let fast = (0..n).filter(|&i| to_davenport_fast(&r[i], f).1).count();
                assert!(n < 64 || 2 * fast >= n, "n={n}");
                let lock: Vec<Mat3<T>> = near
                    .iter()
                    .map(|x| super::super::from_davenport(f, x))
                    .collect();
                // One bad matrix, the last: a failure in a later chunk than the first.
                let mut late = lock.clone();
                if let Some(m) = late.last_mut() {
                    *m = m.map(|row| row.map(|x| x * T::from_f64(1.5)));
                }
                for m in [&r, &lock, &late] {
                    for (name, k) in to_davenport_builds::all::<T>() {
                        let locked = k(f, m, &mut v, None).unwrap();
                        let want = |i: usize| super::super::to_davenport_locked(&m[i], f);
                        assert_bitwise(&v, |i| want(i).0, &format!("to_davenport {name}"));
                        assert_eq!(locked, (0..n).any(|i| want(i).1), "{name} n={n}");
                        let tol = T::ROTATION_TOL;
                        let got = k(f, m, &mut v, Some(tol));
                        let want = |i: usize| rotation_test(&m[i], tol).map(|()| want(i));
                        let angles = |i: usize| want(i).map(|a| a.0);
                        let what = format!("to_davenport checked {name}");
                        if let Ok(l) = got {
                            assert_eq!(l, (0..n).any(|i| want(i).unwrap().1), "{what}");
                        }
                        assert_checked(got.map(drop), &v, angles, &what);
                    }
                }
                for (name, k) in from_davenport_builds::all::<T>() {
                    k(f, &a, &mut m);
                    let want = |i: usize| m9(&super::super::from_davenport(f, &a[i]));
                    assert_bitwise(m.flat::<9>(), want, &format!("from_davenport {name}"));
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
