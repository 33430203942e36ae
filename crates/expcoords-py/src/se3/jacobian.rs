//! Bindings of `expcoords::se3`'s `jacobian.rs`: the left and right Jacobians of SE(3), their
//! inverses and the coupling block Q.

use expcoords::se3::{self, Mat6, Twist};
use expcoords::so3::Mat3;
use pyo3::prelude::*;

binding! {
    /// The left Jacobian of SE(3), ``[[J_l(omega), Q(v, omega)], [0, J_l(omega)]]`` (v, omega order).
    ///
    /// ``exp(xi + d) ~ exp(J_l(xi) d) exp(xi)`` to first order. The diagonal blocks are
    /// `so3.left_jacobian`; the coupling block Q (Barfoot eq. 7.86, Solà et al. eq. 180) has
    /// coefficients evaluated by Taylor series below |omega| = 1 (c1) and 2.5 (c2, c3) and closed
    /// forms above, so it is accurate at every angle (Sophus' Q is 1.3e-4 off at 1e-6).
    ///
    /// Parameters
    /// ----------
    /// xi : array_like, shape (..., 6)
    ///     Twists (v, omega).
    /// out : ndarray, shape (..., 6, 6), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 6, 6)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se3
    /// >>> J = se3.left_jacobian([1.0, 2.0, 3.0, 0.0, 0.0, 0.0])
    /// >>> J[:3, 3:]  # Q(v, 0) = hat(v) / 2
    /// array([[ 0. , -1.5,  1. ],
    ///        [ 1.5,  0. , -0.5],
    ///        [-1. ,  0.5,  0. ]])
    fn left_jacobian(xi: Twist<T>) -> Mat6<T>, out {
        se3::left_jacobian(xi)
    } kernel |xi, o| se3::batch::left_jacobian(xi, o)
}

binding! {
    /// The right Jacobian of SE(3), ``J_r(xi) = J_l(-xi)``.
    ///
    /// ``exp(xi + d) ~ exp(xi) exp(J_r(xi) d)`` to first order.
    ///
    /// Parameters
    /// ----------
    /// xi : array_like, shape (..., 6)
    ///     Twists (v, omega).
    /// out : ndarray, shape (..., 6, 6), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 6, 6)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se3
    /// >>> xi = np.array([0.1, 0.2, 0.3, -0.4, 0.5, 0.6])
    /// >>> bool(np.all(se3.right_jacobian(xi) == se3.left_jacobian(-xi)))
    /// True
    fn right_jacobian(xi: Twist<T>) -> Mat6<T>, out {
        se3::right_jacobian(xi)
    } kernel |xi, o| se3::batch::right_jacobian(xi, o)
}

binding! {
    /// The inverse left Jacobian of SE(3), ``[[Jl^-1, -Jl^-1 Q Jl^-1], [0, Jl^-1]]``.
    ///
    /// ``log(exp(d) g) ~ log(g) + J_l^-1(log g) d``. Genuine poles at |omega| = 2 pi k (k >= 1):
    /// huge but finite entries there, as for `so3.left_jacobian_inv`.
    ///
    /// Parameters
    /// ----------
    /// xi : array_like, shape (..., 6)
    ///     Twists (v, omega).
    /// out : ndarray, shape (..., 6, 6), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 6, 6)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se3
    /// >>> xi = np.array([0.3, -1.0, 0.2, 0.5, 0.1, -0.7])
    /// >>> bool(np.allclose(se3.left_jacobian_inv(xi) @ se3.left_jacobian(xi), np.eye(6)))
    /// True
    fn left_jacobian_inv(xi: Twist<T>) -> Mat6<T>, out {
        se3::left_jacobian_inv(xi)
    } kernel |xi, o| se3::batch::left_jacobian_inv(xi, o)
}

binding! {
    /// The inverse right Jacobian of SE(3), ``J_r^-1(xi) = J_l^-1(-xi)``.
    ///
    /// ``log(g exp(d)) ~ log(g) + J_r^-1(log g) d``.
    ///
    /// Parameters
    /// ----------
    /// xi : array_like, shape (..., 6)
    ///     Twists (v, omega).
    /// out : ndarray, shape (..., 6, 6), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 6, 6)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se3
    /// >>> xi = np.array([0.3, -1.0, 0.2, 0.5, 0.1, -0.7])
    /// >>> bool(np.allclose(se3.right_jacobian_inv(xi) @ se3.right_jacobian(xi), np.eye(6)))
    /// True
    fn right_jacobian_inv(xi: Twist<T>) -> Mat6<T>, out {
        se3::right_jacobian_inv(xi)
    } kernel |xi, o| se3::batch::right_jacobian_inv(xi, o)
}

binding! {
    /// The coupling block Q(v, omega) of the SE(3) left Jacobian, its top-right 3×3 block.
    ///
    /// ``Q = hat(v)/2 + c1 (W V + V W + W V W) + c2 (W² V + V W² − 3 W V W)
    /// + c3 (W V W² + W² V W)``, V = hat(v), W = hat(omega), θ = |omega|, c1 = (θ − sin θ)/θ³,
    /// c2 = (θ²/2 + cos θ − 1)/θ⁴, c3 = (2θ − 3 sin θ + θ cos θ)/(2θ⁵) (Barfoot eq. 7.86;
    /// Solà et al. eq. 180). The coefficients cancel catastrophically as written (Sophus' Q is
    /// 1.3e-4 off at θ = 1e-6): they are evaluated by Taylor series below θ = 1 (c1) and 2.5
    /// (c2, c3), switch points chosen from the measured errors of both sides, and above by the
    /// closed forms on the unit axis with scaled coefficients (nothing overflows for huge omega).
    /// Q is linear in v; ``Q(v, 0) = hat(v)/2`` exactly. Any finite twist gives no NaN; entries
    /// are at most about 3|v|. It is the block ``se3.left_jacobian(xi)[..., :3, 3:]``, bitwise.
    ///
    /// Parameters
    /// ----------
    /// xi : array_like, shape (..., 6)
    ///     Twists (v, omega).
    /// out : ndarray, shape (..., 3, 3), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 3, 3)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se3
    /// >>> se3.coupling([1.0, 2.0, 3.0, 0.0, 0.0, 0.0])  # hat(v) / 2
    /// array([[ 0. , -1.5,  1. ],
    ///        [ 1.5,  0. , -0.5],
    ///        [-1. ,  0.5,  0. ]])
    /// >>> xi = np.array([0.3, -0.2, 0.5, 0.4, 1.1, -0.7])
    /// >>> bool(np.all(se3.coupling(xi) == se3.left_jacobian(xi)[:3, 3:]))
    /// True
    fn coupling(xi: Twist<T>) -> Mat3<T>, out {
        se3::coupling(xi)
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(
        m,
        left_jacobian,
        right_jacobian,
        left_jacobian_inv,
        right_jacobian_inv,
        coupling
    );
    Ok(())
}
