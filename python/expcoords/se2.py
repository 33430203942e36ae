"""Planar rigid motions SE(2): twists (vx, vy, θ) (..., 3) <-> 3×3 homogeneous matrices.

An element is ``[[R(θ), p], [0, 0, 1]]`` of shape (..., 3, 3), bottom row exactly (0, 0, 1) in
every result; twists put the translation first, as in MLS. float32 stays float32. Every
function here is a compiled entry point of the Rust core.
"""

from expcoords._core import se2 as _se2

# Re-export every compiled entry point of ``expcoords._core.se2`` under its own name.
__all__ = sorted(name for name in dir(_se2) if not name.startswith("_"))
globals().update({name: getattr(_se2, name) for name in __all__})
