"""Steady vortex-lattice solutions: a straight wake along the free stream, solved directly.

The same lattice as the unsteady runs, one straight wake ring per strip (200 spans long by
default) behind the trailing-edge rings' quarter-panel legs; the induced drag comes from a
Trefftz-plane integral.  Also the static loads of a separation model applied to attached
steady solutions (:func:`attached_sweep`, :func:`static_coefficients`), which is how a
separation calibration is fitted: the model degrades loads only, so one attached solution
per alpha serves every parameter set.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .body_terms import ring_segments
from .controls import deflected_normals, surface_deflections
from .frames import body_velocity, stretched_direction
from .influence import ring_influence_matrix, segments_induced_velocity
from .separation import SeparationParams, blend_loads, static_attachment

# ``UVLM`` in the annotations below is :class:`fightersim.uvlm.solver.UVLM`, named, not imported:
# the solver imports this module, and an import back (even for type checking only) would be a cycle

__all__ = ["SteadyResult", "solve_steady", "trefftz_drag", "attached_sweep", "static_coefficients"]


@dataclass
class SteadyResult:
    """Steady vortex-lattice solution (free wake straight along the free stream).

    Attributes
    ----------
    coefficients : dict of str to float
        CL, CD (pressure), CY, Cl, Cm, Cn and body Cx, Cy, Cz.
    delta_cp : ndarray (n_panels,)
        Pressure-jump coefficient (lower minus upper).
    gamma : ndarray (n_panels,)
        Ring circulations [length^2/s].
    cdi_trefftz : float
        Induced drag coefficient from a Trefftz-plane integral.
    span_efficiency : float
        CL^2 / (pi AR CDi).
    separation : ndarray (n_strips,)
        Static separation state of every strip.
    alpha_eff : ndarray (n_strips,)
        Effective angle of each strip [rad]: ``arcsin(cn / 2 pi)`` of its attached
        quasi-steady sectional normal force (what the separation state follows).
    delta_cp_attached : ndarray (n_panels,)
        Pressure jump before the separation model.
    alpha_flow : ndarray (n_strips,)
        Angle of the kinematic flow (free stream, rates, deflections) to each strip [rad]
        (what a separated strip's load follows).
    """

    coefficients: dict
    delta_cp: np.ndarray
    gamma: np.ndarray
    cdi_trefftz: float
    span_efficiency: float
    separation: np.ndarray
    alpha_eff: np.ndarray
    delta_cp_attached: np.ndarray = field(default=None)
    alpha_flow: np.ndarray = field(default=None)


def solve_steady(solver: UVLM, alpha_deg: float, beta_deg: float, speed: float, p: float, q: float, r: float,
                 wake_length: float | None, deflections_deg: dict[str, float]) -> SteadyResult:
    """Steady solution of a solver's lattice as it is placed (see :meth:`UVLM.steady`).

    Parameters
    ----------
    solver : UVLM
        The solver; its lattice must have the steady trailing-edge placement.
    alpha_deg, beta_deg : float
        Angle of attack and sideslip [deg].
    speed : float
        Flight speed [length/s].
    p, q, r : float
        Body rates [rad/s].
    wake_length : float or None
        Wake length [length]; None: 200 reference spans.
    deflections_deg : dict of str to float
        Surface or pilot-control deflections [deg].

    Returns
    -------
    SteadyResult
    """
    mesh, lat = solver.mesh, solver.lattice
    sm = lat.sm
    alpha, beta = np.radians(alpha_deg), np.radians(beta_deg)
    omega = np.array([p, q, r], dtype=float)
    vb = body_velocity(speed, alpha, beta)
    d = stretched_direction(-vb / speed, solver.beta_pg)
    L = wake_length if wake_length is not None else 200.0 * mesh.ref_span
    te = lat.te_points
    rings = []
    for s in range(sm.wake_n_span.size):
        po, ns = sm.wake_point_offset[s], sm.wake_n_span[s]
        for j in range(ns):
            a, b = te[po + j], te[po + j + 1]
            rings.append((a, b, b + L * d, a + L * d))
    rings = np.ascontiguousarray(np.array(rings))
    W = ring_influence_matrix(lat.cx, lat.cy, lat.cz, rings, lat.bound_core)
    nrm = deflected_normals(mesh, surface_deflections(mesh, deflections_deg))
    A = np.einsum("ijk,ik->ij", lat.V, nrm)
    A[:, sm.te_panels] += np.einsum("ijk,ik->ij", W, nrm)
    u_kin = -(vb + np.cross(omega, mesh.collocation - mesh.ref_point))
    gamma = np.linalg.solve(A, -np.einsum("ij,ij->i", u_kin, nrm))
    v_w = np.einsum("ijk,j->ik", W, gamma[sm.te_panels])
    Q = u_kin + v_w
    dcp, aeff, aflow = solver.pressure.jump(Q, u_kin, gamma, np.zeros_like(gamma), speed, nrm)
    dcp_att = dcp
    x = np.ones(mesh.n_strips)
    if solver.sep is not None:
        x = static_attachment(aeff, solver.sep)
        dcp = blend_loads(dcp, mesh.strip, x, aflow, solver.sep, mesh.areas)
    body = None
    if solver.body is not None:
        body = solver.body.terms(vb, omega, speed, lat, gamma, [ring_segments(rings, gamma[sm.te_panels])], None)
    coeffs = solver.loads.coefficients(dcp, nrm, alpha, beta, None, body)
    cdi = trefftz_drag(rings, gamma[sm.te_panels], L, d, speed, mesh.ref_chord, sm.ref_area, solver.beta_pg)
    cl = coeffs["CL"]
    ar = mesh.ref_span ** 2 / mesh.ref_area
    e = cl * cl / (np.pi * ar * cdi) if cdi > 0 else float("nan")
    return SteadyResult(coeffs, dcp, gamma, cdi, e, x, aeff, dcp_att, aflow)


def trefftz_drag(rings: np.ndarray, gte: np.ndarray, L: float, d: np.ndarray, speed: float, ref_chord: float,
                 ref_area: float, beta: float) -> float:
    """Induced drag coefficient from the velocity the wake induces on itself far downstream.

    Parameters
    ----------
    rings : ndarray (n_strips, 4, 3)
        The straight wake rings (stretched frame).
    gte : ndarray (n_strips,)
        Their circulations.
    L : float
        Wake length [length]; the Trefftz plane is at L/2.
    d : ndarray (3,)
        Unit vector along the wake (stretched frame).
    speed : float
        Flight speed [length/s].
    ref_chord : float
        Reference chord [length] (scales the segments' core).
    ref_area : float
        Reference area of the stretched lattice [length^2].
    beta : float
        Prandtl-Glauert factor.

    Returns
    -------
    float
    """
    mid = 0.25 * (rings[:, 0] + rings[:, 1] + rings[:, 2] + rings[:, 3])  # at L/2 downstream
    a = np.concatenate([rings[:, 3], rings[:, 1]])  # streamwise legs only (doubly infinite there)
    b = np.concatenate([rings[:, 0], rings[:, 2]])
    g = np.concatenate([gte, gte])
    px, py, pz = [np.ascontiguousarray(mid[:, k]) for k in range(3)]
    ux, uy, uz = np.zeros_like(px), np.zeros_like(px), np.zeros_like(px)
    segments_induced_velocity(px, py, pz, *[np.ascontiguousarray(v) for v in (a[:, 0], a[:, 1], a[:, 2],
                              b[:, 0], b[:, 1], b[:, 2])], g, np.full(g.size, 1e-9 * ref_chord), ux, uy, uz)
    v = np.stack([ux, uy, uz], axis=1)
    span_vec = rings[:, 1] - rings[:, 0]
    span_vec -= np.outer(span_vec @ d, d)  # projected on the Trefftz plane
    nrm = np.cross(d, span_vec)  # (d x s): "up" for a wing spanning +y with wake along -x
    # Di = -rho/2 sum G (v . n_hat) |s| = -rho/2 sum G v.(d x s)
    di_over_rho = -0.5 * np.sum(gte * np.einsum("ij,ij->i", v, nrm))
    q_over_rho = 0.5 * speed * speed
    # stretched frame: a lattice stretched by 1/beta has the same induced-drag factor
    return float(di_over_rho / (q_over_rho * ref_area * beta))


def attached_sweep(solver: UVLM, alphas_deg: np.ndarray, **deflections_deg: float) -> list:
    """Attached-flow steady solutions at each alpha (separation off).

    Parameters
    ----------
    solver : UVLM
        Solver (its ``sep`` is ignored here).
    alphas_deg : ndarray
        Angles of attack [deg].
    **deflections_deg : float
        Surface or pilot-control deflections [deg] (e.g. ``lef_deg=25``).

    Returns
    -------
    list of SteadyResult
    """
    sep, solver.sep = solver.sep, None
    try:
        return [solver.steady(float(a), **deflections_deg) for a in alphas_deg]
    finally:
        solver.sep = sep


def static_coefficients(solver: UVLM, sweep: list, alphas_deg: np.ndarray, params: SeparationParams | None,
                        **deflections_deg: float) -> dict[str, np.ndarray]:
    """Static CL and Cm with a separation model applied to attached solutions.

    Parameters
    ----------
    solver : UVLM
        The solver used for the sweep.
    sweep : list of SteadyResult
        The attached solutions of :func:`attached_sweep`.
    alphas_deg : ndarray
        Their angles [deg].
    params : SeparationParams or None
        Separation parameters (None: attached).
    **deflections_deg : float
        The deflections the sweep was solved with (they turn the panels' force directions).

    Returns
    -------
    dict with ``CL`` and ``Cm`` arrays.
    """
    m = solver.mesh
    n_p = deflected_normals(m, surface_deflections(m, deflections_deg))
    cl, cm = [], []
    for a, r in zip(alphas_deg, sweep):
        dcp = r.delta_cp_attached
        if params is not None:
            dcp = blend_loads(dcp, m.strip, static_attachment(r.alpha_eff, params), r.alpha_flow, params, m.areas)
        c = solver.loads.coefficients(dcp, n_p, np.radians(a), 0.0)
        cl.append(c["CL"])
        cm.append(c["Cm"])
    return {"CL": np.array(cl), "Cm": np.array(cm)}
