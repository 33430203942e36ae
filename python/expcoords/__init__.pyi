from expcoords import se2 as se2
from expcoords import se3 as se3
from expcoords import so2 as so2
from expcoords import so3 as so3

__version__: str
__all__ = ["__version__", "se2", "se3", "so2", "so3"]
