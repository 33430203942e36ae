//! The rotation group SO(3) and its Lie algebra so(3) (MLS §2.2).
//!
//! Conventions: column vectors, active rotations, `R = exp(hat(w))`, matrices row-major
//! (`r[i][j]` is row `i`, column `j`). θ = |w| is the angle, w/θ the axis.
//!
//! * At θ = 0 the axis is arbitrary (exp's singularity at I, MLS §2.2 after Prop. 2.4);
//!   [`axis_angle`] returns (1, 0, 0).
//! * At exactly θ = π both ±w are logarithms; [`log`] returns the one whose first non-zero
//!   component is positive (scipy's canonical rule), for f32 and f64, batch and scalar alike.
//! * Non-finite input gives NaN output for that element, never a panic.

mod align;
mod axis_angle;
pub mod batch;
mod branch;
pub(crate) mod check;
mod davenport;
mod equivalence;
mod error;
mod euler;
pub(crate) mod exp;
mod group;
mod hat;
mod interp;
pub(crate) mod jacobian;
pub(crate) mod jacobian_coefficients;
mod kernels;
pub(crate) mod kernels_check;
mod kernels_distance;
mod kernels_euler;
mod kernels_group;
mod kernels_jacobian;
mod kernels_quat;
pub(crate) mod log;
mod mrp_gibbs;
mod norm;
mod polar;
mod quat_matrix;
pub(crate) mod quaternion;
mod symmetry;

pub use crate::Check;
pub use align::{AlignError, Alignment, align_vectors};
pub use axis_angle::{axis_angle, from_axis_angle};
pub use branch::{log_branch, log_near, nearest_equivalent, unwrap};
pub use check::{Diagnostics, diagnostics, first_invalid, is_rotation, log_checked, validated};
pub use davenport::{AxesError, Davenport, from_davenport, to_davenport, to_davenport_locked};
pub use equivalence::{angle_between, equivalent, equivalent_tol};
pub use error::{Error, Invalid};
pub use euler::{EulerSeq, from_euler, to_euler, to_euler_locked};
pub use exp::exp;
pub use group::{
    act, act_inverse, adjoint, approx_equal, approx_equal_tol, compose, distance, identity,
    inverse, magnitude, minus, plus,
};
pub use hat::{hat, skew_defect, vee, vee_checked};
pub use interp::{MEAN_MAX_ITERATIONS, MeanMethod, mean, slerp};
pub use jacobian::{
    exp_derivative, left_jacobian, left_jacobian_apply, left_jacobian_inv, left_jacobian_inv_apply,
    right_jacobian, right_jacobian_apply, right_jacobian_inv, right_jacobian_inv_apply,
};
pub use log::log;
pub use mrp_gibbs::{from_gibbs, from_mrp, to_gibbs, to_mrp};
pub(crate) use norm::{norm3, unit3};
pub use polar::nearest_rotation;
pub use quaternion::{Quat, from_quat, quat_from_rotvec, rotvec_from_quat, to_quat};
pub(crate) use quaternion::{norm4, qmul};
pub use symmetry::{PointGroup, reduce, reduce_indices};

/// A vector of ℝ³ (exponential coordinates, an axis, a point).
pub type Vec3<T> = [T; 3];
/// A 3×3 matrix, row-major: `m[i][j]` is row `i`, column `j`.
pub type Mat3<T> = [[T; 3]; 3];
