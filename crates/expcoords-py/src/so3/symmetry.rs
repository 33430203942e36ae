//! Bindings of `expcoords::so3`'s `symmetry.rs`: the rotation point groups (scipy's
//! `Rotation.create_group`) and the reduction of rotations by symmetry groups
//! (`Rotation.reduce`).

use expcoords::so3::{self, Mat3, PointGroup, Quat};
use numpy::PyArrayDyn;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::arrays::{batch_shape, fresh_slice, new_array};
use crate::check::Mode;
use crate::dtype::{Float, Floats, promote};
use crate::elem::Elem;
use crate::map::{Arg, Bad, Batch, shown_outs};
use crate::options::MainAxis;

/// The elements of a rotation point group in scipy's order (``Rotation.create_group``).
///
/// Cn: the n rotations by 2πk/n about the main axis; Dn: Cn followed by the n half turns about
/// the axes perpendicular to it; T (12), O (24), I (60): the rotations of the tetrahedron
/// with vertices (±1, ±1, ±1) of even parity, of the cube [-1, 1]^3 and of the icosahedron
/// with vertices the cyclic permutations of (0, ±1, ±φ). Same elements in the same order as
/// scipy, so the indices of `reduce` agree. sin/cos of πk/n are reduced exactly to [0, π/4]
/// first: half and quarter turns are exact, every entry within 1 ulp.
///
/// Parameters
/// ----------
/// group : str
///     ``"I"``, ``"O"``, ``"T"``, ``"Cn"`` or ``"Dn"`` with n >= 1.
/// axis : {"X", "Y", "Z"}, default "Z"
///     The main axis of Cn and Dn (ignored by T, O and I).
///
/// Returns
/// -------
/// ndarray, shape (order, 3, 3)
///     float64.
///
/// Examples
/// --------
/// >>> import numpy as np
/// >>> from expcoords import so3
/// >>> so3.create_group("O").shape
/// (24, 3, 3)
/// >>> so3.create_group("C2", axis="X")[1]
/// array([[ 1.,  0.,  0.],
///        [ 0., -1.,  0.],
///        [ 0.,  0., -1.]])
#[pyfunction]
#[pyo3(signature = (group, axis = MainAxis(2)), text_signature = "(group, axis='Z')")]
fn create_group<'py>(py: Python<'py>, group: &str, axis: MainAxis) -> PyResult<Bound<'py, PyAny>> {
    let g = PointGroup::parse(group).ok_or_else(|| {
        PyValueError::new_err(format!(
            "`group` must be 'I', 'O', 'T', 'Cn' or 'Dn' with an integer n >= 1, got {group:?}"
        ))
    })?;
    let axis = axis.0;
    let out = new_array::<f64>(py, &[g.order(), 3, 3]);
    for (k, m) in Mat3::<f64>::cast_mut(fresh_slice(&out))
        .iter_mut()
        .enumerate()
    {
        *m = g.element_matrix(k, axis).unwrap_or([[f64::NAN; 3]; 3]);
    }
    Ok(out.into_any())
}

/// A group's matrices and their quaternions.
type Group<T> = (Vec<Mat3<T>>, Vec<Quat<T>>);

/// The matrices of a group argument (shape (3, 3) or (N, 3, 3)), validated, and their
/// quaternions; empty for `None`.
fn group<T: Float>(
    g: Option<&Bound<'_, PyArrayDyn<T>>>,
    name: &'static str,
    check: Mode,
) -> PyResult<Group<T>> {
    let Some(g) = g else {
        return Ok((Vec::new(), Vec::new()));
    };
    let a = Arg::new(g, name);
    let batch = batch_shape(a.shape(), &[3, 3], name)?;
    if batch.len() > 1 {
        return Err(PyValueError::new_err(format!(
            "expected `{name}` with shape (3, 3) or (N, 3, 3), got {}",
            crate::arrays::shape_str(a.shape())
        )));
    }
    let mats = a
        .elems::<Mat3<T>>()
        .iter()
        .enumerate()
        .map(|(i, m)| {
            so3::validated(m, check.get()).map_err(|e| {
                PyValueError::new_err(format!("{}: {e}", crate::arrays::where_str(name, i, batch)))
            })
        })
        .collect::<PyResult<Vec<_>>>()?;
    let quats = mats.iter().map(|m| so3::to_quat(m, true)).collect();
    Ok((mats, quats))
}

/// Reduction of rotations by symmetry groups (scipy's ``Rotation.reduce``).
///
/// Of the rotations ``l_i @ R @ r_k`` (l_i in `left`, r_k in `right`; a missing group is the
/// identity) the one of the smallest angle, i.e. the largest |scalar part| of the quaternion
/// product ``q(l_i) ⊗ q(R) ⊗ q(r_k)``; the first maximum in the order i·len(right) + k wins, as
/// in scipy, so the indices agree. The result is the product of the matrices themselves (group
/// elements with entries 0, ±1 permute and negate the entries of R exactly).
///
/// Parameters
/// ----------
/// R : array_like, shape (..., 3, 3)
/// left, right : array_like, shape (N, 3, 3) or (3, 3), optional
///     Symmetry groups (e.g. from `create_group`) applied on the left and on the right.
/// return_indices : bool, default False
///     Also return the indices of the chosen left and right elements.
/// check : {"raise", "project", "none"}, default "raise"
///     Validation of `R` and of the group elements, as for `log`.
/// out : ndarray, or tuple of ndarray and None, optional
///     Where to write the result (same dtype as the computation); with
///     ``return_indices=True`` a tuple of three (an array or None each, as numpy's ufuncs take
///     ``out=``), None for a group that is not given.
///
/// Returns
/// -------
/// reduced : ndarray, shape (..., 3, 3)
/// left_best, right_best : ndarray of int64, shape (...), or None
///     Only with ``return_indices=True``; None for a group that is not given. NaN/Inf rotations
///     give a NaN result and index 0.
///
/// Examples
/// --------
/// >>> import numpy as np
/// >>> from expcoords import so3
/// >>> R = so3.exp([0.0, 0.0, 1.5])  # 86° about z: 4° from a quarter turn
/// >>> reduced, i, k = so3.reduce(R, so3.create_group("O"), return_indices=True)
/// >>> round(float(so3.magnitude(reduced)), 12), int(i), k
/// (0.070796326795, 15, None)
#[pyfunction]
#[pyo3(signature = (R, left=None, right=None, return_indices=false, check="raise", out=None))]
#[allow(non_snake_case)]
fn reduce<'py>(
    py: Python<'py>,
    R: &Bound<'py, PyAny>,
    left: Option<&Bound<'py, PyAny>>,
    right: Option<&Bound<'py, PyAny>>,
    return_indices: bool,
    check: &str,
    out: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    #[allow(clippy::too_many_arguments)]
    fn go<'py, T: Float>(
        py: Python<'py>,
        r: &Bound<'py, PyArrayDyn<T>>,
        left: Option<&Bound<'py, PyArrayDyn<T>>>,
        right: Option<&Bound<'py, PyArrayDyn<T>>>,
        return_indices: bool,
        check: Mode,
        out: Option<&Bound<'py, PyTuple>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (lm, lq) = group(left, "left", check)?;
        let (rm, rq) = group(right, "right", check)?;
        let r = Arg::new(r, "R");
        let batch = Batch::of([(r.shape(), "R", &[3, 3])])?;
        let rs = r.elems::<Mat3<T>>();
        let res = batch.map(py, out.map(|t| t.as_any()), |[i]| {
            let m = so3::validated(&rs[i], check.get())?;
            let (li, ki) = so3::reduce_indices(&m, &lq, &rq);
            let mut out = m;
            if let Some(l) = lm.get(li) {
                out = so3::compose(l, &out);
            }
            if let Some(k) = rm.get(ki) {
                out = so3::compose(&out, k);
            }
            Ok::<(Mat3<T>, i64, i64), Bad<T>>((out, li as i64, ki as i64))
        })?;
        let parts = res.cast_into::<PyTuple>()?;
        if !return_indices {
            return parts.get_item(0);
        }
        let none = |given: bool, k: usize| {
            if given {
                parts.get_item(k)
            } else {
                Ok(py.None().into_bound(py))
            }
        };
        Ok(PyTuple::new(
            py,
            [
                parts.get_item(0)?,
                none(left.is_some(), 1)?,
                none(right.is_some(), 2)?,
            ],
        )?
        .into_any())
    }
    let check = Mode::parse(check)?;
    let shown: &[usize] = if return_indices { &[0, 1, 2] } else { &[0] };
    let out = shown_outs(py, out, shown, 3)?;
    if let Some(t) = &out {
        for (k, (given, name)) in [(left.is_some(), "left"), (right.is_some(), "right")]
            .into_iter()
            .enumerate()
        {
            if !given && !t.get_item(k + 1)?.is_none() {
                return Err(PyValueError::new_err(format!(
                    "`out` for the `{name}` indices must be None: no `{name}` group is given"
                )));
            }
        }
    }
    let out = out.as_ref();
    let none = py.None().into_bound(py);
    let (l, rt) = (left.unwrap_or(&none), right.unwrap_or(&none));
    // The groups take part in the dtype rule only when given.
    match (left.is_some(), right.is_some()) {
        (true, true) => match promote([(R, "R"), (l, "left"), (rt, "right")])? {
            Floats::F64([a, b, c]) => go(py, &a, Some(&b), Some(&c), return_indices, check, out),
            Floats::F32([a, b, c]) => go(py, &a, Some(&b), Some(&c), return_indices, check, out),
        },
        (true, false) => match promote([(R, "R"), (l, "left")])? {
            Floats::F64([a, b]) => go(py, &a, Some(&b), None, return_indices, check, out),
            Floats::F32([a, b]) => go(py, &a, Some(&b), None, return_indices, check, out),
        },
        (false, true) => match promote([(R, "R"), (rt, "right")])? {
            Floats::F64([a, c]) => go(py, &a, None, Some(&c), return_indices, check, out),
            Floats::F32([a, c]) => go(py, &a, None, Some(&c), return_indices, check, out),
        },
        (false, false) => match promote([(R, "R")])? {
            Floats::F64([a]) => go(py, &a, None, None, return_indices, check, out),
            Floats::F32([a]) => go(py, &a, None, None, return_indices, check, out),
        },
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(m, create_group, reduce);
    Ok(())
}
