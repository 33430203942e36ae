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
//! batch::log(&g, &mut back, se3::Check::default()).unwrap();
//! assert_eq!(back[0], se3::log_checked(&g[0], 1e-5).unwrap());
//! ```

use super::{Invalid, Mat4, Mat6, Twist, kernels, kernels_jacobian};
use crate::batch::{same_len, try_map};
use crate::so3::Vec3;
use crate::so3::jacobian::Which;
use crate::{Check, Real};

/// Why a batch call failed: the slices differ in length, or an element is not a rigid motion.
pub type Error<T> = crate::BatchError<Invalid<T>>;

/// [`super::exp`] of each twist.
pub fn exp<T: Real>(xi: &[Twist<T>], out: &mut [Mat4<T>]) -> Result<(), Error<T>> {
    same_len(xi, out)?;
    kernels::exp_slice(xi, out);
    Ok(())
}

/// [`super::log`] of each motion after [`super::validated`]: checked (an error for the first
/// element that is not a rigid motion), with projected rotation blocks, or as is.
pub fn log<T: Real>(g: &[Mat4<T>], out: &mut [Twist<T>], check: Check<T>) -> Result<(), Error<T>> {
    let tol = match check {
        Check::Raise { tol } => Some(tol),
        Check::Unchecked => None,
        Check::Project => {
            return try_map(g, out, |m| {
                super::validated(m, check).map(|h| super::log(&h))
            });
        }
    };
    same_len(g, out)?;
    kernels::log_slice(g, out, tol).map_err(|(index, reason)| Error::Invalid { index, reason })
}

/// [`super::compose`] of each pair.
pub fn compose<T: Real>(a: &[Mat4<T>], b: &[Mat4<T>], out: &mut [Mat4<T>]) -> Result<(), Error<T>> {
    same_len(a, b)?;
    same_len(a, out)?;
    kernels::compose_slice(a, b, out);
    Ok(())
}

/// [`super::inverse`] of each motion.
pub fn inverse<T: Real>(g: &[Mat4<T>], out: &mut [Mat4<T>]) -> Result<(), Error<T>> {
    same_len(g, out)?;
    kernels::inverse_slice(g, out);
    Ok(())
}

/// [`super::act`] of each motion on its point.
pub fn act<T: Real>(g: &[Mat4<T>], x: &[Vec3<T>], out: &mut [Vec3<T>]) -> Result<(), Error<T>> {
    same_len(g, x)?;
    same_len(g, out)?;
    kernels::act_slice(g, x, out);
    Ok(())
}

/// [`super::adjoint`] of each motion.
pub fn adjoint<T: Real>(g: &[Mat4<T>], out: &mut [Mat6<T>]) -> Result<(), Error<T>> {
    same_len(g, out)?;
    kernels::adjoint_slice(g, out);
    Ok(())
}

/// `which` of each twist, by the vectorised kernel.
fn jacobian<T: Real>(xi: &[Twist<T>], out: &mut [Mat6<T>], which: Which) -> Result<(), Error<T>> {
    same_len(xi, out)?;
    kernels_jacobian::matrix_slice(xi, out, which);
    Ok(())
}

/// [`super::left_jacobian`] of each twist.
pub fn left_jacobian<T: Real>(xi: &[Twist<T>], out: &mut [Mat6<T>]) -> Result<(), Error<T>> {
    jacobian(xi, out, Which::Left)
}

/// [`super::right_jacobian`] of each twist.
pub fn right_jacobian<T: Real>(xi: &[Twist<T>], out: &mut [Mat6<T>]) -> Result<(), Error<T>> {
    jacobian(xi, out, Which::Right)
}

/// [`super::left_jacobian_inv`] of each twist.
pub fn left_jacobian_inv<T: Real>(xi: &[Twist<T>], out: &mut [Mat6<T>]) -> Result<(), Error<T>> {
    jacobian(xi, out, Which::LeftInv)
}

/// [`super::right_jacobian_inv`] of each twist.
pub fn right_jacobian_inv<T: Real>(xi: &[Twist<T>], out: &mut [Mat6<T>]) -> Result<(), Error<T>> {
    jacobian(xi, out, Which::RightInv)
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
        log(&g, &mut back, Check::default()).unwrap();
        for i in 0..3 {
            assert_eq!(g[i], super::super::exp(&xi[i]));
            assert_eq!(back[i], super::super::log(&g[i]));
        }
        let mut bad = g;
        bad[2][0][0] = 2.0;
        assert!(matches!(
            log(&bad, &mut back, Check::default()),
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
