//! The `check=` option: the Python string as the core's [`Check`]. Validation itself is the
//! core's (`so3::validated`, `se3::validated`, `so2::log_with`, ...); nothing is re-coded here.

use expcoords::so3::{self, Mat3};
use expcoords::{BatchError, Check, Real};
use pyo3::PyResult;
use pyo3::exceptions::PyValueError;

use crate::map::{At, Bad};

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

/// The kernel of a function checked by `Mode` whose core kernel takes the check itself (the
/// rotation test fused into its lanes: `minus`, `slerp`, `to_quat`, ...; see `binding!`):
/// `None` for 'project' (the element function projects), else `kernel(check)`. Its first
/// failure names the argument that fails there: the first of `args` whose test fails at that
/// index, as the element function tests them (the first argument unnamed: the batch error
/// names it by default).
#[inline(always)]
pub fn fused<T: Real, const N: usize>(
    mode: Mode,
    args: [(&[Mat3<T>], &'static str); N],
    kernel: impl FnOnce(Check<T>) -> Result<(), so3::Error<T>>,
) -> Option<Result<(), (usize, Bad<T>)>> {
    if !mode.keeps_input() {
        return None;
    }
    let check = mode.get();
    match kernel(check) {
        Ok(()) => Some(Ok(())),
        Err(BatchError::Invalid { index, reason }) => {
            let j = args
                .iter()
                .position(|(a, _)| so3::validated(&a[index], check).is_err())
                .unwrap_or(0);
            let bad = Err::<(), _>(reason);
            let e = if j == 0 {
                bad.map_err(Bad::from)
            } else {
                bad.at(args[j].1)
            };
            Some(e.map_err(|e| (index, e)))
        }
        // The slices of a chunk have one length: not reached; the element function decides.
        Err(_) => None,
    }
}
