"""tango: object-level topometric visual navigation (TANGO, ICRA 2025).

The classes and functions live in the C++ extension ``tango._tango``; this package
re-exports them. ``tango.Error`` (a ``ValueError``) is raised for every bad input.
Stages are submodules, in dependency order: ``tango.sim`` (scenes, renderer, navmesh,
agent, episodes), ``tango.perception`` (segments and back-ends), ``tango.topomap`` (map,
planner, localiser, goal masks), ``tango.control`` (TANGO and RoboHop controllers) and
``tango.eval`` (world and episode runner).
"""
import sys as _sys

from . import _tango
from ._tango import *  # noqa: F401,F403
from ._tango import Error, control, perception, sim, topomap
from ._tango import __git_commit__, __version__  # "0.1.0+<commit>", the commit alone
from ._tango import eval  # noqa: A004 (the stage's name)

# Make `import tango.sim` / `from tango.control import ...` work for the extension submodules.
for _name in ("sim", "perception", "topomap", "control", "eval"):
    _sys.modules[__name__ + "." + _name] = getattr(_tango, _name)

# `from tango import *` must not shadow the builtin eval().
__all__ = [name for name in dir(_tango) if not name.startswith("_") and name != "eval"]
