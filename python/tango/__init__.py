"""tango: object-level topometric visual navigation (TANGO, ICRA 2025).

The classes and functions live in the C++ extension ``tango._tango``; this package
re-exports them. ``tango.Error`` (a ``ValueError``) is raised for every bad input.
Stages are submodules, in dependency order: ``tango.sim`` (scenes, renderer, navmesh,
agent, episodes), ``tango.perception`` (segments and back-ends), ``tango.topomap`` (map,
planner, localiser, goal masks), ``tango.control`` (TANGO and RoboHop controllers),
``tango.nav`` (the Navigator: one step per camera frame) and ``tango.eval`` (world and
episode runner). The Navigator's types are also here: ``tango.Navigator``,
``tango.NavigatorConfig``, ``tango.NavGoal``, ``tango.NavMap``.

A robot build (``-DTANGO_WITH_SIM=OFF``, ``tango.WITH_SIM`` is False) has no
``tango.sim`` and no ``tango.eval``.
"""
import sys as _sys

from . import _tango
from ._tango import *  # noqa: F401,F403
from ._tango import Error, WITH_SIM, control, nav, perception, topomap
from ._tango import __git_commit__, __version__  # "0.1.0+<commit>", the commit alone

_STAGES = ["perception", "topomap", "control", "nav"]
if WITH_SIM:
    from ._tango import sim  # noqa: F401
    from ._tango import eval  # noqa: A004,F401 (the stage's name)
    _STAGES += ["sim", "eval"]

# Make `import tango.sim` / `from tango.control import ...` work for the extension submodules.
for _name in _STAGES:
    _sys.modules[__name__ + "." + _name] = getattr(_tango, _name)

Navigator, NavigatorConfig, NavGoal, NavMap, NavStep = (nav.Navigator, nav.NavigatorConfig, nav.NavGoal,
                                                        nav.NavMap, nav.NavStep)

# `from tango import *` must not shadow the builtin eval().
__all__ = [name for name in dir(_tango) if not name.startswith("_") and name != "eval"]
__all__ += ["Navigator", "NavigatorConfig", "NavGoal", "NavMap", "NavStep"]
