"""Optional dependencies, imported on first use so that ``import seaforce`` needs numpy alone."""

import importlib
from types import ModuleType

# The Debian package that provides each optional module (the project installs Debian's Python).
_DEBIAN_PACKAGES = {"pandas": "python3-pandas"}


def require(module: str, purpose: str) -> ModuleType:
    """The module, or an ImportError that says what needs it and which package to install."""
    try:
        return importlib.import_module(module)
    except ImportError as error:
        package = _DEBIAN_PACKAGES.get(module, module)
        raise ImportError(f"{purpose} needs {module}, which is not installed: "
                          f"apt-get install {package}") from error
