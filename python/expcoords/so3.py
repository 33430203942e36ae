"""The rotation group SO(3) and its Lie algebra so(3) (MLS §2.2).

Conventions: column vectors, active rotations, ``R = exp(hat(w))``; θ = |w| is the angle and
w/θ the axis. At θ = π the log whose first non-zero component is positive is returned; at
θ = 0 `axis_angle` returns the axis (1, 0, 0). float32 stays float32, ints and bools become
float64, float16 becomes float32.

Every function here is a compiled entry point of the Rust core (no Python on the call path).
"""

from expcoords._core import so3 as _so3

hat = _so3.hat
vee = _so3.vee
exp = _so3.exp
log = _so3.log
axis_angle = _so3.axis_angle
from_axis_angle = _so3.from_axis_angle
is_rotation = _so3.is_rotation
diagnostics = _so3.diagnostics
nearest_rotation = _so3.nearest_rotation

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
