"""Python glue of the rotation toolkit: the RNG draw of `random` and scipy conversions.

The per-element numerics are the compiled functions of ``expcoords._core.so3``; only the
random draw (numpy's Generator) and scipy object conversion live here.
"""

from __future__ import annotations

import inspect
import operator
from typing import Any

import numpy as np
import numpy.typing as npt

from expcoords._core import so3 as _so3


def random(
    shape: int | tuple[int, ...] = (),
    rng: int | np.random.Generator | None = None,
    dtype: npt.DTypeLike = np.float64,
) -> npt.NDArray[np.floating]:
    """Rotations drawn uniformly (Haar measure) from SO(3).

    A 4-D standard normal vector is uniform in direction, so its normalised quaternion is
    uniform on S^3 and its rotation uniform on SO(3) (Shoemake 1992; Marsaglia 1972): the
    angle θ has density (1 - cos θ)/π on [0, π] and the axis is uniform on the sphere. The
    Gaussians come from numpy's Generator; the conversion is `from_quat` (Rust).

    Parameters
    ----------
    shape : int or tuple of int, default ()
        Batch shape of the result.
    rng : int, numpy.random.Generator or None, default None
        Seed or Generator (``numpy.random.default_rng(rng)``); the same seed gives the same
        rotations.
    dtype : float32 or float64, default float64
        The Gaussians are drawn in float64 and rounded to `dtype` before normalisation.

    Returns
    -------
    ndarray, shape shape + (3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.random((2, 5), rng=0)
    >>> R.shape
    (2, 5, 3, 3)
    >>> bool(np.all(so3.is_rotation(R)))
    True
    >>> bool(np.all(so3.random(3, rng=7) == so3.random(3, rng=7)))
    True
    """
    dt = np.dtype(dtype)
    if dt not in (np.dtype(np.float32), np.dtype(np.float64)):
        raise TypeError(f"`dtype` must be float32 or float64, got {dt}")
    shp = _shape(shape)
    gen = np.random.default_rng(rng)
    g = gen.standard_normal((*shp, 4)).astype(dt)
    # A draw of exactly (0, 0, 0, 0) has probability 0; redraw it anyway rather than raise.
    zero = ~np.any(g != 0, axis=-1)
    while np.any(zero):
        g[zero] = gen.standard_normal((int(zero.sum()), 4)).astype(dt)
        zero = ~np.any(g != 0, axis=-1)
    result: npt.NDArray[np.floating] = _so3.from_quat(g, order="wxyz")
    return result


def from_scipy(rot: Any) -> npt.NDArray[np.floating]:
    """Rotation matrices of a ``scipy.spatial.transform.Rotation``.

    Through scipy's quaternion (``rot.as_quat()``, scalar last), converted by `from_quat`.
    scipy is not a dependency of expcoords; only an object of it is needed here.

    Parameters
    ----------
    rot : scipy.spatial.transform.Rotation
        A single rotation or a stack.

    Returns
    -------
    ndarray, shape rot's shape + (3, 3)
        float64.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.spatial.transform import Rotation
    >>> from expcoords import so3
    >>> R = so3.from_scipy(Rotation.from_rotvec([0.0, 0.0, 0.5]))
    >>> bool(np.allclose(R, so3.exp([0.0, 0.0, 0.5]), atol=1e-15))
    True
    """
    as_quat = getattr(rot, "as_quat", None)
    if as_quat is None:
        raise TypeError(
            f"`rot` must be a scipy.spatial.transform.Rotation, got {type(rot).__name__}"
        )
    result: npt.NDArray[np.floating] = _so3.from_quat(np.asarray(as_quat()), order="xyzw")
    return result


def to_scipy(R: npt.ArrayLike, check: str = "raise") -> Any:
    """A ``scipy.spatial.transform.Rotation`` of rotation matrices (scipy imported here).

    Through `to_quat` (Shepperd, canonical), so half turns keep `log`'s sign rule. Requires
    scipy; expcoords itself does not depend on it.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    check : {"raise", "project", "none"}, default "raise"
        As for `log`.

    Returns
    -------
    scipy.spatial.transform.Rotation
        A single rotation for shape (3, 3), else a stack of R's batch shape.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> rot = so3.to_scipy(so3.exp([0.0, 0.0, 0.5]))
    >>> np.round(rot.as_rotvec(), 15) + 0.0
    array([0. , 0. , 0.5])
    """
    try:
        from scipy.spatial.transform import Rotation  # type: ignore[import-untyped, unused-ignore]
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("to_scipy needs scipy (pip install scipy)") from e
    q = np.asarray(_so3.to_quat(R, order="xyzw", check=check), dtype=np.float64)
    bad = ~np.all(np.isfinite(q), axis=-1)
    if np.any(bad):
        where = "" if q.ndim == 1 else f" at index {tuple(int(i) for i in np.argwhere(bad)[0])}"
        raise ValueError(f"`R`{where}: not finite (a scipy Rotation cannot hold NaN or Inf)")
    return Rotation.from_quat(q)


def _shape(shape: Any) -> tuple[int, ...]:
    """A batch shape from an int or a sequence of ints, with errors that name `shape`."""
    dims = (shape,) if isinstance(shape, (int, np.integer)) else shape
    try:
        out = tuple(operator.index(d) for d in dims)
    except TypeError:
        raise TypeError(f"`shape` must be an int or a tuple of ints, got {shape!r}") from None
    if any(d < 0 for d in out):
        raise ValueError(f"`shape` must not have negative dimensions, got {shape!r}")
    return out


# numpydoc sections at column 0 (Python < 3.13 keeps the indentation of docstrings).
for _f in (random, from_scipy, to_scipy):
    _f.__doc__ = inspect.cleandoc(_f.__doc__ or "")
