//! The rotation test of `check="raise"` over a batch (internal): `rotation_test` of every matrix
//! on the block machinery of `simd.rs`, stopping at the first matrix that fails.
//!
//! The test is [`super::check::rotation_test`]'s: det R ≤ 0 or max|RᵀR − I| > tol fails (the
//! Gram-matrix defect and c₀·(c₁ × c₂) of `defect_det`, branch-free). A lane with a non-finite
//! entry, or one that fails, is recomputed by the scalar test itself, which lets non-finite
//! matrices pass (their results are NaN, not errors) and returns the error of a failing one, so
//! the batch decides exactly as a loop of the scalar test.
//!
//! [`Checked`] fuses the same test into another kernel (`to_quat`, `to_mrp`, `to_gibbs`,
//! `to_euler`, the product stage of `minus`, `distance`, `approx_equal`, `slerp`): the test then
//! reads the matrices that the kernel's block has already transposed, in `Lane::accept`'s lane
//! loop (a separate pass over the batch cost f32 `minus` 3 ns of its 8 per element at
//! N = 1e6, two threads; fused, ~0.3 ns per matrix, as the checked log).

use core::convert::Infallible;

use super::check::{defect_det, rotation_test};
use super::{Invalid, Mat3};
use crate::Real;
use crate::simd::{Flat, Lane, all_finite, blocks, blocks1, kernel, mat3, none};

/// The result of a checked kernel: the first element that is not a rotation, with why.
pub(crate) type CheckResult<T> = Result<(), (usize, Invalid<T>)>;

/// How many elements of a stage are good: all, or those before the first failure.
#[inline(always)]
pub(crate) fn good<T>(r: &CheckResult<T>, n: usize) -> usize {
    r.as_ref().map_or_else(|&(i, _)| i, |()| n)
}

/// Whether `m` passes [`rotation_test`] at `tol` on the fast path: det > 0 and
/// max|RᵀR − I| ≤ `tol`, branch-free. A non-finite matrix may pass or not here (a NaN defect
/// passes, an infinite one fails); either way the decision is the scalar test's, which lets
/// every non-finite matrix pass (NaN in, NaN out), and whether its result comes from the fast
/// path is for the kernel's own `fast` flag to say.
#[inline(always)]
pub(crate) fn passes<T: Real>(m: &[T; 9], tol: T) -> bool {
    let (defect, det) = defect_det(&mat3(m));
    !(det <= T::ZERO || defect > tol)
}

/// [`rotation_test`] at this tolerance.
struct Valid<T>(T);

impl<T: Real> Lane<T, 9, 0, 0, 0> for Valid<T> {
    type Error = Invalid<T>;
    #[inline(always)]
    fn fast(&self, m: &[T; 9], _: &[T; 0], _: &[T; 0]) -> ([T; 0], bool) {
        ([], all_finite(m) & passes(m, self.0))
    }
    fn slow(&self, m: &[T; 9], _: &[T; 0], _: &[T; 0]) -> Result<[T; 0], Invalid<T>> {
        rotation_test(&mat3(m), self.0).map(|()| [])
    }
}

/// The infallible kernel `K` with [`rotation_test`] at tolerance `.1` of its first input
/// (`BOTH = false`) or of its first two (`true`), both 3×3 matrices: the element function
/// `validated(a)?; validated(b)?; k(a, b, c)` of `check="raise"`. The test runs in
/// `accept`'s lane loop over the block `fast` read; `slow` tests in the element function's
/// order (the first input, then the second) and then runs `K`'s scalar function, so a batch
/// fails at the same element with the same error as a loop of the element function.
pub(crate) struct Checked<'a, K, T, const BOTH: bool>(pub &'a K, pub T);

impl<T: Real, K, const B: usize, const C: usize, const M: usize> Lane<T, 9, B, C, M>
    for Checked<'_, K, T, false>
where
    K: Lane<T, 9, B, C, M, Error = Infallible>,
{
    type Error = Invalid<T>;
    #[inline(always)]
    fn fast(&self, a: &[T; 9], b: &[T; B], c: &[T; C]) -> ([T; M], bool) {
        self.0.fast(a, b, c)
    }
    #[inline(always)]
    fn accept(&self, a: &[T; 9], b: &[T; B], c: &[T; C]) -> bool {
        self.0.accept(a, b, c) & passes(a, self.1)
    }
    fn slow(&self, a: &[T; 9], b: &[T; B], c: &[T; C]) -> Result<[T; M], Invalid<T>> {
        rotation_test(&mat3(a), self.1)?;
        let Ok(v) = self.0.slow(a, b, c);
        Ok(v)
    }
}

impl<T: Real, K, const C: usize, const M: usize> Lane<T, 9, 9, C, M> for Checked<'_, K, T, true>
where
    K: Lane<T, 9, 9, C, M, Error = Infallible>,
{
    type Error = Invalid<T>;
    #[inline(always)]
    fn fast(&self, a: &[T; 9], b: &[T; 9], c: &[T; C]) -> ([T; M], bool) {
        self.0.fast(a, b, c)
    }
    #[inline(always)]
    fn accept(&self, a: &[T; 9], b: &[T; 9], c: &[T; C]) -> bool {
        self.0.accept(a, b, c) & passes(a, self.1) & passes(b, self.1)
    }
    fn slow(&self, a: &[T; 9], b: &[T; 9], c: &[T; C]) -> Result<[T; M], Invalid<T>> {
        rotation_test(&mat3(a), self.1)?;
        rotation_test(&mat3(b), self.1)?;
        let Ok(v) = self.0.slow(a, b, c);
        Ok(v)
    }
}

/// `k` over a slice of matrices, with the rotation test at `tol` fused in when given (the
/// first failure stops it, every result before it written).
#[inline(always)]
pub(crate) fn checked1<T, K, const L: usize, const M: usize>(
    k: &K,
    r: &[[T; 9]],
    out: &mut [[T; M]],
    tol: Option<T>,
) -> CheckResult<T>
where
    T: Real,
    K: Lane<T, 9, 0, 0, M, Error = Infallible>,
{
    let n = r.len();
    match tol {
        None => {
            blocks1::<T, _, L, 9, M>(k, r, out);
            Ok(())
        }
        Some(t) => {
            blocks::<T, _, L, 9, 0, 0, M>(&Checked::<_, T, false>(k, t), r, none(n), none(n), out)
        }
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

/// Test support of the checked kernels.
#[cfg(test)]
pub(crate) mod testing {
    use super::*;
    use crate::simd::testing::assert_bitwise;

    /// Asserts a checked kernel's outcome `got` (results in `out`) against a loop of its element
    /// function `want` (the rotation test of each matrix argument, then the function): the same
    /// first failure, index and error, and bitwise `want`'s results before it.
    pub(crate) fn assert_checked<T: Real, const M: usize>(
        got: Result<(), (usize, Invalid<T>)>,
        out: &[[T; M]],
        want: impl Fn(usize) -> Result<[T; M], Invalid<T>>,
        what: &str,
    ) {
        let n = out.len();
        let first = (0..n).find_map(|i| want(i).err().map(|e| (i, e)));
        assert_eq!(got.err(), first, "{what} n={n}");
        let upto = first.map_or(n, |(i, _)| i);
        assert_bitwise(&out[..upto], |i| want(i).unwrap(), what);
    }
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
