"""Every public function and method of the parent (fightersim.uvlm, the F-16 content in
fightersim.aircraft.f16.parent, the CLI fightersim.cli.parent) documents exactly its parameters."""

import inspect

import pytest

import fightersim.parent as parent
from fightersim.aircraft.f16.parent import body_data, calibration, configuration, hifi_reference
from fightersim.aircraft.f16.parent import validation as f16_validation
from fightersim.cli import parent as cli
from fightersim.signals import ramps_and_holds
from fightersim.uvlm import body, body_terms, controls, drag_buildup, flow_solver, frames, geometry, influence, lattice, loads, pressure, \
    separation, shed_path, snapshots, steady, validation, wake

MODULES = [geometry, separation, snapshots, validation, flow_solver, influence, cli, controls, frames, lattice, loads,
           pressure, shed_path, steady, wake, calibration, configuration, hifi_reference, f16_validation,
           ramps_and_holds, body, body_terms, drag_buildup, body_data]
CLASSES = [parent.UVLM, parent.Motion, parent.Mesh, parent.Result, flow_solver.UVLMFlowSolver,
           flow_solver.BodyKinematics, lattice.BoundLattice, wake.Wake, pressure.PressureModel, loads.Loads,
           shed_path.ShedPath, body.Body, body.BodyLoads, body_terms.BodyTerms, drag_buildup.ZeroLiftDrag]


def _public_functions():
    for mod in MODULES:
        for name, f in vars(mod).items():
            if name.startswith("_") or not inspect.isfunction(f) or f.__module__ != mod.__name__:
                continue
            yield f"{mod.__name__}.{name}", f
    for cls in CLASSES:
        for name, f in vars(cls).items():
            if (name.startswith("_") and name != "__init__") or not inspect.isfunction(f):
                continue
            if name == "__init__":
                if cls is not parent.Result:  # Result is filled by the solver; its fields are Attributes
                    yield f"{cls.__name__}", f
            else:
                yield f"{cls.__name__}.{name}", f


CASES = list(_public_functions())


@pytest.mark.parametrize("qual, f", CASES, ids=[c[0] for c in CASES])
def test_docstring_lists_parameters(qual, f, documented):
    params = [p for p in inspect.signature(f).parameters if p not in ("self", "cls")]
    doc = inspect.getdoc(f) or ""
    if f.__name__ == "__init__":
        cls = {c.__name__: c for c in CLASSES}[qual]
        doc = inspect.getdoc(cls) or ""
    if not params:
        return
    assert doc, f"{qual} has no docstring"
    assert documented(doc) == params, f"{qual}: documented {documented(doc)} != signature {params}"
