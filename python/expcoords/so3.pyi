from typing import Literal, TypeAlias, overload

import numpy as np
import numpy.typing as npt

_F32: TypeAlias = npt.NDArray[np.float32]
_Floats: TypeAlias = npt.NDArray[np.floating]
_Scalar: TypeAlias = np.floating | npt.NDArray[np.floating]
_Check: TypeAlias = Literal["raise", "project", "none"]

__all__ = [
    "axis_angle",
    "diagnostics",
    "exp",
    "from_axis_angle",
    "hat",
    "is_rotation",
    "log",
    "nearest_rotation",
    "vee",
]

@overload
def hat(w: _F32) -> _F32: ...
@overload
def hat(w: npt.ArrayLike) -> _Floats: ...
@overload
def vee(S: _F32, check: bool = True) -> _F32: ...
@overload
def vee(S: npt.ArrayLike, check: bool = True) -> _Floats: ...
@overload
def exp(w: _F32, out: _F32 | None = None) -> _F32: ...
@overload
def exp(w: npt.ArrayLike, out: _Floats | None = None) -> _Floats: ...
@overload
def log(R: _F32, check: _Check = "raise", out: _F32 | None = None) -> _F32: ...
@overload
def log(R: npt.ArrayLike, check: _Check = "raise", out: _Floats | None = None) -> _Floats: ...
def axis_angle(R: npt.ArrayLike, check: _Check = "raise") -> tuple[_Floats, _Scalar]: ...
def from_axis_angle(axis: npt.ArrayLike, angle: npt.ArrayLike) -> _Floats: ...
def is_rotation(R: npt.ArrayLike, tol: float | None = None) -> np.bool_ | npt.NDArray[np.bool_]: ...
def diagnostics(R: npt.ArrayLike) -> tuple[_Scalar, _Scalar]: ...
def nearest_rotation(R: npt.ArrayLike) -> _Floats: ...

# --- branch structure (log_branch, log_near, unwrap, equivalent) ---

# --- Jacobians ---
