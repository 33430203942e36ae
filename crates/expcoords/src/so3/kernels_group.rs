//! Vectorised batch kernels of the group operations of SO(3) (internal): compose, inverse,
//! act, adjoint, plus, minus and slerp, on the block machinery of `simd.rs`.
//!
//! None of them needs a new approximation: each fast path is the scalar function's own
//! arithmetic (products of 3×3 matrices, and `exp.rs`/`log.rs`'s fast paths for plus, minus and
//! slerp), and the test that it applies is that every result is finite — which implies that
//! every input was (a non-finite entry of a factor reaches a whole row or column of a product,
//! and ∞·0 is NaN). The scalar functions are unchanged; a lane with a non-finite input or
//! result is recomputed by them.
//!
//! minus and slerp run in stages over chunks of 64 elements (the products into a buffer, then
//! the log kernel; then the plus kernel for slerp): one lane loop over all of it vectorised
//! badly (measured f64 minus 21.9 → 16.4 ns, slerp 130 → 40 ns, in-cache, AVX2). Each stage is
//! its scalar function bitwise, so the whole is.
//!
//! The checked forms (`check="raise"`, a tolerance given) test both matrices in the product
//! stage ([`products`], the rotation test fused in by `kernels_check::Checked`) and stop at the
//! first element whose test fails, with every result before it written.
//!
//! Lane counts were measured single-thread in-cache on the development machine (AVX2, 2 shared
//! cores; `examples/kernel_timing.rs`).

use core::convert::Infallible;

use super::kernels_check::{CheckResult, Checked, good};
use super::{Mat3, Vec3, exp};
use crate::Real;
use crate::linalg::{matmul, matmul_tn};
use crate::simd::{
    CHUNK, Flat, Lane, all_finite, blocks, blocks1, blocks2, kernel, m9, mat3, none,
};

/// [`super::compose`].
struct Compose;

impl<T: Real> Lane<T, 9, 9, 0, 9> for Compose {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, a: &[T; 9], b: &[T; 9], _: &[T; 0]) -> ([T; 9], bool) {
        let c = m9(&matmul(&mat3(a), &mat3(b)));
        (c, all_finite(&c))
    }
    fn slow(&self, a: &[T; 9], b: &[T; 9], _: &[T; 0]) -> Result<[T; 9], Infallible> {
        Ok(m9(&super::compose(&mat3(a), &mat3(b))))
    }
}

/// [`super::inverse`] (the transpose).
struct Inverse;

impl<T: Real> Lane<T, 9, 0, 0, 9> for Inverse {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, r: &[T; 9], _: &[T; 0], _: &[T; 0]) -> ([T; 9], bool) {
        let t = [r[0], r[3], r[6], r[1], r[4], r[7], r[2], r[5], r[8]];
        (t, all_finite(&t))
    }
    fn slow(&self, r: &[T; 9], _: &[T; 0], _: &[T; 0]) -> Result<[T; 9], Infallible> {
        Ok(m9(&super::inverse(&mat3(r))))
    }
}

/// [`super::adjoint`] (the matrix itself).
struct Adjoint;

impl<T: Real> Lane<T, 9, 0, 0, 9> for Adjoint {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, r: &[T; 9], _: &[T; 0], _: &[T; 0]) -> ([T; 9], bool) {
        (*r, all_finite(r))
    }
    fn slow(&self, r: &[T; 9], _: &[T; 0], _: &[T; 0]) -> Result<[T; 9], Infallible> {
        Ok(m9(&super::adjoint(&mat3(r))))
    }
}

/// [`super::act`].
struct Act;

impl<T: Real> Lane<T, 9, 3, 0, 3> for Act {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, r: &[T; 9], v: &[T; 3], _: &[T; 0]) -> ([T; 3], bool) {
        let row = |i: usize| (r[3 * i] * v[0] + r[3 * i + 1] * v[1]) + r[3 * i + 2] * v[2];
        let y = [row(0), row(1), row(2)];
        (y, all_finite(&y))
    }
    fn slow(&self, r: &[T; 9], v: &[T; 3], _: &[T; 0]) -> Result<[T; 3], Infallible> {
        Ok(super::act(&mat3(r), v))
    }
}

/// [`super::plus`]: `r · exp(w)` with exp's fast path.
struct Plus;

impl<T: Real> Lane<T, 9, 3, 0, 9> for Plus {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, r: &[T; 9], w: &[T; 3], _: &[T; 0]) -> ([T; 9], bool) {
        let (e, t) = exp::fast(w[0], w[1], w[2]);
        let c = m9(&matmul(&mat3(r), &e));
        (c, exp::in_fast_range(t) & all_finite(&c))
    }
    fn slow(&self, r: &[T; 9], w: &[T; 3], _: &[T; 0]) -> Result<[T; 9], Infallible> {
        Ok(m9(&super::plus(&mat3(r), w)))
    }
}

/// The relative rotation of the staged kernels: `aᵀb` (`AB`) or `bᵀa`, by [`matmul_tn`].
struct Tn<const AB: bool>;

impl<T: Real, const AB: bool> Lane<T, 9, 9, 0, 9> for Tn<AB> {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, a: &[T; 9], b: &[T; 9], _: &[T; 0]) -> ([T; 9], bool) {
        (self.product(a, b), true)
    }
    fn slow(&self, a: &[T; 9], b: &[T; 9], _: &[T; 0]) -> Result<[T; 9], Infallible> {
        Ok(self.product(a, b))
    }
}

impl<const AB: bool> Tn<AB> {
    #[inline(always)]
    fn product<T: Real>(&self, a: &[T; 9], b: &[T; 9]) -> [T; 9] {
        let (a, b) = (mat3(a), mat3(b));
        m9(&if AB {
            matmul_tn(&a, &b)
        } else {
            matmul_tn(&b, &a)
        })
    }
}

/// The first stage of minus, slerp and distance: `p[i] = aᵢᵀbᵢ` (`AB`) or `bᵢᵀaᵢ`. With a
/// tolerance, `aᵢ` and then `bᵢ` are tested first (`check="raise"`, on the block machinery);
/// the first failure stops it, with `p` written before it. Unchecked, a plain loop (the
/// products need no fix-up lanes).
#[inline(always)]
pub(crate) fn products<T: Real, const L: usize, const AB: bool>(
    a: &[Mat3<T>],
    b: &[Mat3<T>],
    p: &mut [Mat3<T>],
    tol: Option<T>,
) -> CheckResult<T> {
    match tol {
        None => {
            for ((pi, ai), bi) in p.iter_mut().zip(a).zip(b) {
                *pi = if AB {
                    matmul_tn(ai, bi)
                } else {
                    matmul_tn(bi, ai)
                };
            }
            Ok(())
        }
        Some(t) => {
            let k = Checked::<_, T, true>(&Tn::<AB>, t);
            blocks::<T, _, L, 9, 9, 0, 9>(&k, a.flat(), b.flat(), none(a.len()), p.flat_mut())
        }
    }
}

#[inline(always)]
fn compose_blocks<T: Real, const L: usize>(a: &[Mat3<T>], b: &[Mat3<T>], out: &mut [Mat3<T>]) {
    blocks2::<T, _, L, 9, 9, 9>(&Compose, a.flat(), b.flat(), out.flat_mut())
}

#[inline(always)]
fn inverse_blocks<T: Real, const L: usize>(r: &[Mat3<T>], out: &mut [Mat3<T>]) {
    blocks1::<T, _, L, 9, 9>(&Inverse, r.flat(), out.flat_mut())
}

#[inline(always)]
fn adjoint_blocks<T: Real, const L: usize>(r: &[Mat3<T>], out: &mut [Mat3<T>]) {
    blocks1::<T, _, L, 9, 9>(&Adjoint, r.flat(), out.flat_mut())
}

#[inline(always)]
fn act_blocks<T: Real, const L: usize>(r: &[Mat3<T>], v: &[Vec3<T>], out: &mut [Vec3<T>]) {
    blocks2::<T, _, L, 9, 3, 3>(&Act, r.flat(), v, out)
}

#[inline(always)]
fn plus_blocks<T: Real, const L: usize>(r: &[Mat3<T>], w: &[Vec3<T>], out: &mut [Mat3<T>]) {
    blocks2::<T, _, L, 9, 3, 9>(&Plus, r.flat(), w, out.flat_mut())
}

/// Minus by chunks: the products bᵀa into a buffer (`a`, `b` tested first with `tol`), then
/// the log kernel on them.
#[inline(always)]
fn minus_blocks<T: Real, const L: usize>(
    a: &[Mat3<T>],
    b: &[Mat3<T>],
    out: &mut [Vec3<T>],
    tol: Option<T>,
) -> CheckResult<T> {
    let mut p = [[[T::ZERO; 3]; 3]; CHUNK];
    for (base, ((a, b), out)) in a
        .chunks(CHUNK)
        .zip(b.chunks(CHUNK))
        .zip(out.chunks_mut(CHUNK))
        .enumerate()
    {
        let p = &mut p[..a.len()];
        let r = products::<T, L, false>(a, b, p, tol);
        let n = good(&r, a.len());
        super::kernels::log_blocks::<T, L>(&p[..n], &mut out[..n], None).unwrap_or(());
        r.map_err(|(i, e)| (base * CHUNK + i, e))?;
    }
    Ok(())
}

/// Slerp by chunks: log of r1ᵀr2 (as minus; `a`, `b` tested first with `tol`), scaled by t,
/// then r1·exp (the plus kernel); the endpoints t = 0 and t = 1 are then set as the scalar
/// function returns them. Each stage is its scalar function bitwise, so the whole is
/// (non-finite input reaches every entry through both stages, as in the scalar function's
/// test).
#[inline(always)]
fn slerp_blocks<T: Real, const L: usize>(
    a: &[Mat3<T>],
    b: &[Mat3<T>],
    t: &[T],
    out: &mut [Mat3<T>],
    tol: Option<T>,
) -> CheckResult<T> {
    let mut p = [[[T::ZERO; 3]; 3]; CHUNK];
    let mut w = [[T::ZERO; 3]; CHUNK];
    for (base, (((a, b), t), out)) in a
        .chunks(CHUNK)
        .zip(b.chunks(CHUNK))
        .zip(t.chunks(CHUNK))
        .zip(out.chunks_mut(CHUNK))
        .enumerate()
    {
        let r = products::<T, L, true>(a, b, &mut p[..a.len()], tol);
        let n = good(&r, a.len());
        let (w, t, out) = (&mut w[..n], &t[..n], &mut out[..n]);
        super::kernels::log_blocks::<T, L>(&p[..n], w, None).unwrap_or(());
        for (wi, &ti) in w.iter_mut().zip(t) {
            *wi = [ti * wi[0], ti * wi[1], ti * wi[2]];
        }
        plus_blocks::<T, L>(&a[..n], w, out);
        for (k, &ti) in t.iter().enumerate() {
            if ti == T::ZERO || ti == T::ONE {
                out[k] = super::slerp(&a[k], &b[k], ti);
            }
        }
        r.map_err(|(i, e)| (base * CHUNK + i, e))?;
    }
    Ok(())
}

kernel! {
    /// `out[i] = compose(a[i], b[i])` for equal-length slices.
    pub(crate) fn compose_slice<T>(a: &[Mat3<T>], b: &[Mat3<T>], out: &mut [Mat3<T>]) -> ()
        = compose_blocks in compose_builds,
        lanes f32/f64: baseline 8/4, avx2 8/4, avx512 0/8,
}

kernel! {
    /// `out[i] = inverse(r[i])`.
    pub(crate) fn inverse_slice<T>(r: &[Mat3<T>], out: &mut [Mat3<T>]) -> ()
        = inverse_blocks in inverse_builds,
        lanes f32/f64: baseline 8/4, avx2 8/4, avx512 0/0,
}

kernel! {
    /// `out[i] = adjoint(r[i])`.
    pub(crate) fn adjoint_slice<T>(r: &[Mat3<T>], out: &mut [Mat3<T>]) -> ()
        = adjoint_blocks in adjoint_builds,
        lanes f32/f64: baseline 8/4, avx2 8/4, avx512 16/8,
}

kernel! {
    /// `out[i] = act(r[i], v[i])`.
    pub(crate) fn act_slice<T>(r: &[Mat3<T>], v: &[Vec3<T>], out: &mut [Vec3<T>]) -> ()
        = act_blocks in act_builds,
        lanes f32/f64: baseline 8/4, avx2 8/4, avx512 16/8,
}

kernel! {
    /// `out[i] = plus(r[i], w[i])`.
    pub(crate) fn plus_slice<T>(r: &[Mat3<T>], w: &[Vec3<T>], out: &mut [Mat3<T>]) -> ()
        = plus_blocks in plus_builds,
        lanes f32/f64: baseline 8/8, avx2 16/4, avx512 32/8,
}

kernel! {
    /// `out[i] = minus(a[i], b[i])`, both tested first when `tol` is given (the first failure
    /// stops it).
    pub(crate) fn minus_slice<T>(a: &[Mat3<T>], b: &[Mat3<T>], out: &mut [Vec3<T>],
        tol: Option<T>) -> CheckResult<T>
        = minus_blocks in minus_builds,
        lanes f32/f64: baseline 16/8, avx2 16/8, avx512 32/16,
}

kernel! {
    /// `out[i] = slerp(a[i], b[i], t[i])`, `a[i]` and `b[i]` tested first when `tol` is given
    /// (the first failure stops it).
    pub(crate) fn slerp_slice<T>(a: &[Mat3<T>], b: &[Mat3<T>], t: &[T], out: &mut [Mat3<T>],
        tol: Option<T>) -> CheckResult<T>
        = slerp_blocks in slerp_builds,
        lanes f32/f64: baseline 8/8, avx2 16/8, avx512 32/16,
}

#[cfg(test)]
mod tests {
    //! Every compiled build against the scalar functions, bitwise (see `kernels.rs`).
    use super::*;
    use crate::simd::testing::{assert_bitwise, lengths, matrices, uniform, vectors};
    use crate::so3::check::rotation_test;
    use crate::so3::kernels_check::testing::assert_checked;

    fn check_type<T: Real>() {
        for n in lengths() {
            let seed = n as u64;
            let a = matrices::<T>(n, seed + 1, Some(3));
            let b = matrices::<T>(n, seed + 2, Some(2));
            let w = vectors::<T>(n, seed + 3);
            let mut next = uniform(seed + 4);
            let t: Vec<T> = (0..n)
                .map(|i| match i % 13 {
                    3 => T::ZERO,
                    7 => T::ONE,
                    11 => T::NAN,
                    _ => T::from_f64(next() * 1.5),
                })
                .collect();
            let mut m = vec![[[T::ZERO; 3]; 3]; n];
            let mut v = vec![[T::ZERO; 3]; n];
            for (name, f) in compose_builds::all::<T>() {
                f(&a, &b, &mut m);
                let want = |i: usize| m9(&super::super::compose(&a[i], &b[i]));
                assert_bitwise(m.flat::<9>(), want, &format!("compose {name}"));
            }
            for (name, f) in inverse_builds::all::<T>() {
                f(&a, &mut m);
                let want = |i: usize| m9(&super::super::inverse(&a[i]));
                assert_bitwise(m.flat::<9>(), want, &format!("inverse {name}"));
            }
            for (name, f) in adjoint_builds::all::<T>() {
                f(&b, &mut m);
                let want = |i: usize| m9(&super::super::adjoint(&b[i]));
                assert_bitwise(m.flat::<9>(), want, &format!("adjoint {name}"));
            }
            for (name, f) in act_builds::all::<T>() {
                f(&a, &w, &mut v);
                let want = |i: usize| super::super::act(&a[i], &w[i]);
                assert_bitwise(&v, want, &format!("act {name}"));
            }
            for (name, f) in plus_builds::all::<T>() {
                f(&b, &w, &mut m);
                let want = |i: usize| m9(&super::super::plus(&b[i], &w[i]));
                assert_bitwise(m.flat::<9>(), want, &format!("plus {name}"));
            }
            let tested = |x: &Mat3<T>, y: &Mat3<T>, tol: Option<T>| match tol {
                Some(t) => rotation_test(x, t).and_then(|()| rotation_test(y, t)),
                None => Ok(()),
            };
            let c = matrices::<T>(n, seed + 5, None);
            let d = matrices::<T>(n, seed + 6, Some((n % 4) as u8));
            // One bad matrix, the last: a failure in a later chunk than the first.
            let mut late = c.clone();
            if let Some(m) = late.last_mut() {
                *m = m.map(|row| row.map(|x| x * T::from_f64(1.5)));
            }
            for tol in [None, Some(T::ROTATION_TOL)] {
                for (x, y) in [(&a, &b), (&c, &d), (&d, &c), (&c, &late), (&late, &c)] {
                    for (name, f) in minus_builds::all::<T>() {
                        let got = f(x, y, &mut v, tol);
                        let want = |i: usize| {
                            tested(&x[i], &y[i], tol).map(|()| super::super::minus(&x[i], &y[i]))
                        };
                        assert_checked(got, &v, want, &format!("minus {name} {tol:?}"));
                    }
                }
                for (x, y) in [
                    (&a, &c),
                    (&c, &b),
                    (&c, &a),
                    (&c, &d),
                    (&d, &c),
                    (&c, &late),
                ] {
                    for (name, f) in slerp_builds::all::<T>() {
                        let got = f(x, y, &t, &mut m, tol);
                        let want = |i: usize| {
                            tested(&x[i], &y[i], tol)
                                .map(|()| m9(&super::super::slerp(&x[i], &y[i], t[i])))
                        };
                        let what = format!("slerp {name} {tol:?}");
                        assert_checked(got, m.flat::<9>(), want, &what);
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
