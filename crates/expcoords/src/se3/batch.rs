//! Batch forms over slices: element `i` of the output is the single-element function of element
//! `i` of the input(s), bitwise. Serial; parallelise by splitting the slices.
//!
//! ```
//! use expcoords::se3::{self, batch};
//! let xi = [[0.1f64, 0.2, 0.3, 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]];
//! let mut g = [[[0.0; 4]; 4]; 2];
//! batch::exp(&xi, &mut g).unwrap();
//! assert_eq!(g[1], se3::exp(&xi[1]));
//! let mut back = [[0.0; 6]; 2];
//! batch::log(&g, &mut back, Some(1e-5)).unwrap();
//! assert_eq!(back[0], se3::log_checked(&g[0], 1e-5).unwrap());
//! ```

use super::{Invalid, Mat4, Mat6, Twist};
use crate::Real;
use crate::so3::Vec3;
use crate::so3::batch::{LengthError, map, map2, same_len};

/// Why a batch call failed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Error<T> {
    /// The slices differ in length.
    Length {
        /// Length of the first input.
        input: usize,
        /// Length of the slice that differs.
        output: usize,
    },
    /// Element `index` is not a rigid motion.
    Invalid {
        /// The first bad element.
        index: usize,
        /// What is wrong with it.
        reason: Invalid<T>,
    },
}

impl<T> LengthError for Error<T> {
    fn length(input: usize, output: usize) -> Self {
        Error::Length { input, output }
    }
}

/// [`super::exp`] of each twist.
pub fn exp<T: Real>(xi: &[Twist<T>], out: &mut [Mat4<T>]) -> Result<(), Error<T>> {
    map(xi, out, super::exp)
}

/// [`super::log`] of each motion, validated with [`super::log_checked`] when `tol` is given.
pub fn log<T: Real>(g: &[Mat4<T>], out: &mut [Twist<T>], tol: Option<T>) -> Result<(), Error<T>> {
    same_len(g, out)?;
    for (index, (o, m)) in out.iter_mut().zip(g).enumerate() {
        *o = match tol {
            Some(t) => {
                super::log_checked(m, t).map_err(|reason| Error::Invalid { index, reason })?
            }
            None => super::log(m),
        };
    }
    Ok(())
}

/// [`super::compose`] of each pair.
pub fn compose<T: Real>(a: &[Mat4<T>], b: &[Mat4<T>], out: &mut [Mat4<T>]) -> Result<(), Error<T>> {
    map2(a, b, out, super::compose)
}

/// [`super::inverse`] of each motion.
pub fn inverse<T: Real>(g: &[Mat4<T>], out: &mut [Mat4<T>]) -> Result<(), Error<T>> {
    map(g, out, super::inverse)
}

/// [`super::act`] of each motion on its point.
pub fn act<T: Real>(g: &[Mat4<T>], x: &[Vec3<T>], out: &mut [Vec3<T>]) -> Result<(), Error<T>> {
    map2(g, x, out, super::act)
}

/// [`super::adjoint`] of each motion.
pub fn adjoint<T: Real>(g: &[Mat4<T>], out: &mut [Mat6<T>]) -> Result<(), Error<T>> {
    map(g, out, super::adjoint)
}

/// [`super::left_jacobian`] of each twist.
pub fn left_jacobian<T: Real>(xi: &[Twist<T>], out: &mut [Mat6<T>]) -> Result<(), Error<T>> {
    map(xi, out, super::left_jacobian)
}

/// [`super::right_jacobian`] of each twist.
pub fn right_jacobian<T: Real>(xi: &[Twist<T>], out: &mut [Mat6<T>]) -> Result<(), Error<T>> {
    map(xi, out, super::right_jacobian)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batch_equals_scalar_and_reports_the_first_bad_index() {
        let xi = [
            [0.3f64, -1.0, 2.0, 0.5, -0.2, 2.9],
            [0.0; 6],
            [1e3, 0.0, 0.0, 1e-9, 0.0, 0.0],
        ];
        let mut g = [[[0.0; 4]; 4]; 3];
        exp(&xi, &mut g).unwrap();
        let mut back = [[0.0; 6]; 3];
        log(&g, &mut back, Some(1e-5)).unwrap();
        for i in 0..3 {
            assert_eq!(g[i], super::super::exp(&xi[i]));
            assert_eq!(back[i], super::super::log(&g[i]));
        }
        let mut bad = g;
        bad[2][0][0] = 2.0;
        assert!(matches!(
            log(&bad, &mut back, Some(1e-5)),
            Err(Error::Invalid { index: 2, .. })
        ));
        assert!(matches!(
            exp(&xi, &mut g[..2]),
            Err(Error::Length {
                input: 3,
                output: 2
            })
        ));
    }
}
