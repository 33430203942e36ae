"""expcoords: exact, fast exponential coordinates of rotations.

The system of Murray, Li & Sastry, *A Mathematical Introduction to Robotic Manipulation*,
§2.2: hat/vee, Rodrigues' exponential, the logarithm (exact at θ = 0 and θ = π), Euler's
rotation theorem. Numerics live in a Rust core; :mod:`expcoords.so3` re-exports its compiled
entry points; :mod:`expcoords.se3`, :mod:`expcoords.so2` and :mod:`expcoords.se2` do the
same for rigid motions and the planar groups.
"""

from expcoords import se2, se3, so2, so3
from expcoords._core import __version__

__all__ = ["__version__", "se2", "se3", "so2", "so3"]
