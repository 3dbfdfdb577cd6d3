"""rotlib's typed public API: py.typed ships, every public signature is annotated with real types
(``ArrayLike`` where the docstring says array_like, no bare ``object``), the annotations resolve,
and the See Also sections name objects that exist and link the functions that belong together.

mypy is not part of the test environment; the annotations were checked with
``mypy --ignore-missing-imports`` on the modules of TYPED_MODULES (sympy has no stubs).
"""

from __future__ import annotations

import ast
import inspect
import re
import tomllib
import typing
from pathlib import Path

import pytest

import rotlib as rl
from rotlib import sym, verify

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "rotlib"

# the modules whose annotations are the public API's (rotlib.exercises is not typed yet, rotlib.plot
# only scanned for `object`, below; rotlib._kernels is private and trusts its arrays)
TYPED_MODULES = [
    "__init__.py", "_conventions.py", "_validate.py", "axis_angle.py", "calculus.py",
    "euler.py", "interpolate.py", "matrices.py", "quaternion.py", "sym.py", "verify.py",
]  # fmt: skip

# where `object` is the honest type: anything at all is accepted and looked at
OBJECT_ALLOWED = {
    ("_validate.py", "_describe", "x"),  # names what it got, for an error message
    ("_validate.py", "is_real_number", "x"),  # the question is whether x is a number
    ("quaternion.py", "__eq__", "other"),  # object.__eq__'s signature
    ("sym.py", "__eq__", "other"),
    # whether alt is a usable text alternative is the question, and a non-string gets its answer
    ("plot/core.py", "alt_text_problem", "alt"),
}
# every module of rotlib.plot, found afresh so a new one is scanned too (not all its parameters are
# annotated, so only the `object` scan applies there)
PLOT_MODULES = sorted(f"plot/{p.name}" for p in (PACKAGE / "plot").glob("*.py"))


def _public_callables():
    """(name, function) for every public function and method of rotlib, verify and sym."""
    out = []
    for modname, mod in (("rotlib", rl), ("rotlib.verify", verify), ("rotlib.sym", sym)):
        for name in mod.__all__:
            obj = getattr(mod, name)
            if inspect.isfunction(obj):
                out.append((f"{modname}.{name}", obj))
            elif inspect.isclass(obj) and not issubclass(obj, Warning):
                for attr, member in vars(obj).items():
                    if attr.startswith("_") and attr not in ("__init__", "__mul__", "__pow__"):
                        continue
                    if isinstance(member, property):
                        member = member.fget
                    member = getattr(member, "__func__", member)
                    if inspect.isfunction(member):
                        out.append((f"{modname}.{name}.{attr}", member))
    return out


PUBLIC = _public_callables()
IDS = [n for n, _ in PUBLIC]


def test_py_typed_marker_exists_and_ships():
    assert (PACKAGE / "py.typed").is_file()
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())
    assert "py.typed" in data["tool"]["setuptools"]["package-data"]["rotlib"]


def test_the_public_api_is_large_enough_to_mean_something():
    names = set(IDS)
    assert len(PUBLIC) > 60
    for expected in ("rotlib.slerp", "rotlib.Quaternion.from_matrix", "rotlib.sym.rot_x",
                     "rotlib.verify.holds", "rotlib.Quaternion.__mul__"):  # fmt: skip
        assert expected in names


@pytest.mark.parametrize(("name", "func"), PUBLIC, ids=IDS)
def test_public_signature_is_fully_annotated_and_resolves(name, func):
    hints = typing.get_type_hints(func)  # NameError if an annotation names nothing
    sig = inspect.signature(func)
    for p in sig.parameters.values():
        if p.name in ("self", "cls"):
            continue
        assert p.name in hints, f"{name}: parameter {p.name!r} has no annotation"
    assert "return" in hints, f"{name}: no return annotation"


def _array_like_params(doc: str) -> set[str]:
    """The parameters that a numpydoc Parameters section types as (float or) array_like."""
    m = re.search(r"^Parameters\n-+\n(.*?)(?:\n\n[A-Z][a-z]+(?: [A-Z][a-z]+)?\n-+\n|\Z)", doc,
                  re.M | re.S)  # fmt: skip
    if not m:
        return set()
    names = set()
    for line in m.group(1).splitlines():
        head = re.match(r"^(\w+(?:, \w+)*) : (.*)$", line)
        if head and "array_like" in head.group(2):
            names.update(head.group(1).split(", "))
    return names


@pytest.mark.parametrize(("name", "func"), PUBLIC, ids=IDS)
def test_array_like_in_the_docstring_is_array_like_in_the_annotation(name, func):
    documented = _array_like_params(inspect.getdoc(func) or "")
    raw = {p.name: str(p.annotation) for p in inspect.signature(func).parameters.values()}
    for p in documented:
        assert "ArrayLike" in raw[p], f"{name}: {p} is array_like in the docs, {raw[p]} in code"
    for p, annotation in raw.items():
        if "ArrayLike" in annotation and documented:
            assert p in documented, f"{name}: {p} is {annotation} but not documented array_like"


def _object_annotations(path: Path, label: str | None = None) -> set[tuple[str, str, str]]:
    """(label, function, parameter or "return") for each annotation that names `object`."""
    label = path.name if label is None else label
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if not isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            continue
        a = node.args
        for arg in [*a.posonlyargs, *a.args, *a.kwonlyargs, a.vararg, a.kwarg]:
            if arg is not None and arg.annotation is not None:
                if re.search(r"\bobject\b", ast.unparse(arg.annotation)):
                    found.add((label, node.name, arg.arg))
        if node.returns is not None and re.search(r"\bobject\b", ast.unparse(node.returns)):
            found.add((label, node.name, "return"))
    return found


def test_object_annotations_only_where_anything_is_accepted():
    scanned = TYPED_MODULES + PLOT_MODULES
    found = set().union(*(_object_annotations(PACKAGE / f, f) for f in scanned))
    assert found - OBJECT_ALLOWED == set(), "annotate these with their real types"
    assert OBJECT_ALLOWED <= found, "an allowed `object` is gone: drop it from OBJECT_ALLOWED"


def test_the_object_scan_covers_rotlib_plot():
    assert len(PLOT_MODULES) >= 10 and {"plot/__init__.py", "plot/euler.py"} <= set(PLOT_MODULES)


def test_the_object_scan_sees_an_object_annotation(tmp_path):
    planted = tmp_path / "planted.py"
    planted.write_text("def f(x: object, y: int) -> list[object]:\n    return [x]\n")
    assert _object_annotations(planted) == {("planted.py", "f", "x"), ("planted.py", "f", "return")}


# --- See Also ----------------------------------------------------------------------------------


def _see_also(doc: str) -> list[str]:
    m = re.search(r"^See Also\n-+\n(.*?)(?:\n\n|\Z)", doc, re.M | re.S)
    if not m:
        return []
    names = []
    for line in m.group(1).splitlines():
        if line.startswith(" "):  # a continued description
            continue
        names += [n.strip() for n in line.split(" : ")[0].split(",")]
    return names


def _resolve(ref: str, func) -> object:
    if ref.startswith("rotlib."):
        obj: object = rl
        for part in ref.split(".")[1:]:
            obj = getattr(obj, part)
        return obj
    module = inspect.getmodule(func)
    head, *rest = ref.split(".")
    obj = getattr(module, head)
    for part in rest:
        obj = getattr(obj, part)
    return obj


@pytest.mark.parametrize(("name", "func"), PUBLIC, ids=IDS)
def test_see_also_names_exist(name, func):
    for ref in _see_also(inspect.getdoc(func) or ""):
        try:
            _resolve(ref, func)
        except AttributeError:
            pytest.fail(f"{name}: See Also names {ref!r}, which does not exist")


Q = rl.Quaternion
# functions that belong together: each names the other in its See Also
PAIRS = [
    (Q.from_matrix, Q.to_matrix),
    (Q.from_axis_angle, Q.to_axis_angle),
    (Q.from_euler, Q.to_euler),
    (Q.exp, Q.log),
    (Q.conj, Q.inverse),
    (rl.euler_to_matrix, rl.matrix_to_euler),
    (rl.axis_angle_to_matrix, rl.matrix_to_axis_angle),
    (rl.slerp, rl.nlerp),
    (rl.nlerp, rl.lerp),
    (rl.slerp, rl.slerp_vectors),
    (rl.axis_angle_lerp, rl.axis_angle_slerp),
    (rl.quaternion_derivative, rl.angular_velocity),
    (rl.is_rotation_matrix, rl.frame_to_matrix),
    (rl.rot_x, rl.rot_y),
    (rl.rot_y, rl.rot_z),
    (verify.holds, verify.fails),
    (sym.trig_zero, sym.remainder),
]


def _see_also_targets(func) -> list[object]:
    return [_resolve(ref, func) for ref in _see_also(inspect.getdoc(func) or "")]


@pytest.mark.parametrize(("a", "b"), PAIRS, ids=[f"{a.__name__}-{b.__name__}" for a, b in PAIRS])
def test_functions_that_belong_together_name_each_other(a, b):
    assert any(t == b for t in _see_also_targets(a)), f"{a.__qualname__} does not name {b}"
    assert any(t == a for t in _see_also_targets(b)), f"{b.__qualname__} does not name {a}"


def test_integrate_names_its_right_hand_side():
    assert rl.quaternion_derivative in _see_also_targets(rl.integrate_angular_velocity)
    assert rl.integrate_angular_velocity in _see_also_targets(rl.quaternion_derivative)


def test_the_see_also_parser_reads_numpydoc():
    doc = "Summary.\n\nSee Also\n--------\na, b : Both.\n    More text.\nrotlib.c : One.\n\nNotes"
    assert _see_also(doc) == ["a", "b", "rotlib.c"]
