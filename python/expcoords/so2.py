"""The planar rotation group SO(2): angles (...) <-> 2×2 rotation matrices (..., 2, 2).

The principal log is in (-π, π] (a half turn gives +π). float32 stays float32. Every function
here is a compiled entry point of the Rust core.
"""

from expcoords._core import so2 as _so2

# Re-export every compiled entry point of ``expcoords._core.so2`` under its own name.
__all__ = sorted(name for name in dir(_so2) if not name.startswith("_"))
globals().update({name: getattr(_so2, name) for name in __all__})
