//! Vectorised batch kernels of the SE(3) Jacobians and their inverses (internal), on the block
//! machinery of `simd.rs`.
//!
//! The lane function is the scalar functions' own fast path (`se3/jacobian.rs`:
//! `J_l(ξ) = [[J_l(ω), Q], [0, J_l(ω)]]`, Barfoot eq. 7.85, Solà et al. arXiv:1812.01537
//! eqs. 179–180; the diagonal blocks by the SO(3) Jacobians' fast path, Q's coefficients c₁, c₂,
//! c₃ by the series below θ = 2.5 and the unit-axis closed forms above, sin and cos of θ/2 by the
//! polynomials). It applies where θ is in SO(3)'s fast range (1e-4 ≤ θ ≤ 2·SINCOS_MAX; f32
//! from 1e-2) and the top-right block came out finite; tiny, huge and non-finite lanes and those
//! whose block overflowed are recomputed by the scalar route, so every lane is bitwise the
//! scalar function.

use core::convert::Infallible;

use super::jacobian::{matrix_fast, matrix_slow};
use super::{Mat6, Twist};
use crate::Real;
use crate::simd::{Flat, Lane, blocks1, kernel};
use crate::so3::jacobian::Which;

/// One of the four SE(3) Jacobians, as 36 values (row-major).
struct Matrix(Which);

impl<T: Real> Lane<T, 6, 0, 0, 36> for Matrix {
    type Error = Infallible;
    #[inline(always)]
    fn fast(&self, xi: &[T; 6], _: &[T; 0], _: &[T; 0]) -> ([T; 36], bool) {
        let (m, good) = matrix_fast(xi, self.0);
        (flat36(&m), good)
    }
    fn slow(&self, xi: &[T; 6], _: &[T; 0], _: &[T; 0]) -> Result<[T; 36], Infallible> {
        Ok(flat36(&matrix_slow(xi, self.0)))
    }
}

#[inline(always)]
fn flat36<T: Real>(m: &Mat6<T>) -> [T; 36] {
    core::array::from_fn(|k| m[k / 6][k % 6])
}

#[inline(always)]
fn matrix_blocks<T: Real, const L: usize>(xi: &[Twist<T>], out: &mut [Mat6<T>], which: Which) {
    // One loop per Jacobian, so that `which` is a constant inside each.
    let out = out.flat_mut();
    match which {
        Which::Left => blocks1::<T, _, L, 6, 36>(&Matrix(Which::Left), xi, out),
        Which::Right => blocks1::<T, _, L, 6, 36>(&Matrix(Which::Right), xi, out),
        Which::LeftInv => blocks1::<T, _, L, 6, 36>(&Matrix(Which::LeftInv), xi, out),
        Which::RightInv => blocks1::<T, _, L, 6, 36>(&Matrix(Which::RightInv), xi, out),
    }
}

kernel! {
    /// `out[i] = J(xi[i])` for the SE(3) Jacobian `which`.
    pub(crate) fn matrix_slice<T>(xi: &[Twist<T>], out: &mut [Mat6<T>], which: Which) -> ()
        = matrix_blocks in matrix_builds,
        lanes f32/f64: baseline 8/4, avx2 8/4, avx512 0/0,
}

#[cfg(test)]
mod tests {
    //! Every compiled build against the scalar functions, bitwise (see `so3/kernels.rs`).
    use super::*;
    use crate::se3;
    use crate::simd::testing::{assert_bitwise, lengths, uniform, vectors};

    const ALL: [Which; 4] = [Which::Left, Which::Right, Which::LeftInv, Which::RightInv];

    fn scalar<T: Real>(which: Which) -> fn(&Twist<T>) -> Mat6<T> {
        match which {
            Which::Left => se3::left_jacobian,
            Which::Right => se3::right_jacobian,
            Which::LeftInv => se3::left_jacobian_inv,
            Which::RightInv => se3::right_jacobian_inv,
        }
    }

    /// Twists whose ω are `vectors` (every slow path of SO(3)) with, in some lanes, θ at the
    /// series switch 2.5 (± 1 ulp), near π and 2π, and v of every kind: ordinary, zero, huge
    /// (|v| near MAX, so that Q or −J⁻¹QJ⁻¹ overflows), NaN, ±∞.
    fn twists<T: Real>(n: usize, seed: u64) -> Vec<Twist<T>> {
        let w = vectors::<T>(n, seed);
        let mut next = uniform(seed + 1);
        let max = if T::IS_F64 { f64::MAX } else { f32::MAX as f64 };
        (0..n)
            .map(|i| {
                let mut v = [next(), next() * 2.0, next() * 0.5].map(T::from_f64);
                let mut w = w[i];
                match i % 7 {
                    2 => {
                        let t = match i / 7 % 5 {
                            0 => 2.5,
                            1 => 2.5f64.next_up(),
                            2 => 2.5f64.next_down(),
                            3 => core::f64::consts::PI,
                            _ => 2.0 * core::f64::consts::PI,
                        };
                        let t = T::from_f64(t);
                        w = [T::ZERO, T::ZERO, t];
                    }
                    5 => {
                        let x = match i / 7 % 5 {
                            0 => 0.0,
                            1 => max / 2.0,
                            2 => f64::NAN,
                            3 => f64::NEG_INFINITY,
                            _ => 1e30,
                        };
                        v = [T::from_f64(x), v[1], v[2]];
                    }
                    _ => {}
                }
                [v[0], v[1], v[2], w[0], w[1], w[2]]
            })
            .collect()
    }

    fn check_type<T: Real>() {
        for n in lengths() {
            let xi = twists::<T>(n, n as u64 + 21);
            let mut m = vec![[[T::ZERO; 6]; 6]; n];
            for which in ALL {
                let f = scalar::<T>(which);
                for (name, k) in matrix_builds::all::<T>() {
                    k(&xi, &mut m, which);
                    assert_bitwise(m.flat::<36>(), |i| flat36(&f(&xi[i])), name);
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
