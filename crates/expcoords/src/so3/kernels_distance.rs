//! Vectorised batch kernels of the geodesic distance of SO(3) and the decisions built on it
//! (internal): `distance`, `approx_equal` (matrices) and `equivalent` (rotation vectors), on
//! the block machinery of `simd.rs`.
//!
//! * distance: θ = |log(aᵀb)| (Solà et al. eq. 26) = 2·atan2(|v|, q_w) of Shepperd's
//!   quaternion (Shepperd 1978) of aᵀb, by `log::angle_fast` (the polynomial atan
//!   `poly::atan2_pos` above log's series switch, log's series below it). Staged like minus in
//!   `kernels_group.rs`: the products aᵀb into a buffer of 64, then the angle kernel over them
//!   (each stage is its scalar function bitwise, so the whole is).
//! * approx_equal: the distance kernel into a buffer, then `θ ≤ atol` per element.
//! * checked (`check="raise"`): both matrices tested in the product stage
//!   (`kernels_group::products`), stopping at the first failure.
//! * equivalent: the angle of q₁*·q₂ from the half-angle quaternions (Solà et al. eq. 109) by
//!   `equivalence::angle_fast` (exp's polynomial sin/cos, the polynomial atan), compared with
//!   the tolerance in the lane (1 or 0), then turned into bools.
//!
//! The scalar functions run the same fast paths first (`group::relative_angle`,
//! `equivalence::angle_between`), so every result is bitwise theirs. Lanes outside the fast
//! paths — non-finite, huge, exact half turns, tiny and subnormal angles (the scaled norm),
//! rotation vectors below exp's series switch or beyond the polynomials' range — are
//! recomputed by the scalar functions with libm's atan2, as before.
//!
//! Accuracy of the distance against the 50-digit oracle (`tests/oracle.py`; the tests' bounds,
//! 2 eps in `tests/test_distance_tiny.py` and 4 eps in `tests/test_toolkit_group.py`, are
//! unchanged): on 3.7k angles above the series switch (2.5e-4 … π, 400 within 1e-7 … 0.1 of π)
//! the polynomial atan (≤ 2 ulp, libm's ≤ 1) moved the worst relative error from 1.44 to
//! 1.75 eps (f64; mean 0.28 → 0.32) and left f32 at 1.48 eps32; below the switch (the series,
//! unchanged) the worst is 1.68 eps in both types.

use core::convert::Infallible;

use super::kernels_check::{CheckResult, good};
use super::kernels_group::products;
use super::{Mat3, Vec3, equivalence, group, log};
use crate::Real;
use crate::simd::{CHUNK, Flat, Lane, blocks1, blocks2, kernel, mat3};

/// The angle of a relative rotation, [`group::relative_angle`].
struct Angle;

impl<T: Real> Lane<T, 9, 0, 0, 1> for Angle {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, p: &[T; 9], _: &[T; 0], _: &[T; 0]) -> ([T; 1], bool) {
        let (t, ok) = log::angle_fast(&mat3(p));
        ([t], ok)
    }
    fn slow(&self, p: &[T; 9], _: &[T; 0], _: &[T; 0]) -> Result<[T; 1], Infallible> {
        Ok([group::relative_angle_slow(&mat3(p))])
    }
}

/// [`super::equivalent`] with this tolerance (`None`: the default), as 1 (true) or 0.
struct Equivalent<T>(Option<T>);

impl<T: Real> Lane<T, 3, 3, 0, 1> for Equivalent<T> {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, a: &[T; 3], b: &[T; 3], _: &[T; 0]) -> ([T; 1], bool) {
        let (t, m, ok) = equivalence::angle_fast(a, b);
        let tol = match self.0 {
            Some(tol) => tol,
            None => equivalence::tol_of(m),
        };
        ([if t <= tol { T::ONE } else { T::ZERO }], ok)
    }
    fn slow(&self, a: &[T; 3], b: &[T; 3], _: &[T; 0]) -> Result<[T; 1], Infallible> {
        let e = super::equivalent(a, b, self.0);
        Ok([if e { T::ONE } else { T::ZERO }])
    }
}

/// Distance by chunks: the products aᵀb into a buffer (`a`, `b` tested first with `tol`), then
/// the angle kernel on them.
#[inline(always)]
fn distance_blocks<T: Real, const L: usize>(
    a: &[Mat3<T>],
    b: &[Mat3<T>],
    out: &mut [T],
    tol: Option<T>,
) -> CheckResult<T> {
    let mut p = [[[T::ZERO; 3]; 3]; CHUNK];
    for (base, ((a, b), out)) in a
        .chunks(CHUNK)
        .zip(b.chunks(CHUNK))
        .zip(out.chunks_mut(CHUNK))
        .enumerate()
    {
        let r = products::<T, L, true>(a, b, &mut p[..a.len()], tol);
        let n = good(&r, a.len());
        blocks1::<T, _, L, 9, 1>(&Angle, p[..n].flat(), out[..n].as_chunks_mut::<1>().0);
        r.map_err(|(i, e)| (base * CHUNK + i, e))?;
    }
    Ok(())
}

/// approx_equal by chunks: the distance kernel into a buffer, then the comparison.
#[inline(always)]
fn approx_equal_blocks<T: Real, const L: usize>(
    a: &[Mat3<T>],
    b: &[Mat3<T>],
    out: &mut [bool],
    atol: T,
    tol: Option<T>,
) -> CheckResult<T> {
    let mut d = [T::ZERO; CHUNK];
    for (base, ((a, b), out)) in a
        .chunks(CHUNK)
        .zip(b.chunks(CHUNK))
        .zip(out.chunks_mut(CHUNK))
        .enumerate()
    {
        let d = &mut d[..a.len()];
        let r = distance_blocks::<T, L>(a, b, d, tol);
        let n = good(&r, a.len());
        for (o, &t) in out[..n].iter_mut().zip(d.iter()) {
            *o = t <= atol;
        }
        r.map_err(|(i, e)| (base * CHUNK + i, e))?;
    }
    Ok(())
}

/// equivalent by chunks: the lane decisions (1 or 0) into a buffer, then bools.
#[inline(always)]
fn equivalent_blocks<T: Real, const L: usize>(
    a: &[Vec3<T>],
    b: &[Vec3<T>],
    out: &mut [bool],
    tol: Option<T>,
) {
    let mut d = [[T::ZERO; 1]; CHUNK];
    for ((a, b), out) in a
        .chunks(CHUNK)
        .zip(b.chunks(CHUNK))
        .zip(out.chunks_mut(CHUNK))
    {
        let d = &mut d[..a.len()];
        blocks2::<T, _, L, 3, 3, 1>(&Equivalent(tol), a, b, d);
        for (o, t) in out.iter_mut().zip(d.iter()) {
            *o = t[0] == T::ONE;
        }
    }
}

kernel! {
    /// `out[i] = distance(a[i], b[i])` for equal-length slices, both tested first when `tol`
    /// is given (the first failure stops it).
    pub(crate) fn distance_slice<T>(a: &[Mat3<T>], b: &[Mat3<T>], out: &mut [T], tol: Option<T>)
        -> CheckResult<T>
        = distance_blocks in distance_builds,
        lanes f32/f64: baseline 16/8, avx2 16/8, avx512 32/16,
}

kernel! {
    /// `out[i] = approx_equal(a[i], b[i], Some(atol))`, both tested first when `tol` is given.
    pub(crate) fn approx_equal_slice<T>(a: &[Mat3<T>], b: &[Mat3<T>], out: &mut [bool], atol: T,
        tol: Option<T>) -> CheckResult<T>
        = approx_equal_blocks in approx_equal_builds,
        lanes f32/f64: baseline 16/8, avx2 16/8, avx512 32/16,
}

kernel! {
    /// `out[i] = equivalent(a[i], b[i], tol)`.
    pub(crate) fn equivalent_slice<T>(a: &[Vec3<T>], b: &[Vec3<T>], out: &mut [bool],
        tol: Option<T>) -> ()
        = equivalent_blocks in equivalent_builds,
        lanes f32/f64: baseline 8/8, avx2 16/4, avx512 32/8,
}

#[cfg(test)]
mod tests {
    //! Every compiled build against the scalar functions, bitwise (see `kernels.rs`), on
    //! matrices and vectors with tiny, huge, NaN, ∞ and half-turn lanes at every position of
    //! the blocks and chunks.
    use super::*;
    use crate::linalg::matmul_tn;
    use crate::simd::testing::{lengths, matrices, vectors};
    use crate::so3::check::rotation_test;
    use crate::so3::kernels_check::testing::assert_checked;

    fn check_type<T: Real>() {
        for n in lengths() {
            let seed = 3 * n as u64;
            let a = matrices::<T>(n, seed + 1, Some((n % 4) as u8));
            let b = matrices::<T>(n, seed + 2, None);
            // Near pairs too: b·exp(small) against b (the series side of the switch).
            let small: Vec<Vec3<T>> = vectors::<T>(n, seed + 3)
                .iter()
                .map(|w| w.map(|x| x * T::from_f64(1e-5)))
                .collect();
            let c: Vec<Mat3<T>> = b
                .iter()
                .zip(&small)
                .map(|(r, w)| super::super::plus(r, w))
                .collect();
            // Most lanes take the fast paths (else the test would test the slow path only).
            let fast = |x: &[Mat3<T>], y: &[Mat3<T>]| {
                let ok = |i: usize| log::angle_fast(&matmul_tn(&x[i], &y[i])).1;
                (0..n).filter(|&i| ok(i)).count()
            };
            assert!(
                n < 64 || (2 * fast(&a, &b) >= n && 2 * fast(&c, &b) >= n),
                "n={n}"
            );
            let mut d = vec![T::ZERO; n];
            let mut e = vec![false; n];
            let tested = |x: &Mat3<T>, y: &Mat3<T>, tol: Option<T>| match tol {
                Some(t) => rotation_test(x, t).and_then(|()| rotation_test(y, t)),
                None => Ok(()),
            };
            // One bad matrix, the last: a failure in a later chunk than the first.
            let mut late = b.clone();
            if let Some(m) = late.last_mut() {
                *m = m.map(|row| row.map(|x| -x));
            }
            for (x, y) in [
                (&a, &b),
                (&b, &a),
                (&c, &b),
                (&b, &c),
                (&b, &late),
                (&late, &b),
            ] {
                for tol in [None, Some(T::ROTATION_TOL)] {
                    for (name, f) in distance_builds::all::<T>() {
                        let got = f(x, y, &mut d, tol);
                        let want = |i: usize| {
                            tested(&x[i], &y[i], tol)
                                .map(|()| [super::super::distance(&x[i], &y[i])])
                        };
                        let d = d.as_chunks::<1>().0;
                        assert_checked(got, d, want, &format!("distance {name} {tol:?}"));
                    }
                    for (name, f) in approx_equal_builds::all::<T>() {
                        for atol in [T::from_f64(1e-3), T::ZERO, T::from_f64(3.0)] {
                            let got = f(x, y, &mut e, atol, tol);
                            let want = |i: usize| {
                                tested(&x[i], &y[i], tol).map(|()| {
                                    let e = super::super::approx_equal(&x[i], &y[i], Some(atol));
                                    [if e { T::ONE } else { T::ZERO }]
                                })
                            };
                            let e: Vec<[T; 1]> = e
                                .iter()
                                .map(|&b| [if b { T::ONE } else { T::ZERO }])
                                .collect();
                            assert_checked(got, &e, want, &format!("approx_equal {name}"));
                        }
                    }
                }
            }
            let v = vectors::<T>(n, seed + 4);
            let u = vectors::<T>(n, seed + 5);
            // Equivalent and nearly equivalent partners: v + 2π·v/|v|, v + tiny.
            let tau = T::from_f64(core::f64::consts::TAU);
            let eqv: Vec<Vec3<T>> = v
                .iter()
                .enumerate()
                .map(|(i, w)| {
                    let t = super::super::norm3(w);
                    let s = if i % 3 == 0 {
                        (t + tau) / t
                    } else {
                        T::ONE + T::from_f64(1e-7)
                    };
                    w.map(|x| x * s)
                })
                .collect();
            let fast = (0..n).filter(|&i| equivalence::angle_fast(&v[i], &u[i]).2);
            assert!(n < 64 || 2 * fast.count() >= n, "n={n}");
            for (x, y) in [(&v, &u), (&u, &v), (&v, &eqv), (&eqv, &v)] {
                for (name, f) in equivalent_builds::all::<T>() {
                    for tol in [None, Some(T::from_f64(1e-3)), Some(T::ZERO)] {
                        f(x, y, &mut e, tol);
                        for i in 0..n {
                            let want = super::super::equivalent(&x[i], &y[i], tol);
                            assert_eq!(e[i], want, "equivalent {name} i={i} {tol:?}");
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
