//! Bindings of `expcoords::so3`'s `align.rs`: Wahba's problem for any batch of vector sets
//! (scipy's `Rotation.align_vectors`), with scipy's return values and warning.

use core::sync::atomic::{AtomicBool, Ordering};

use expcoords::so3::{self, AlignError, Mat3, Vec3};
use numpy::PyArrayDyn;
use pyo3::exceptions::{PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::arrays::{batch_shape, broadcast_shapes, fresh_slice, new_array, shape_str};
use crate::dtype::{Float, Floats, promote};
use crate::map::{Arg, Batch, Failed, shown_outs};

/// Why one problem of the batch failed.
#[derive(Clone, Copy)]
enum Fail {
    Core(AlignError),
    /// `return_sensitivity=True` for a problem without a sensitivity matrix.
    NoSensitivity,
}

impl Failed for Fail {
    fn arg(&self) -> Option<&'static str> {
        match self {
            Fail::Core(AlignError::NegativeWeight { .. } | AlignError::InfiniteWeights)
            | Fail::NoSensitivity => Some("weights"),
            Fail::Core(AlignError::ZeroPrimary) => Some("a` or `b"),
            Fail::Core(AlignError::Length { .. }) => None,
        }
    }
    fn reason(&self) -> String {
        match self {
            Fail::Core(e) => e.to_string(),
            Fail::NoSensitivity => "cannot return the sensitivity matrix with an infinite weight \
                                    or a single vector pair"
                .to_string(),
        }
    }
}

/// The shape of a vector argument as (..., N, 3): one vector (3,) is one pair.
fn vectors(shape: &[usize], name: &str) -> PyResult<Vec<usize>> {
    match shape {
        [3] => Ok(vec![1, 3]),
        [.., _, 3] => Ok(shape.to_vec()),
        _ => Err(PyValueError::new_err(format!(
            "expected `{name}` with shape (3,) or (..., N, 3), got {}",
            shape_str(shape)
        ))),
    }
}

/// The rotations that best align vector sets, Wahba's problem (scipy's ``Rotation.align_vectors``).
///
/// R minimises ``sum_i w_i |a_i - R b_i|^2`` for each problem of the batch (vectors
/// ``(..., N, 3)``, many problems in one call, in parallel). General case (Kabsch; Markley 1988):
/// ``B = sum_i w_i a_i b_i^T = U S V^T`` and ``R = U diag(1, 1, det(U V^T)) V^T``, the nearest
/// rotation to B: for well-conditioned B (det B >= 1e-3 (|B|_F/√3)^3) the scaled Newton polar
/// iteration, otherwise a one-sided Jacobi SVD whose third singular vectors are cross products,
/// so rank 2 (coplanar vectors) is as exact as rank 3. Inputs are scaled by powers of two (no
/// overflow). Measured against a 50-digit oracle: exactly rotated data within 1.5 eps
/// (coplanar 2.4 eps; scipy 1.17: ~23 eps), noisy data 1.4 eps.
///
/// As scipy documents: a single pair, or one infinite weight (the *primary* pair), gives the
/// shortest-arc rotation taking the primary b to a, then the rotation about a that best aligns
/// the others. B of numerical rank <= 1 (sigma_1 + |sigma_2| <= 8 eps sum w_i |a_i||b_i|:
/// collinear vectors, all weights 0) gives the shortest arc between the dominant singular
/// vectors and a ``UserWarning`` ("Optimal rotation is not uniquely or poorly defined").
///
/// Parameters
/// ----------
/// a, b : array_like, shape (..., N, 3) or (3,)
///     The vectors in the two frames (R maps `b` onto `a`); batch shapes broadcast, N must
///     agree. Their lengths weight them too.
/// weights : array_like, shape (..., N), optional
///     Non-negative weights (default 1), at most one +inf per problem; broadcast to the batch
///     of the problems (they do not add batch axes).
/// return_sensitivity : bool, default False
///     Also return Markley's sensitivity matrix ``mean(w)/zeta (kappa I + B B^T)`` (scipy's
///     definition; all +inf when the rotation is unconstrained about an axis); not defined
///     for a single pair or an infinite weight (``ValueError``).
/// out : tuple of ndarray, optional
///     Where to write ``(R, rssd)`` (``(R, rssd, sensitivity)`` with `return_sensitivity`):
///     an array of the result's dtype and shape or None (a new array) each, as numpy's ufuncs
///     take ``out=``.
///
/// Returns
/// -------
/// R : ndarray, shape (...) + (3, 3)
/// rssd : ndarray, shape (...)
///     ``sqrt(sum_i w_i |a_i - R b_i|^2)`` without the primary pair, from the residuals (exact
///     data gives ~eps |a|, not ~sqrt(eps) |a|).
/// sensitivity : ndarray, shape (...) + (3, 3)
///     Only with ``return_sensitivity=True``.
///
/// NaN/Inf in a problem's vectors or a NaN weight give NaN for that problem. ``ValueError``
/// naming the argument and the problem: shapes, negative weights, two infinite weights, a
/// zero primary vector.
///
/// Examples
/// --------
/// >>> import numpy as np
/// >>> from expcoords import so3
/// >>> R0 = so3.exp([0.3, -0.2, 1.0])
/// >>> b = np.array([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.5, 0.5, 0.5]])
/// >>> R, rssd = so3.align_vectors(so3.act(R0, b), b)
/// >>> bool(np.allclose(R, R0, rtol=0, atol=1e-15)), bool(rssd < 1e-15)
/// (True, True)
/// >>> R, rssd = so3.align_vectors([0.0, 1.0, 0.0], [1.0, 0.0, 0.0])  # one pair
/// >>> np.round(R, 12) + 0.0
/// array([[ 0., -1.,  0.],
///        [ 1.,  0.,  0.],
///        [ 0.,  0.,  1.]])
#[pyfunction]
#[pyo3(signature = (a, b, weights=None, return_sensitivity=false, out=None))]
fn align_vectors<'py>(
    py: Python<'py>,
    a: &Bound<'py, PyAny>,
    b: &Bound<'py, PyAny>,
    weights: Option<&Bound<'py, PyAny>>,
    return_sensitivity: bool,
    out: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    fn go<'py, T: Float>(
        py: Python<'py>,
        a: &Bound<'py, PyArrayDyn<T>>,
        b: &Bound<'py, PyArrayDyn<T>>,
        w: Option<&Bound<'py, PyArrayDyn<T>>>,
        return_sensitivity: bool,
        out: Option<&Bound<'py, PyTuple>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (a, b) = (Arg::new(a, "a"), Arg::new(b, "b"));
        let (sa, sb) = (vectors(a.shape(), "a")?, vectors(b.shape(), "b")?);
        let n = sa[sa.len() - 2];
        let ones;
        let w = match w {
            Some(w) => Arg::new(w, "weights"),
            None => {
                ones = new_array::<T>(py, &[n]);
                fresh_slice(&ones).fill(T::ONE);
                Arg::new(&ones, "weights")
            }
        };
        let sw = w.shape().to_vec();
        let (ba, bb) = (
            batch_shape(&sa, &[n, 3], "a")?,
            batch_shape(&sb, &[n, 3], "b")?,
        );
        let bw = batch_shape(&sw, &[n], "weights")?;
        let problems = broadcast_shapes(&[ba, bb], &[&sa, &sb], &["a", "b"])?;
        if broadcast_shapes(
            &[&problems, bw],
            &[&problems, &sw],
            &["problems", "weights"],
        )? != problems
        {
            return Err(PyValueError::new_err(format!(
                "`weights` with shape {} does not broadcast to the {} problems of `a` and `b`",
                shape_str(&sw),
                shape_str(&problems)
            )));
        }
        let batch = Batch::of([
            (&sa, "a", &[n, 3]),
            (&sb, "b", &[n, 3]),
            (&sw, "weights", &[n]),
        ])?;
        let (av, bv, wv) = (a.elems::<Vec3<T>>(), b.elems::<Vec3<T>>(), w.flat());
        let degenerate = AtomicBool::new(false);
        let nan = [[T::NAN; 3]; 3];
        let res = batch.map(py, out.map(|t| t.as_any()), |[i, j, k]| {
            let s = so3::align_vectors(
                &av[i * n..(i + 1) * n],
                &bv[j * n..(j + 1) * n],
                Some(&wv[k * n..(k + 1) * n]),
            )
            .map_err(Fail::Core)?;
            if s.degenerate {
                degenerate.store(true, Ordering::Relaxed);
            }
            let sens = match (s.sensitivity, return_sensitivity) {
                (Some(m), _) => m,
                (None, false) => nan,
                (None, true) => return Err(Fail::NoSensitivity),
            };
            Ok::<(Mat3<T>, T, Mat3<T>), Fail>((s.rotation, s.rssd, sens))
        })?;
        if degenerate.load(Ordering::Relaxed) {
            PyErr::warn(
                py,
                &py.get_type::<PyUserWarning>(),
                c"Optimal rotation is not uniquely or poorly defined for the given sets of \
                  vectors.",
                1,
            )?;
        }
        if return_sensitivity {
            return Ok(res);
        }
        let parts = res.cast_into::<PyTuple>()?;
        Ok(PyTuple::new(py, [parts.get_item(0)?, parts.get_item(1)?])?.into_any())
    }
    let shown: &[usize] = if return_sensitivity {
        &[0, 1, 2]
    } else {
        &[0, 1]
    };
    let out = shown_outs(py, out, shown, 3)?;
    let out = out.as_ref();
    match weights {
        Some(w) => match promote([(a, "a"), (b, "b"), (w, "weights")])? {
            Floats::F64([a, b, w]) => go(py, &a, &b, Some(&w), return_sensitivity, out),
            Floats::F32([a, b, w]) => go(py, &a, &b, Some(&w), return_sensitivity, out),
        },
        None => match promote([(a, "a"), (b, "b")])? {
            Floats::F64([a, b]) => go(py, &a, &b, None, return_sensitivity, out),
            Floats::F32([a, b]) => go(py, &a, &b, None, return_sensitivity, out),
        },
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(m, align_vectors);
    Ok(())
}
