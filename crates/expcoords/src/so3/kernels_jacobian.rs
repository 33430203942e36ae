//! Vectorised batch kernels of the SO(3) Jacobians, their inverses, their apply forms and the
//! derivative of exp (internal), on the block machinery of `simd.rs`.
//!
//! The fast path is the scalar functions' own (`jacobian.rs`, coefficients as in
//! `jacobian_coefficients.rs`: sin and cos of θ/2 by the polynomials, C and D by fitted
//! polynomials below θ = 2 and π), so every lane is bitwise the scalar function; tiny, huge and non-finite lanes,
//! and apply lanes whose result overflows, are recomputed by the scalar route.

use core::convert::Infallible;

use super::jacobian::{self, Which};
use super::{Mat3, Vec3};
use crate::Real;
use crate::simd::{Flat, Lane, blocks1, blocks2, kernel, m9};

/// One of the four Jacobian matrices.
struct Matrix(Which);

impl<T: Real> Lane<T, 3, 0, 0, 9> for Matrix {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, w: &[T; 3], _: &[T; 0], _: &[T; 0]) -> ([T; 9], bool) {
        let (m, good) = jacobian::matrix_fast(w, self.0);
        (m9(&m), good)
    }
    fn slow(&self, w: &[T; 3], _: &[T; 0], _: &[T; 0]) -> Result<[T; 9], Infallible> {
        Ok(m9(&jacobian::matrix_slow(w, self.0)))
    }
}

/// One of the four apply forms, `J(w)·v`.
struct Apply(Which);

impl<T: Real> Lane<T, 3, 3, 0, 3> for Apply {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, w: &[T; 3], v: &[T; 3], _: &[T; 0]) -> ([T; 3], bool) {
        jacobian::apply_fast(w, v, self.0)
    }
    fn slow(&self, w: &[T; 3], v: &[T; 3], _: &[T; 0]) -> Result<[T; 3], Infallible> {
        Ok(jacobian::apply_slow(w, v, self.0))
    }
}

/// [`super::exp_derivative`], the three matrices as 27 values.
struct ExpDerivative;

impl<T: Real> Lane<T, 3, 0, 0, 27> for ExpDerivative {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, w: &[T; 3], _: &[T; 0], _: &[T; 0]) -> ([T; 27], bool) {
        let (d, good) = jacobian::exp_derivative_fast(w);
        (flat27(&d), good)
    }
    fn slow(&self, w: &[T; 3], _: &[T; 0], _: &[T; 0]) -> Result<[T; 27], Infallible> {
        Ok(flat27(&jacobian::exp_derivative_slow(w)))
    }
}

#[inline(always)]
fn flat27<T: Real>(d: &[Mat3<T>; 3]) -> [T; 27] {
    core::array::from_fn(|k| d[k / 9][k / 3 % 3][k % 3])
}

#[inline(always)]
fn matrix_blocks<T: Real, const L: usize>(w: &[Vec3<T>], out: &mut [Mat3<T>], which: Which) {
    // One loop per Jacobian, so that `which` is a constant inside each.
    match which {
        Which::Left => blocks1::<T, _, L, 3, 9>(&Matrix(Which::Left), w, out.flat_mut()),
        Which::Right => blocks1::<T, _, L, 3, 9>(&Matrix(Which::Right), w, out.flat_mut()),
        Which::LeftInv => blocks1::<T, _, L, 3, 9>(&Matrix(Which::LeftInv), w, out.flat_mut()),
        Which::RightInv => blocks1::<T, _, L, 3, 9>(&Matrix(Which::RightInv), w, out.flat_mut()),
    }
}

#[inline(always)]
fn apply_blocks<T: Real, const L: usize>(
    w: &[Vec3<T>],
    v: &[Vec3<T>],
    out: &mut [Vec3<T>],
    which: Which,
) {
    match which {
        Which::Left => blocks2::<T, _, L, 3, 3, 3>(&Apply(Which::Left), w, v, out),
        Which::Right => blocks2::<T, _, L, 3, 3, 3>(&Apply(Which::Right), w, v, out),
        Which::LeftInv => blocks2::<T, _, L, 3, 3, 3>(&Apply(Which::LeftInv), w, v, out),
        Which::RightInv => blocks2::<T, _, L, 3, 3, 3>(&Apply(Which::RightInv), w, v, out),
    }
}

#[inline(always)]
fn exp_derivative_blocks<T: Real, const L: usize>(w: &[Vec3<T>], out: &mut [[Mat3<T>; 3]]) {
    blocks1::<T, _, L, 3, 27>(&ExpDerivative, w, out.as_flattened_mut().flat_mut())
}

kernel! {
    /// `out[i] = J(w[i])` for the Jacobian `which`.
    pub(crate) fn matrix_slice<T>(w: &[Vec3<T>], out: &mut [Mat3<T>], which: Which) -> ()
        = matrix_blocks in matrix_builds,
        lanes f32/f64: baseline 8/8, avx2 16/16, avx512 32/8,
}

kernel! {
    /// `out[i] = J(w[i])·v[i]` for the Jacobian `which`.
    pub(crate) fn apply_slice<T>(w: &[Vec3<T>], v: &[Vec3<T>], out: &mut [Vec3<T>], which: Which)
        -> ()
        = apply_blocks in apply_builds,
        lanes f32/f64: baseline 8/8, avx2 16/4, avx512 32/8,
}

kernel! {
    /// `out[i] = exp_derivative(w[i])`.
    pub(crate) fn exp_derivative_slice<T>(w: &[Vec3<T>], out: &mut [[Mat3<T>; 3]]) -> ()
        = exp_derivative_blocks in exp_derivative_builds,
        lanes f32/f64: baseline 8/8, avx2 8/4, avx512 0/0,
}

#[cfg(test)]
mod tests {
    //! Every compiled build against the scalar functions, bitwise (see `kernels.rs`).
    use super::*;
    use crate::simd::testing::{assert_bitwise, lengths, vectors};
    use crate::so3;

    const ALL: [Which; 4] = [Which::Left, Which::Right, Which::LeftInv, Which::RightInv];

    type MatrixFn<T> = fn(&Vec3<T>) -> Mat3<T>;
    type ApplyFn<T> = fn(&Vec3<T>, &Vec3<T>) -> Vec3<T>;

    fn scalar<T: Real>(which: Which) -> (MatrixFn<T>, ApplyFn<T>) {
        match which {
            Which::Left => (so3::left_jacobian, so3::left_jacobian_apply),
            Which::Right => (so3::right_jacobian, so3::right_jacobian_apply),
            Which::LeftInv => (so3::left_jacobian_inv, so3::left_jacobian_inv_apply),
            Which::RightInv => (so3::right_jacobian_inv, so3::right_jacobian_inv_apply),
        }
    }

    fn check_type<T: Real>() {
        for n in lengths() {
            let w = vectors::<T>(n, n as u64 + 11);
            let mut v = vectors::<T>(n, n as u64 + 12);
            // An overflowing y×(y×v) (the apply forms' own fallback) in some lanes.
            for x in v.iter_mut().skip(5).step_by(17) {
                *x = [
                    T::from_f64(if T::IS_F64 { 1e300 } else { 1e37 }),
                    x[1],
                    T::ZERO,
                ];
            }
            let mut m = vec![[[T::ZERO; 3]; 3]; n];
            let mut y = vec![[T::ZERO; 3]; n];
            for which in ALL {
                let (mf, af) = scalar::<T>(which);
                for (name, f) in matrix_builds::all::<T>() {
                    f(&w, &mut m, which);
                    assert_bitwise(m.flat::<9>(), |i| m9(&mf(&w[i])), name);
                }
                for (name, f) in apply_builds::all::<T>() {
                    f(&w, &v, &mut y, which);
                    assert_bitwise(&y, |i| af(&w[i], &v[i]), name);
                }
            }
            let mut d = vec![[[[T::ZERO; 3]; 3]; 3]; n];
            for (name, f) in exp_derivative_builds::all::<T>() {
                f(&w, &mut d);
                let got = d.as_flattened().flat::<27>();
                assert_bitwise(got, |i| flat27(&so3::exp_derivative(&w[i])), name);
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
