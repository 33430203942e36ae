from types import ModuleType

__version__: str
so3: ModuleType
