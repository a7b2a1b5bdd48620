"""tango: object-level topometric visual navigation (TANGO, ICRA 2025).

The classes and functions live in the C++ extension ``tango._tango``; this package
re-exports them. ``tango.Error`` (a ``ValueError``) is raised for every bad input.
Stages are submodules: ``tango.sim`` (scene model, mesh import, ...).
"""
import sys as _sys

from . import _tango
from ._tango import *  # noqa: F401,F403
from ._tango import Error, sim

# Make `import tango.sim` / `from tango.sim import ...` work for the extension submodule.
_sys.modules[__name__ + ".sim"] = sim

__all__ = [name for name in dir(_tango) if not name.startswith("_")]
