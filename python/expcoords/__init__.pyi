from expcoords import so3 as so3

__version__: str
__all__ = ["__version__", "so3"]
