"""The parent vortex lattice as the flow solver of a virtual flight test.

:func:`parent_aero` builds the F-16 parent (``fightersim.parent.f16_configuration``: the
body grid and seven control-surface grids, two flaps, two flaperons, two stabilators and the
rudder) at the test's Mach number behind the ``FlowSolver`` protocol and wraps it as the
aircraft's aerodynamics (:class:`~fightersim.aero.FlowSolverAero`), with the moment transfer
from the mesh's reference point to the aircraft's centre of gravity.  Any other
``FlowSolver`` (an external CFD code) flies the same way through ``FlowSolverAero``.
"""

from __future__ import annotations

import numpy as np

from ..aero.flow_solver import FlowSolverAero
from ..errors import InputError

__all__ = ["parent_aero", "profile_drag", "body_drag"]


def parent_aero(aircraft, mach: float, n_panels: int = 500, wake_rows: int = 30, separation: bool = True,
                mesh=None, attitude=None, rho: float | None = None) -> FlowSolverAero:
    """The F-16 parent at ``mach`` as the aerodynamics of ``aircraft``.

    Parameters
    ----------
    aircraft : F16
        Its ``xcg`` (fraction of the mean chord) sets the moment transfer.
    mach : float
        The solver's Mach number (Prandtl-Glauert-Goethert; factorized once).
    n_panels : int
        Panels of ``f16_configuration`` (ignored with ``mesh``).
    wake_rows : int
        Wake rows kept.
    separation : bool
        The F-16's calibrated strip separation.
    mesh : Mesh, optional
        A mesh instead of ``f16_configuration(n_panels)``.
    attitude : (float, float, float), optional
        The grids' initial Euler angles (rad).
    rho : float, optional
        Air density (slug/ft^3) of the condition: the Reynolds number of the parent's
        zero-lift drag build-up (a mesh with a body); the solver's default (sea level)
        without.  The coefficients themselves do not depend on it.

    Returns
    -------
    FlowSolverAero
    """
    from ..parent import F16_GEOMETRY, UVLM, f16_configuration
    from ..uvlm.flow_solver import UVLMFlowSolver

    if mesh is None:
        mesh = f16_configuration(n_panels)
    kwargs = {} if rho is None else {"rho": float(rho)}
    solver = UVLM(mesh, wake_rows=wake_rows, separation=separation, mach=mach, **kwargs)
    shift = float(F16_GEOMETRY["xcg_ref"]) - float(aircraft.xcg)
    aero = FlowSolverAero(UVLMFlowSolver(solver), moment_shift=shift,
                          cbar_over_b=mesh.ref_chord / mesh.ref_span, attitude=attitude)
    aero.description = f"parent UVLM ({mesh.n_panels} panels, {wake_rows} wake rows, Mach {mach:g})"
    return aero


def body_drag(coefficients, alpha: float, beta: float = 0.0) -> float:
    """Drag coefficient (wind axes) of body-axis ``Cx, Cy, Cz, ...`` at ``alpha``, ``beta`` (rad)."""
    cx, cy, cz = coefficients[0], coefficients[1], coefficients[2]
    ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
    return float(-(cx * ca * cb + cy * sb + cz * sa * cb))


def profile_drag(tables_coefficients, flow_coefficients, alpha: float, beta: float = 0.0) -> float:
    """The drag a flow solver lacks against the tables at one point.

    ``cd0 = CD_tables - CD_flow`` at the pre-trim (clipped at 0): the database supplies
    the drag the lattice does not compute (its own is the normal-force drag of its surfaces
    and, with a body, the component build-up of the zero-lift drag), so that the real trim
    starts from the tables' drag.

    Parameters
    ----------
    tables_coefficients, flow_coefficients : sequence of float
        ``Cx, Cy, Cz, ...`` (body axes) of the tables and of the settled flow solver.
    alpha, beta : float
        The point (rad).

    Returns
    -------
    float
    """
    cd = body_drag(tables_coefficients, alpha, beta) - body_drag(flow_coefficients, alpha, beta)
    if not np.isfinite(cd):
        raise InputError(f"profile_drag: non-finite coefficients ({tables_coefficients!r}, {flow_coefficients!r})")
    return max(0.0, cd)
