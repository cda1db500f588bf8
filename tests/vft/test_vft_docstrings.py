"""Every public callable of fightersim.vft documents exactly its parameters."""

from __future__ import annotations

import inspect

import pytest

from fightersim import vft


def _callables():
    for name in vft.__all__:
        obj = getattr(vft, name)
        if inspect.isfunction(obj):
            yield name, obj
        elif inspect.isclass(obj):
            yield name, obj
            for mname, meth in vars(obj).items():
                if not mname.startswith("_") and inspect.isfunction(meth):
                    yield f"{name}.{mname}", meth
                elif isinstance(meth, classmethod):
                    yield f"{name}.{mname}", meth.__func__


CASES = list(_callables())


@pytest.mark.parametrize("qualname, fn", CASES, ids=[c[0] for c in CASES])
def test_docstring_documents_exactly_the_parameters(qualname, fn, documented):
    doc = inspect.getdoc(fn)
    assert doc, f"{qualname} has no docstring"
    if inspect.isclass(fn) and "\nParameters\n" not in "\n" + doc:
        return  # a dataclass documents its attributes instead
    target = fn.__init__ if inspect.isclass(fn) else fn
    params = [p for p in inspect.signature(target).parameters if p not in ("self", "cls")]
    assert documented(inspect.cleandoc(doc)) == params, qualname
