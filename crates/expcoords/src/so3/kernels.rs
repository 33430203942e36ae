//! Vectorised batch kernels with run-time CPU dispatch (internal).
//!
//! Each kernel runs the branch-free fast path of `exp.rs`/`log.rs`/`check.rs` in a loop over
//! blocks of 4 to 32 elements laid out as structure-of-arrays (the loop the compiler turns into
//! SIMD instructions), then recomputes with the scalar function the few lanes outside the fast
//! path (tiny, huge, non-finite, half-turn ties, failed checks). The single-element functions
//! run the same fast path, so the results are bitwise those of the single-element functions.
//!
//! On x86-64 the same code is compiled again for AVX2 and for AVX-512F, and the best one for
//! this CPU is picked at run time, so one portable build is fast everywhere. All builds do the
//! same IEEE operations in the same order (Rust never contracts to FMA, and `sqrt`, division
//! and `floor` are correctly rounded in every instruction set), so they round identically.
//!
//! Block sizes, measured single-thread when they were chosen (ns per element, in-cache, on the
//! project's Xeon; what one vector register holds is not always fastest):
//!
//! | kernel | baseline | AVX2 | AVX-512F |
//! |---|---|---|---|
//! | exp f64 | 8 | 4 (11.7; 8 lanes: 16.2) | not used (8 lanes 15.6, 16: 15.4) |
//! | exp f32 | 8 | 16 (8.4) | 32 (5.9) |
//! | log f64 | 8 | 8 (19.7) | 16 (12.9) |
//! | log f32 | 16 | 16 (8.3) | 32 (4.7) |

use core::convert::Infallible;

use super::kernels_check::{CheckResult, checked1};
use super::{Mat3, Vec3, exp, log};
use crate::Real;
use crate::simd::{Flat, Lane, blocks1, kernel, m9, mat3};

/// [`super::exp`].
struct Exp;

impl<T: Real> Lane<T, 3, 0, 0, 9> for Exp {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, w: &[T; 3], _: &[T; 0], _: &[T; 0]) -> ([T; 9], bool) {
        let (m, t) = exp::fast(w[0], w[1], w[2]);
        (m9(&m), exp::in_fast_range(t))
    }
    fn slow(&self, w: &[T; 3], _: &[T; 0], _: &[T; 0]) -> Result<[T; 9], Infallible> {
        Ok(m9(&exp::slow(w)))
    }
}

/// [`super::log`].
struct Log;

impl<T: Real> Lane<T, 9, 0, 0, 3> for Log {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, m: &[T; 9], _: &[T; 0], _: &[T; 0]) -> ([T; 3], bool) {
        let (w, qw, size) = log::fast(&mat3(m));
        (w, log::in_fast_range(qw, size))
    }
    fn slow(&self, m: &[T; 9], _: &[T; 0], _: &[T; 0]) -> Result<[T; 3], Infallible> {
        Ok(log::slow(&mat3(m)))
    }
}

#[inline(always)]
fn exp_blocks<T: Real, const L: usize>(w: &[Vec3<T>], out: &mut [Mat3<T>]) {
    blocks1::<T, _, L, 3, 9>(&Exp, w, out.flat_mut())
}

/// The log kernel; with a tolerance, [`super::log_checked`]'s test fused in
/// (`kernels_check::checked1`).
#[inline(always)]
pub(super) fn log_blocks<T: Real, const L: usize>(
    r: &[Mat3<T>],
    out: &mut [Vec3<T>],
    tol: Option<T>,
) -> CheckResult<T> {
    checked1::<T, _, L, 3>(&Log, r.flat(), out, tol)
}

kernel! {
    /// `out[i] = exp(w[i])` for equal-length slices.
    pub(crate) fn exp_slice<T>(w: &[Vec3<T>], out: &mut [Mat3<T>]) -> ()
        = exp_blocks in exp_builds,
        lanes f32/f64: baseline 8/8, avx2 16/4, avx512 32/0,
}

kernel! {
    /// `out[i] = log(r[i])` (checked with `tol` when given; unchecked otherwise); the first
    /// invalid element stops the loop.
    pub(crate) fn log_slice<T>(r: &[Mat3<T>], out: &mut [Vec3<T>], tol: Option<T>) -> CheckResult<T>
        = log_blocks in log_builds,
        lanes f32/f64: baseline 16/8, avx2 16/8, avx512 32/16,
}

#[cfg(test)]
mod tests {
    //! Every compiled build (not only the one `isa()` picks here) against the scalar functions,
    //! bitwise, over lengths that fill whole blocks of every size and leave every remainder, on
    //! inputs that send lanes down every slow path.
    use super::*;
    use crate::simd::testing::{assert_bitwise, lengths, matrices, vectors};

    fn check_type<T: Real>() {
        for (name, exp_fn) in exp_builds::all::<T>() {
            for n in lengths() {
                let w = vectors::<T>(n, n as u64 + 1);
                let mut r = vec![[[T::ZERO; 3]; 3]; n];
                exp_fn(&w, &mut r);
                assert_bitwise(r.flat::<9>(), |i| m9(&super::super::exp(&w[i])), name);
            }
        }
        for (name, log_fn) in log_builds::all::<T>() {
            for n in lengths() {
                for kind in [None, Some(0), Some(1), Some(2), Some(3)] {
                    let m = matrices::<T>(n, n as u64 + 7, kind);
                    for tol in [None, Some(T::ROTATION_TOL)] {
                        let mut out = vec![[T::ZERO; 3]; n];
                        let got = log_fn(&m, &mut out, tol);
                        let want = |i: usize| match tol {
                            Some(t) => super::super::log_checked(&m[i], t),
                            None => Ok(super::super::log(&m[i])),
                        };
                        let first_err = (0..n).find_map(|i| want(i).err().map(|e| (i, e)));
                        let upto = first_err.map_or(n, |(i, _)| i);
                        assert_bitwise(&out[..upto], |i| want(i).unwrap(), name);
                        match first_err {
                            None => assert!(got.is_ok(), "{name} n={n}"),
                            Some((i, e)) => {
                                let (gi, ge) = got.unwrap_err();
                                assert_eq!(gi, i, "{name} n={n}");
                                assert_eq!(format!("{ge:?}"), format!("{e:?}"), "{name} n={n}");
                            }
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
