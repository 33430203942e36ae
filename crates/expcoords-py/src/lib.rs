//! `expcoords._core`: thin PyO3 bindings of the `expcoords` crate (array plumbing only).

use pyo3::prelude::*;

mod arrays;
mod so3;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    so3::register(m)?;
    Ok(())
}
