//! The branch structure of exponential coordinates (issue: log_branch, log_near, unwrap, equivalent).

use pyo3::prelude::*;

/// Adds this file's functions to the `so3` submodule.
pub fn register(_m: &Bound<'_, PyModule>) -> PyResult<()> {
    Ok(())
}
