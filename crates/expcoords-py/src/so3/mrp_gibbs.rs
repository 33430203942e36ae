//! Bindings of `expcoords::so3`'s `mrp_gibbs.rs`: modified Rodrigues parameters and Gibbs
//! vectors.

use expcoords::so3::{self, Mat3, Vec3};
use pyo3::prelude::*;

use crate::check::Mode;

binding! {
    /// Modified Rodrigues parameters ``tan(θ/4) axis`` of rotations, the shortest (norm <= 1).
    ///
    /// ``p = v / (|q| + w)`` of Shepperd's quaternion with w >= 0 (no cancellation). At θ = π,
    /// |p| = 1 and the sign follows `log`'s π-tie rule.
    ///
    /// Parameters
    /// ----------
    /// R : array_like, shape (..., 3, 3)
    /// check : {"raise", "project", "none"}, default "raise"
    ///     As for `log`.
    /// out : ndarray, shape (..., 3), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 3)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> so3.to_mrp(np.diag([1.0, -1.0, -1.0]))
    /// array([1., 0., 0.])
    fn to_mrp(R: Mat3<T>; check: &str = "raise" => Mode) -> Result<Vec3<T>>, out {
        so3::to_mrp(&so3::validated(R, check.get())?)
    } kernel |r, o| crate::check::fused(check, [(r, "R")], |c| so3::batch::to_mrp(r, o, c))
}

binding! {
    /// Rotation matrices of modified Rodrigues parameters ``p = tan(θ/4) axis``.
    ///
    /// Any finite p: for |p| > 1 the shadow set -p/|p|^2 (the same rotation) is used first, then
    /// the quaternion (1 - |p|^2, 2p). NaN or Inf gives NaN.
    ///
    /// Parameters
    /// ----------
    /// p : array_like, shape (..., 3)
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
    /// >>> from expcoords import so3
    /// >>> np.round(so3.log(so3.from_mrp([0.0, 0.0, np.tan(0.2)])), 15) + 0.0
    /// array([0. , 0. , 0.8])
    fn from_mrp(p: Vec3<T>) -> Mat3<T>, out {
        so3::from_mrp(p)
    } kernel |p, o| so3::batch::from_mrp(p, o)
}

binding! {
    /// Gibbs vectors (Cayley-Rodrigues parameters) ``tan(θ/2) axis`` of rotations.
    ///
    /// ``g = v / w`` of Shepperd's quaternion with w >= 0. Infinite at θ = π: each component is
    /// ±inf with the sign of the axis (`log`'s π-tie rule), or 0 where the axis component is 0.
    /// That keeps only the axis's signs: `from_gibbs` gives a half turn back only when the
    /// axis's non-zero components have equal magnitude (a coordinate axis, (1, 1, 0)/√2, ...);
    /// every θ < π round-trips. For half turns use MRP (`to_mrp`, |p| = 1 at π) or quaternions.
    ///
    /// Parameters
    /// ----------
    /// R : array_like, shape (..., 3, 3)
    /// check : {"raise", "project", "none"}, default "raise"
    ///     As for `log`.
    /// out : ndarray, shape (..., 3), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 3)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> so3.to_gibbs(np.diag([-1.0, 1.0, -1.0]))
    /// array([ 0., inf,  0.])
    fn to_gibbs(R: Mat3<T>; check: &str = "raise" => Mode) -> Result<Vec3<T>>, out {
        so3::to_gibbs(&so3::validated(R, check.get())?)
    } kernel |r, o| crate::check::fused(check, [(r, "R")], |c| so3::batch::to_gibbs(r, o, c))
}

binding! {
    /// Rotation matrices of Gibbs vectors ``g = tan(θ/2) axis``: the matrix of the quaternion (1, g).
    ///
    /// Any finite g, so ``from_gibbs(to_gibbs(R))`` returns R for every θ < π. Infinite
    /// components are the θ = π limit: the half turn about the axis of the signs of the infinite
    /// components. That is R again only where R's axis has non-zero components of equal
    /// magnitude (tan(π/2)·axis has lost the axis: the half turn about (1, 2, 2)/3 comes back as
    /// the one about (1, 1, 1)/√3); use MRP (`from_mrp`) or quaternions for half turns. NaN gives
    /// NaN.
    ///
    /// Parameters
    /// ----------
    /// g : array_like, shape (..., 3)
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
    /// >>> from expcoords import so3
    /// >>> so3.from_gibbs([0.0, 0.0, np.inf])
    /// array([[-1.,  0.,  0.],
    ///        [ 0., -1.,  0.],
    ///        [ 0.,  0.,  1.]])
    fn from_gibbs(g: Vec3<T>) -> Mat3<T>, out {
        so3::from_gibbs(g)
    } kernel |g, o| so3::batch::from_gibbs(g, o)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(m, to_mrp, from_mrp, to_gibbs, from_gibbs);
    Ok(())
}
