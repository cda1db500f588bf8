"""Every public function and method of fightersim.rom documents exactly its parameters."""

from __future__ import annotations

import inspect

import pytest

from fightersim import rom


def _callables():
    for name in rom.__all__:
        obj = getattr(rom, name)
        if inspect.isfunction(obj):
            yield name, obj
    for cls in (rom.ROM, rom.POD, rom.Snapshots):
        for name, meth in vars(cls).items():
            if name.startswith("_"):
                continue
            if inspect.isfunction(meth):
                yield f"{cls.__name__}.{name}", meth
            elif isinstance(meth, classmethod):
                yield f"{cls.__name__}.{name}", meth.__func__


CASES = list(_callables())


@pytest.mark.parametrize("qualname, fn", CASES, ids=[c[0] for c in CASES])
def test_docstring_documents_exactly_the_parameters(qualname, fn, documented):
    doc = inspect.getdoc(fn)
    assert doc, f"{qualname} has no docstring"
    params = [p for p in inspect.signature(fn).parameters if p not in ("self", "cls")]
    assert documented(inspect.cleandoc(doc)) == params, qualname
