//! The one broadcasting map of the bindings and its results.
//!
//! A binding reads each array argument in place ([`Arg`]: the C-order data of the array, copied
//! only when the array is strided or Fortran-ordered), checks the trailing shapes and broadcasts
//! the batch shapes with numpy's rules and messages ([`Batch::of`]), and maps an element
//! function over the broadcast ([`Batch::run`]: parallel for long batches, the GIL released when
//! it pays, the failure of the lowest index reported). The results go to new arrays, or to
//! `out=`; a function of several results returns a tuple of arrays ([`Results`], the one result
//! splitter). [`slices`] does the same for the core's slice kernels (vectorised exp and log).

use core::fmt;

use expcoords::{BatchError, Real, se3, so3};
use numpy::ndarray::ArrayD;
use numpy::{PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyTuple;

use crate::arrays::{
    batch_shape, broadcast_shapes, detached, fresh_slice, joined, new_array, out_array,
    scalar_if_0d, where_str,
};
use crate::broadcast::Broadcast;
use crate::elem::Elem;
use crate::parallel;

/// Why an element failed: the core's error and, when it concerns another argument than the
/// first, that argument's name (set with [`At::at`]). `Copy`, formatted only for the failure
/// that is reported: the element loops carry no destructor (which measurably kept the core
/// functions from inlining into them).
#[derive(Clone, Copy)]
pub struct Bad<T> {
    arg: Option<&'static str>,
    reason: Reason<T>,
}

/// The core's element errors.
#[derive(Clone, Copy)]
pub enum Reason<T> {
    Rotation(so3::Invalid<T>),
    Motion(se3::Invalid<T>),
}

impl<T> From<so3::Invalid<T>> for Bad<T> {
    #[inline(always)]
    fn from(e: so3::Invalid<T>) -> Self {
        Bad {
            arg: None,
            reason: Reason::Rotation(e),
        }
    }
}

impl<T> From<se3::Invalid<T>> for Bad<T> {
    #[inline(always)]
    fn from(e: se3::Invalid<T>) -> Self {
        Bad {
            arg: None,
            reason: Reason::Motion(e),
        }
    }
}

/// `result.at("R2")?`: the failure concerns argument `R2`.
pub trait At<V, T> {
    /// This result, its error naming argument `arg`.
    fn at(self, arg: &'static str) -> Result<V, Bad<T>>;
}

impl<V, T, E: Into<Bad<T>>> At<V, T> for Result<V, E> {
    #[inline(always)]
    fn at(self, arg: &'static str) -> Result<V, Bad<T>> {
        self.map_err(|e| Bad {
            arg: Some(arg),
            ..e.into()
        })
    }
}

/// What an element function may fail with: a core error (naming the first argument), a
/// [`Bad`], or nothing ([`Infallible`](core::convert::Infallible)).
pub trait Failed: Copy + Send {
    /// The argument to name, when not the first.
    fn arg(&self) -> Option<&'static str>;
    /// The message.
    fn reason(&self) -> String;
}

impl<T: Real> Failed for Bad<T> {
    fn arg(&self) -> Option<&'static str> {
        self.arg
    }
    fn reason(&self) -> String {
        match self.reason {
            Reason::Rotation(e) => e.to_string(),
            Reason::Motion(e) => e.to_string(),
        }
    }
}

impl<T: Real> Failed for so3::Invalid<T> {
    fn arg(&self) -> Option<&'static str> {
        None
    }
    fn reason(&self) -> String {
        self.to_string()
    }
}

impl<T: Real> Failed for se3::Invalid<T> {
    fn arg(&self) -> Option<&'static str> {
        None
    }
    fn reason(&self) -> String {
        self.to_string()
    }
}

impl Failed for core::convert::Infallible {
    fn arg(&self) -> Option<&'static str> {
        match *self {}
    }
    fn reason(&self) -> String {
        match *self {}
    }
}

/// An array argument read in place: its C-order data (borrowed, or a copy when the array is
/// not C-contiguous), its shape and its name for messages.
pub struct Arg<'py, S: numpy::Element> {
    name: &'static str,
    ro: PyReadonlyArrayDyn<'py, S>,
    copy: Option<ArrayD<S>>,
}

impl<'py, S: numpy::Element + Copy> Arg<'py, S> {
    /// Reads `a`, named `name` in messages.
    pub fn new(a: &Bound<'py, PyArrayDyn<S>>, name: &'static str) -> Self {
        let ro = a.readonly();
        // (`as_slice` also accepts Fortran order, which is not C order: test the C flag.)
        let copy = (!(ro.is_c_contiguous() && ro.as_slice().is_ok()))
            .then(|| ro.as_array().as_standard_layout().into_owned());
        Arg { name, ro, copy }
    }

    /// The argument's name.
    pub fn name(&self) -> &'static str {
        self.name
    }

    /// The array's shape.
    pub fn shape(&self) -> &[usize] {
        self.ro.shape()
    }

    /// The values in C order.
    pub fn flat(&self) -> &[S] {
        match &self.copy {
            Some(c) => c.as_slice().unwrap_or(&[]),
            None => self.ro.as_slice().unwrap_or(&[]), // C-contiguous: checked in `new`
        }
    }

    /// The values as elements of type `E` (trailing shape `E::shape()`, checked by the caller).
    pub fn elems<E: Elem<Scalar = S>>(&self) -> &[E] {
        E::cast(self.flat())
    }
}

/// The broadcast of `N` array arguments: their batch shapes (numpy's rules) and the index maps
/// of [`Broadcast`], so the arguments are read in place; the broadcast is never materialised.
pub struct Batch<const N: usize> {
    shape: Vec<usize>,
    /// `None` when no argument is broadcast (every batch shape is the broadcast one): then
    /// element `i` of the result reads element `i` of every argument.
    index: Option<Broadcast<N>>,
    len: usize,
    first: &'static str,
}

impl<const N: usize> Batch<N> {
    /// From each argument's full shape, name and trailing (element) shape. The trailing shapes
    /// are checked first, in order ("expected `R` with shape (..., 3, 3), got (2, 3)"), then the
    /// batch shapes are broadcast ("operands could not be broadcast together with shapes
    /// (2, 3, 3) (4, 3) (`R`, `v`)").
    pub fn of(args: [(&[usize], &'static str, &[usize]); N]) -> PyResult<Self> {
        let mut batches: [&[usize]; N] = [&[]; N];
        for (b, (full, name, tail)) in batches.iter_mut().zip(args) {
            *b = batch_shape(full, tail, name)?;
        }
        let shape = broadcast_shapes(&batches, &args.map(|a| a.0), &args.map(|a| a.1))?;
        let index = (!batches.iter().all(|b| *b == shape)).then(|| Broadcast::new(&shape, batches));
        let first = args.first().map_or("", |a| a.1);
        Ok(Batch {
            len: shape.iter().product(),
            shape,
            index,
            first,
        })
    }

    /// The results at every element of the broadcast into new arrays (or `out`): `each(ix)` is
    /// the element whose arguments are elements `ix[j]` of each argument `j` (an index into
    /// that argument's elements in C order); `run(start, chunk)` fills `chunk` with the elements
    /// `start..start + chunk.len()` when no argument is broadcast (so element `i` reads element
    /// `i` of every argument, and the loop can run over slices without bounds checks). Both
    /// report their first failure with its index. A failure is a `ValueError` "`R2` at index
    /// (1, 2): not a rotation matrix: ...", for the lowest failing index.
    pub fn run<'py, R, E, F, G>(
        &self,
        py: Python<'py>,
        out: Option<&Bound<'py, PyAny>>,
        each: F,
        run: G,
    ) -> PyResult<Bound<'py, PyAny>>
    where
        R: Results,
        E: Failed,
        F: Fn([usize; N]) -> Result<R, E> + Sync,
        G: Fn(usize, &mut [R]) -> Result<(), (usize, E)> + Sync,
    {
        let all = |o: &mut [R]| {
            // (One argument is never broadcast: `N > 1` keeps the second loop, and a second copy
            // of the element function, out of the unary bindings.)
            if N > 1
                && let Some(index) = &self.index
            {
                return index.map(o, &each);
            }
            parallel::for_each_chunk(self.len, o, 1, &run)
        };
        R::collect(py, &self.shape, out, |o| {
            detached(py, self.len, || all(o)).map_err(|(i, e)| self.error(i, &e))
        })
    }

    /// [`Batch::run`] with `each` alone (for the entry points written out by hand).
    pub fn map<'py, R, E, F>(
        &self,
        py: Python<'py>,
        out: Option<&Bound<'py, PyAny>>,
        each: F,
    ) -> PyResult<Bound<'py, PyAny>>
    where
        R: Results,
        E: Failed,
        F: Fn([usize; N]) -> Result<R, E> + Sync,
    {
        let run = |start: usize, o: &mut [R]| {
            for (k, slot) in o.iter_mut().enumerate() {
                *slot = each([start + k; N]).map_err(|e| (start + k, e))?;
            }
            Ok(())
        };
        self.run(py, out, &each, run)
    }

    fn error(&self, i: usize, e: &impl Failed) -> PyErr {
        let name = e.arg().unwrap_or(self.first);
        PyValueError::new_err(format!(
            "{}: {}",
            where_str(name, i, &self.shape),
            e.reason()
        ))
    }
}

/// `out[k] = f(&inp[k])` for a chunk starting at element `start`; the first failure with its
/// index in the whole batch. The slices are parameters, so the compiler knows they do not alias.
#[inline(always)]
pub fn zip_chunk<A, R, E>(
    start: usize,
    inp: &[A],
    out: &mut [R],
    f: impl Fn(&A) -> Result<R, E>,
) -> Result<(), (usize, E)> {
    for (k, (o, i)) in out.iter_mut().zip(inp).enumerate() {
        *o = f(i).map_err(|e| (start + k, e))?;
    }
    Ok(())
}

/// `f()`: gives a binding's body (which may use `?`) its own function scope inside a loop.
#[inline(always)]
pub fn call<R, E>(f: impl FnOnce() -> Result<R, E>) -> Result<R, E> {
    f()
}

/// A core slice kernel (`so3::batch::exp`, `so3::batch::log`) from the elements of `arg` to new
/// arrays (or `out`): in parallel chunks for long batches, the GIL released when it pays.
pub fn slices<'py, I, O, R, K>(
    py: Python<'py>,
    arg: &Arg<'py, I::Scalar>,
    out: Option<&Bound<'py, PyAny>>,
    kernel: K,
) -> PyResult<Bound<'py, PyAny>>
where
    I: Elem,
    O: Elem,
    R: fmt::Display + Copy + Send,
    K: Fn(&[I], &mut [O]) -> Result<(), BatchError<R>> + Sync,
{
    let batch = batch_shape(arg.shape(), &I::shape(), arg.name())?.to_vec();
    let inp = arg.elems::<I>();
    O::collect(py, &batch, out, |o| {
        let run = || {
            parallel::map_slices(inp, 1, o, 1, |i: &[I], o: &mut [O]| match kernel(i, o) {
                Err(BatchError::Invalid { index, reason }) => Err((index, reason)),
                _ => Ok(()),
            })
        };
        detached(py, inp.len(), run).map_err(|(i, reason)| {
            PyValueError::new_err(format!("{}: {reason}", where_str(arg.name(), i, &batch)))
        })
    })
}

/// What an element function returns, as numpy results: one element type (one array), or a tuple
/// of them (a tuple of arrays: the one result splitter). A 0-d result is a numpy scalar.
pub trait Results: Copy + Default + Send {
    /// Arrays of batch shape `batch` filled by `fill` (every element), returned to Python; for
    /// a single array `out=` may name where to write (then `out` itself is returned).
    fn collect<'py>(
        py: Python<'py>,
        batch: &[usize],
        out: Option<&Bound<'py, PyAny>>,
        fill: impl FnOnce(&mut [Self]) -> PyResult<()>,
    ) -> PyResult<Bound<'py, PyAny>>;
}

impl<E: Elem> Results for E {
    fn collect<'py>(
        py: Python<'py>,
        batch: &[usize],
        out: Option<&Bound<'py, PyAny>>,
        fill: impl FnOnce(&mut [Self]) -> PyResult<()>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let shape = joined(batch, &E::shape());
        let Some(out) = out else {
            let res = new_array::<E::Scalar>(py, &shape);
            fill(E::cast_mut(fresh_slice(&res)))?;
            return scalar_if_0d(res);
        };
        // `out=` may be any writeable array of the right dtype and shape: written directly when
        // it is C-contiguous and overlaps no input (an input's read borrow makes the write
        // borrow fail), else the results go to a temporary first, then numpy copies them, which
        // gives exact in-place semantics.
        let arr = out_array::<E::Scalar>(out, &shape)?;
        if arr.is_c_contiguous()
            && let Ok(mut rw) = arr.try_readwrite()
            && let Ok(s) = rw.as_slice_mut()
        {
            fill(E::cast_mut(s))?;
            drop(rw);
            return Ok(arr.into_any());
        }
        let tmp = new_array::<E::Scalar>(py, &shape);
        fill(E::cast_mut(fresh_slice(&tmp)))?;
        copyto(py, out, tmp.as_any())?;
        Ok(arr.into_any())
    }
}

/// `numpy.copyto(dst, src)`.
fn copyto<'py>(py: Python<'py>, dst: &Bound<'py, PyAny>, src: &Bound<'py, PyAny>) -> PyResult<()> {
    static COPYTO: PyOnceLock<Py<PyAny>> = PyOnceLock::new();
    let f = COPYTO.get_or_try_init(py, || {
        py.import("numpy")?.getattr("copyto").map(Bound::unbind)
    })?;
    f.bind(py).call1((dst, src)).map(drop)
}

/// One component of tuple results as an array of batch shape `batch` (a numpy scalar if 0-d).
fn part<'py, T, E: Elem>(
    py: Python<'py>,
    batch: &[usize],
    values: &[T],
    get: impl Fn(&T) -> E,
) -> PyResult<Bound<'py, PyAny>> {
    let a = new_array::<E::Scalar>(py, &joined(batch, &E::shape()));
    for (dst, v) in E::cast_mut(fresh_slice(&a)).iter_mut().zip(values) {
        *dst = get(v);
    }
    scalar_if_0d(a)
}

/// One component of tuple results written into `out` (an array of that component's dtype and
/// shape, checked as for one result), which is returned.
fn part_into<'py, T, E: Elem>(
    py: Python<'py>,
    batch: &[usize],
    out: &Bound<'py, PyAny>,
    values: &[T],
    get: impl Fn(&T) -> E,
) -> PyResult<Bound<'py, PyAny>> {
    E::collect(py, batch, Some(out), |o| {
        for (dst, v) in o.iter_mut().zip(values) {
            *dst = get(v);
        }
        Ok(())
    })
}

/// The `out=` of a function of `n` results: a tuple of `n` arrays, as numpy's ufuncs of
/// several outputs take it (``np.divmod(a, b, out=(q, r))``); a `None` entry is a new array.
fn out_tuple<'py>(out: &Bound<'py, PyAny>, n: usize) -> PyResult<Bound<'py, PyTuple>> {
    match out.cast::<PyTuple>() {
        Ok(t) if t.len() == n => Ok(t.clone()),
        Ok(t) => Err(PyValueError::new_err(format!(
            "`out` must be a tuple of {n} arrays (one per result), got a tuple of {}",
            t.len()
        ))),
        Err(_) => Err(PyTypeError::new_err(format!(
            "`out` must be a tuple of {n} arrays (one per result), got {}",
            out.get_type().name()?
        ))),
    }
}

/// The `out=` of a written-out function that computes `n` results and returns those at
/// `shown` (in that order): one array when it returns one result, else a tuple of one array
/// (or None: a new array) per returned result; as the `out` of all `n` (None for the others).
pub fn shown_outs<'py>(
    py: Python<'py>,
    out: Option<&Bound<'py, PyAny>>,
    shown: &[usize],
    n: usize,
) -> PyResult<Option<Bound<'py, PyTuple>>> {
    let Some(out) = out else {
        return Ok(None);
    };
    let mut all = vec![py.None().into_bound(py); n];
    if let [k] = shown {
        all[*k] = out.clone();
    } else {
        let t = out_tuple(out, shown.len())?;
        for (j, &k) in shown.iter().enumerate() {
            all[k] = t.get_item(j)?;
        }
    }
    Ok(Some(PyTuple::new(py, all)?))
}

macro_rules! tuple_results {
    ($n:literal: $($e:ident . $i:tt),+) => {
        impl<$($e: Elem),+> Results for ($($e,)+) {
            fn collect<'py>(
                py: Python<'py>,
                batch: &[usize],
                out: Option<&Bound<'py, PyAny>>,
                fill: impl FnOnce(&mut [Self]) -> PyResult<()>,
            ) -> PyResult<Bound<'py, PyAny>> {
                // Every `out` array is checked before anything runs.
                let outs = out.map(|o| out_tuple(o, $n)).transpose()?;
                let given = |i: usize| -> PyResult<Option<Bound<'py, PyAny>>> {
                    let o = match &outs {
                        Some(t) => t.get_item(i)?,
                        None => return Ok(None),
                    };
                    Ok((!o.is_none()).then_some(o))
                };
                $(if let Some(o) = given($i)? {
                    out_array::<$e::Scalar>(&o, &joined(batch, &$e::shape()))?;
                })+
                let mut v = vec![Self::default(); batch.iter().product()];
                fill(&mut v)?;
                let parts = [$(match given($i)? {
                    None => part(py, batch, &v, |t| t.$i)?,
                    Some(o) => part_into(py, batch, &o, &v, |t| t.$i)?,
                }),+];
                Ok(PyTuple::new(py, parts)?.into_any())
            }
        }
    };
}
tuple_results!(2: A.0, B.1);
tuple_results!(3: A.0, B.1, C.2);
tuple_results!(4: A.0, B.1, C.2, D.3);

/// What a binding's `kernel` returns (see `binding!`): the core's batch result, an error with
/// its index in the chunk, or `None` when the kernel does not cover the call (an option such as
/// `check="project"`): then the element function runs instead. The outcome is the chunk's first
/// failure with its index in the chunk, or `None`.
pub trait Kernel<E> {
    /// `Some(result)`, or `None` for the element function.
    fn outcome(self) -> Option<Result<(), (usize, E)>>;
}

impl<E: FromKernel<R>, R> Kernel<E> for Result<(), BatchError<R>> {
    #[inline(always)]
    fn outcome(self) -> Option<Result<(), (usize, E)>> {
        match self {
            Ok(()) => Some(Ok(())),
            Err(BatchError::Invalid { index, reason }) => {
                E::from_kernel(reason).map(|e| Err((index, e)))
            }
            // The slices of a chunk have one length: not reached; the element function decides.
            Err(_) => None,
        }
    }
}

impl<E> Kernel<E> for Result<(), (usize, E)> {
    #[inline(always)]
    fn outcome(self) -> Option<Result<(), (usize, E)>> {
        Some(self)
    }
}

impl<E, K: Kernel<E>> Kernel<E> for Option<K> {
    #[inline(always)]
    fn outcome(self) -> Option<Result<(), (usize, E)>> {
        self.and_then(Kernel::outcome)
    }
}

/// A binding's error from a core kernel's element error; `None` for a binding that cannot fail
/// (its kernel cannot either: the element function then decides).
pub trait FromKernel<R>: Sized {
    /// The binding's error for `reason`.
    fn from_kernel(reason: R) -> Option<Self>;
}

impl<R> FromKernel<R> for core::convert::Infallible {
    #[inline(always)]
    fn from_kernel(_: R) -> Option<Self> {
        None
    }
}

impl<T, R: Into<Bad<T>>> FromKernel<R> for Bad<T> {
    #[inline(always)]
    fn from_kernel(reason: R) -> Option<Self> {
        Some(reason.into())
    }
}
