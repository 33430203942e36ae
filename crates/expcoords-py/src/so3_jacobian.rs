//! Jacobians of SO(3): left/right Jacobians, inverses, derivative of exp.

use pyo3::prelude::*;

/// Adds this file's functions to the `so3` submodule.
pub fn register(_m: &Bound<'_, PyModule>) -> PyResult<()> {
    Ok(())
}
