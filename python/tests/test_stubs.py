"""The hand-written type stubs name exactly what the extension binds."""
import ast
import pathlib

import pytest

import tango

STUBS = pathlib.Path(__file__).resolve().parents[1] / "tango"


def stub_names(path):
    """{top-level name: set of member names (None for functions)}, private names skipped."""
    names = {}
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.ClassDef):
            members = set()
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AnnAssign, ast.Assign)):
                    name = item.name if isinstance(item, ast.FunctionDef) else (
                        item.target.id if isinstance(item, ast.AnnAssign) else item.targets[0].id)
                    members.add(name)
            names[node.name] = members
        elif isinstance(node, ast.FunctionDef):
            names[node.name] = None
        elif isinstance(node, ast.AnnAssign):  # module constants
            names[node.target.id] = None
    return names


# A robot build (tango.WITH_SIM False) binds no sim / eval, and tango.topomap has no
# simulator functions: those stubs are checked in simulator builds.
@pytest.mark.parametrize("stub, module", [
    ("_tango.pyi", tango._tango), ("perception.pyi", tango.perception), ("control.pyi", tango.control),
    ("nav.pyi", tango.nav)] + ([("sim.pyi", tango.sim), ("topomap.pyi", tango.topomap), ("eval.pyi", tango.eval)]
                               if tango.WITH_SIM else []))
def test_stubs_match_the_extension(stub, module):
    stubs = stub_names(STUBS / stub)
    runtime = {n for n in dir(module) if not n.startswith("_") and not type(getattr(module, n)).__name__ == "module"}
    assert set(stubs) == runtime
    for name, members in stubs.items():
        if members is None:
            continue
        obj = getattr(module, name)
        for member in members:
            assert hasattr(obj, member), f"{name}.{member} is in the stub but not bound"
        bound = {m for m in vars(obj) if not m.startswith("_")} - {"name", "value"}
        missing = bound - members
        assert not missing, f"{name}: bound but not in the stub: {sorted(missing)}"
