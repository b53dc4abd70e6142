"""The shipped stubs formation/_formation.pyi against the module: the same classes, functions, methods
and properties, and the same parameter names (inspect.signature for the Python-level methods, the
pybind11 signature line for the others)."""

import ast
import inspect
import os
import re

import formation
from formation import _formation

STUB = os.path.join(os.path.dirname(formation.__file__), "_formation.pyi")


def stub_tree():
    with open(STUB) as f:
        return ast.parse(f.read())


def stub_params(node):
    a = node.args
    names = [x.arg for x in a.posonlyargs + a.args]
    if a.vararg:
        names.append(a.vararg.arg)
    names += [x.arg for x in a.kwonlyargs]
    if a.kwarg:
        names.append(a.kwarg.arg)
    return names


def runtime_params(f):
    try:
        return list(inspect.signature(f).parameters)
    except (TypeError, ValueError):  # a pybind11 function: "name(a: T, b: U = ...) -> R" on its first line
        first = (f.__doc__ or "").splitlines()[0]
        inner = first[first.index("(") + 1:first.rindex(")")]
        depth, cur, parts = 0, "", []
        for ch in inner:
            depth += ch in "([{" and 1 or 0
            depth -= ch in ")]}" and 1 or 0
            if ch == "," and depth == 0:
                parts.append(cur)
                cur = ""
            else:
                cur += ch
        if cur.strip():
            parts.append(cur)
        return [re.split(r"[:=]", p)[0].strip() for p in parts]


def public_members(cls):
    return {k for k in vars(cls) if not k.startswith("_") or k in ("__init__",)}


def test_stub_matches_module():
    tree = stub_tree()
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    functions = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    module_names = {k for k, v in vars(_formation).items() if not k.startswith("__")}
    assert set(classes) | set(functions) == module_names
    for name, node in functions.items():
        assert stub_params(node) == runtime_params(getattr(_formation, name)), name
    for name, node in classes.items():
        cls = getattr(_formation, name)
        if issubclass(cls, BaseException):
            assert [b.id for b in node.bases] == [b.__name__ for b in cls.__bases__]
            continue
        members = {}
        for item in node.body:
            if isinstance(item, ast.FunctionDef):
                members[item.name] = item
            elif isinstance(item, ast.AnnAssign):
                members[item.target.id] = None
        want = public_members(cls) - {"__init__"} | {"__init__"}
        got = set(members) - {"__eq__"}
        assert got == want, (name, got ^ want)
        for m, item in members.items():
            attr = inspect.getattr_static(cls, m)
            if isinstance(attr, property):
                assert item is None or any(isinstance(d, ast.Name) and d.id == "property" for d in item.decorator_list)
                continue
            if item is not None and m != "__eq__":
                params = stub_params(item)
                f = getattr(cls, m)
                rt = runtime_params(f)
                if isinstance(attr, staticmethod) or (rt and rt[0] != "self" and params[:1] != ["self"]):
                    assert params == rt, (name, m)
                else:
                    assert params[1:] == rt[1:], (name, m, params, rt)


def test_stub_is_installed_with_py_typed():
    assert os.path.exists(os.path.join(os.path.dirname(formation.__file__), "py.typed"))
