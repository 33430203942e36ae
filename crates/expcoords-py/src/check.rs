//! The `check=` option: the Python string as the core's [`Check`]. Validation itself is the
//! core's (`so3::validated`, `se3::validated`, `so2::log_with`, ...); nothing is re-coded here.

use expcoords::so3::{self, Mat3};
use expcoords::{Check, Real};
use pyo3::PyResult;
use pyo3::exceptions::PyValueError;

use crate::map::{At, Bad, Kernel};

/// A parsed `check=`: the core's [`Check`] once the dtype (and so the tolerance) is known.
#[derive(Clone, Copy)]
pub struct Mode(Kind);

#[derive(Clone, Copy)]
enum Kind {
    Raise,
    Project,
    Unchecked,
}

impl Mode {
    /// `check` of the functions with three modes: 'raise', 'project' or 'none'.
    pub fn parse(check: &str) -> PyResult<Self> {
        Ok(Mode(match check {
            "raise" => Kind::Raise,
            "project" => Kind::Project,
            "none" => Kind::Unchecked,
            _ => {
                return Err(PyValueError::new_err(format!(
                    "`check` must be 'raise', 'project' or 'none', got {check:?}"
                )));
            }
        }))
    }

    /// The core's `Check` in `T`: raise at the dtype's documented tolerance (`Check::default()`).
    pub fn get<T: Real>(self) -> Check<T> {
        match self.0 {
            Kind::Raise => Check::default(),
            Kind::Project => Check::Project,
            Kind::Unchecked => Check::Unchecked,
        }
    }
}

/// `check` of the interpolation functions, which have no 'project' mode: 'raise' or 'none'.
#[derive(Clone, Copy)]
pub struct RaiseOrNone(Mode);

impl RaiseOrNone {
    pub fn parse(check: &str) -> PyResult<Self> {
        match check {
            "raise" => Ok(RaiseOrNone(Mode(Kind::Raise))),
            "none" => Ok(RaiseOrNone(Mode(Kind::Unchecked))),
            _ => Err(PyValueError::new_err(format!(
                "`check` must be 'raise' or 'none', got {check:?}"
            ))),
        }
    }

    /// The tolerance to check at in `T` ('raise': the dtype's documented tolerance), or `None`.
    pub fn tol<T: Real>(self) -> Option<T> {
        match self.0.get() {
            Check::Raise { tol } => Some(tol),
            _ => None,
        }
    }
}

impl Mode {
    /// Whether the inputs pass validation unchanged ('raise', 'none'), so that a kernel can take
    /// them as they are ('project' replaces them by their nearest rotations).
    pub fn keeps_input(self) -> bool {
        !matches!(self.0, Kind::Project)
    }
}

/// `so3::validated` of every element of a chunk of rotation arguments, in the element
/// function's order (each argument at index 0, then at 1, ...): the first failure with its index
/// in the chunk, naming the argument after the first. Nothing to do for `Check::Unchecked`.
pub fn rotations<T: Real, const N: usize>(
    check: Check<T>,
    args: [(&[Mat3<T>], &'static str); N],
) -> Result<(), (usize, Bad<T>)> {
    let one = |i: usize, j: usize| -> Result<(), (usize, Bad<T>)> {
        let (a, name) = args[j];
        let r = so3::validated(&a[i], check).map(drop);
        let r = if j == 0 {
            r.map_err(Bad::from)
        } else {
            r.at(name)
        };
        r.map_err(|e| (i, e))
    };
    match check {
        Check::Unchecked => Ok(()),
        Check::Raise { tol } => {
            // The vectorised test, argument by argument (each only up to the first failure found
            // so far); the earliest index wins, ties to the earlier argument: the element order
            // of the loop below. That element's error is then built as the loop builds it.
            let mut first: Option<(usize, usize)> = None;
            for (j, (a, _)) in args.iter().enumerate() {
                let upto = first.map_or(a.len(), |(i, _)| i);
                if let Err(so3::Error::Invalid { index, .. }) =
                    so3::batch::check_rotations(&a[..upto], tol)
                {
                    first = Some((index, j));
                }
            }
            first.map_or(Ok(()), |(i, j)| one(i, j))
        }
        Check::Project => {
            let n = args.first().map_or(0, |a| a.0.len());
            for i in 0..n {
                for j in 0..N {
                    one(i, j)?;
                }
            }
            Ok(())
        }
    }
}

/// The kernel of a function checked by `Mode` (see `binding!`): `None` for 'project' (the
/// element function projects), else [`rotations`] of its rotation arguments, then `kernel`.
#[inline(always)]
pub fn kernel<T: Real, K: Kernel<Bad<T>>, const N: usize>(
    mode: Mode,
    args: [(&[Mat3<T>], &'static str); N],
    kernel: impl FnOnce() -> K,
) -> Option<Result<(), (usize, Bad<T>)>> {
    if !mode.keeps_input() {
        return None;
    }
    match rotations(mode.get(), args) {
        Ok(()) => kernel().outcome(),
        Err(e) => Some(Err(e)),
    }
}
