//! The rotation test of `check="raise"` over a batch (internal): `rotation_test` of every matrix
//! on the block machinery of `simd.rs`, stopping at the first matrix that fails.
//!
//! The test is [`super::check::rotation_test`]'s: det R ≤ 0 or max|RᵀR − I| > tol fails (the
//! Gram-matrix defect and c₀·(c₁ × c₂) of `defect_det`, branch-free). A lane with a non-finite
//! entry, or one that fails, is recomputed by the scalar test itself, which lets non-finite
//! matrices pass (their results are NaN, not errors) and returns the error of a failing one, so
//! the batch decides exactly as a loop of the scalar test.
//!
//! Run before a kernel that takes its input unchanged (`to_quat`, `to_mrp`, `to_gibbs`, `minus`,
//! `slerp`, ...): a loop of the scalar test was the larger part of those functions' time (f32
//! `to_quat`: ~11 ns of the 11.3 ns per element at N = 1e6).

use super::check::{defect_det, rotation_test};
use super::{Invalid, Mat3};
use crate::Real;
use crate::simd::{Flat, Lane, all_finite, blocks, kernel, mat3, none};

/// [`rotation_test`] at this tolerance.
struct Valid<T>(T);

impl<T: Real> Lane<T, 9, 0, 0, 0> for Valid<T> {
    type Error = Invalid<T>;
    #[inline(always)]
    fn fast(&self, m: &[T; 9], _: &[T; 0], _: &[T; 0]) -> ([T; 0], bool) {
        let (defect, det) = defect_det(&mat3(m));
        ([], all_finite(m) & !(det <= T::ZERO || defect > self.0))
    }
    fn slow(&self, m: &[T; 9], _: &[T; 0], _: &[T; 0]) -> Result<[T; 0], Invalid<T>> {
        rotation_test(&mat3(m), self.0).map(|()| [])
    }
}

#[inline(always)]
fn test_blocks<T: Real, const L: usize>(r: &[Mat3<T>], tol: T) -> Result<(), (usize, Invalid<T>)> {
    let n = r.len();
    // Zero-width results: the leaked vector allocates nothing.
    let out: &mut [[T; 0]] = alloc::vec::Vec::leak(alloc::vec![[]; n]);
    blocks::<T, _, L, 9, 0, 0, 0>(&Valid(tol), r.flat(), none(n), none(n), out)
}

kernel! {
    /// The first `r[i]` that fails [`rotation_test`] at `tol`, with why; `Ok` when none does.
    pub(crate) fn test_slice<T>(r: &[Mat3<T>], tol: T) -> Result<(), (usize, Invalid<T>)>
        = test_blocks in test_builds,
        lanes f32/f64: baseline 8/4, avx2 16/8, avx512 32/16,
}

#[cfg(test)]
mod tests {
    //! Every compiled build against a loop of the scalar test (see `kernels.rs`).
    use super::*;
    use crate::simd::testing::{lengths, matrices};

    fn check_type<T: Real>() {
        let tol = T::ROTATION_TOL;
        for n in lengths() {
            for kind in [None, Some(0), Some(1), Some(2), Some(3)] {
                let r = matrices::<T>(n, n as u64 + 7, kind);
                let want = r
                    .iter()
                    .enumerate()
                    .find_map(|(i, m)| rotation_test(m, tol).err().map(|e| (i, e)));
                for (name, f) in test_builds::all::<T>() {
                    assert_eq!(f(&r, tol).err(), want, "{name} n={n} kind={kind:?}");
                }
            }
        }
    }

    #[test]
    fn every_build_decides_as_the_scalar_test_f64() {
        check_type::<f64>();
    }

    #[test]
    fn every_build_decides_as_the_scalar_test_f32() {
        check_type::<f32>();
    }
}
