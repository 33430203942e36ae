from types import ModuleType

__all__ = ["__version__", "so3"]
__version__: str
so3: ModuleType
