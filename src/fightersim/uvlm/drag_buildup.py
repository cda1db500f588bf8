"""Zero-lift drag by component build-up: wetted areas, turbulent skin friction, form factors.

``CD0 = sum_k Cf_k FF_k Q_k S_wet,k / S_ref`` over the body and every lattice surface
(Raymer, *Aircraft Design: A Conceptual Approach*, ch. 12, the component build-up method):

* **wetted areas** from the geometry: the body's elliptic sections (:class:`Body`); each
  surface's exposed planform (its panels whose centroid lies outside the body) times
  ``2 (1 + 0.2 t/c)``;
* **skin friction**: fully turbulent flat plate, ``Cf = 0.455 / ((log10 Re)^2.58
  (1 + 0.144 M^2)^0.65)`` (Prandtl-Schlichting with Raymer's compressibility factor), at the
  Reynolds number of the component's length (the body's, a surface's exposed mean chord)
  and the flight's speed, density and viscosity, capped at the roughness cut-off
  ``38.21 (l / k)^1.053`` when the body gives a roughness ``k``;
* **form factors**: body ``1 + 60 / f^3 + f / 400`` (Raymer, ``f`` the fineness ratio),
  surfaces ``1 + Z t/c + 100 (t/c)^4`` with ``Z = (2 - M^2) cos L / sqrt(1 - M^2 cos^2 L)``
  (Shevell; ``L`` the quarter-chord sweep from the lattice);
* **interference factors** ``Q`` as the body gives them (default 1).

No base, inlet-spillage, leakage or protuberance drag.  The viscosity comes from
:func:`sutherland_viscosity` at the temperature the caller gives.
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from .body import Body

__all__ = ["ZeroLiftDrag", "turbulent_skin_friction", "sutherland_viscosity", "standard_temperature"]

#: sea-level standard temperature [R] and density [slug/ft^3]
T0_R = 518.67
RHO0 = 0.0023769


def sutherland_viscosity(temperature_r: float) -> float:
    """Dynamic viscosity of air by Sutherland's law [slug/(ft s)].

    Parameters
    ----------
    temperature_r : float
        Static temperature [deg R].

    Returns
    -------
    float
        3.737e-7 slug/(ft s) at 518.67 R.
    """
    t = float(temperature_r)
    return 3.737e-7 * (t / T0_R) ** 1.5 * (T0_R + 198.72) / (t + 198.72)


def standard_temperature(rho: float) -> float:
    """Temperature of the standard troposphere at a density [deg R] (floor at 389.97 R).

    Parameters
    ----------
    rho : float
        Density [slug/ft^3].

    Returns
    -------
    float
    """
    theta = (float(rho) / RHO0) ** (1.0 / 4.2559)
    return max(T0_R * theta, 389.97)


def turbulent_skin_friction(reynolds: float, mach: float = 0.0) -> float:
    """Turbulent flat-plate skin-friction coefficient (Prandtl-Schlichting, Raymer's Mach factor).

    Parameters
    ----------
    reynolds : float
        Reynolds number on the plate's length (> 1e3).
    mach : float
        Mach number.

    Returns
    -------
    float
    """
    re = float(reynolds)
    if not (np.isfinite(re) and re > 1e3):
        raise InputError(f"reynolds={reynolds!r} is out of range; a Reynolds number > 1e3 is accepted")
    return 0.455 / (np.log10(re) ** 2.58 * (1.0 + 0.144 * mach * mach) ** 0.65)


class ZeroLiftDrag:
    """The build-up's components of a lattice and its body, ready to evaluate at a flight state.

    Parameters
    ----------
    body : Body
        The body (geometry, surface thicknesses, interference factors, roughness).
    mesh : Mesh
        The physical lattice.

    Attributes
    ----------
    components : list of dict
        ``name``, ``wetted_area`` [length^2], ``length`` [length], ``thickness`` (t/c),
        ``sweep_deg`` (quarter chord), ``Q`` of every component.
    """

    def __init__(self, body: Body, mesh):
        self.body = body
        self.ref_area = float(mesh.ref_area)
        comps = [{"name": "body", "wetted_area": body.wetted_area, "length": body.length, "thickness": None,
                  "sweep_deg": 0.0, "Q": float(body.interference.get("body", 1.0))}]
        hidden = body.contains(mesh.collocation)
        for k, (name, sl) in enumerate(mesh.surface_slices().items()):
            idx = np.arange(sl.start, sl.stop)
            idx = idx[~hidden[idx]]
            if idx.size == 0:
                continue
            tc = float(body.surface_thickness.get(name, 0.0))
            area = float(mesh.areas[idx].sum())
            strips = np.unique(mesh.strip[idx])
            chord = float(np.sum(mesh.strip_chord[strips] * mesh.strip_area[strips]) / mesh.strip_area[strips].sum())
            comps.append({"name": name, "wetted_area": 2.0 * area * (1.0 + 0.2 * tc), "length": chord,
                          "thickness": tc, "sweep_deg": _quarter_chord_sweep(mesh, idx),
                          "Q": float(body.interference.get(name, 1.0))})
        self.components = comps

    def _form_factor(self, comp: dict, mach: float) -> float:
        if comp["thickness"] is None:
            f = self.body.fineness
            return 1.0 + 60.0 / f ** 3 + f / 400.0
        tc = comp["thickness"]
        cl = np.cos(np.radians(comp["sweep_deg"]))
        z = (2.0 - mach * mach) * cl / np.sqrt(1.0 - (mach * cl) ** 2)
        return 1.0 + z * tc + 100.0 * tc ** 4

    def breakdown(self, speed: float, rho: float, viscosity: float, mach: float = 0.0) -> dict[str, float]:
        """Zero-lift drag coefficient of every component (on the mesh's reference area).

        Parameters
        ----------
        speed : float
            Flight speed [length/s].
        rho : float
            Density [mass/length^3].
        viscosity : float
            Dynamic viscosity [mass/(length s)].
        mach : float
            Mach number.

        Returns
        -------
        dict of str to float
        """
        out = {}
        k = self.body.roughness
        for c in self.components:
            re = rho * abs(speed) * c["length"] / viscosity
            if k > 0.0:
                re = min(re, 38.21 * (c["length"] / k) ** 1.053)
            cf = turbulent_skin_friction(max(re, 1e3 + 1.0), mach)
            out[c["name"]] = cf * self._form_factor(c, mach) * c["Q"] * c["wetted_area"] / self.ref_area
        return out

    def coefficient(self, speed: float, rho: float, viscosity: float, mach: float = 0.0) -> float:
        """Total zero-lift drag coefficient (see :meth:`breakdown`).

        Parameters
        ----------
        speed : float
            Flight speed [length/s].
        rho : float
            Density [mass/length^3].
        viscosity : float
            Dynamic viscosity [mass/(length s)].
        mach : float
            Mach number.

        Returns
        -------
        float
        """
        return float(sum(self.breakdown(speed, rho, viscosity, mach).values()))


def _quarter_chord_sweep(mesh, idx: np.ndarray) -> float:
    """Area-weighted sweep of the quarter-chord line of the strips holding panels ``idx`` [deg]."""
    strips = np.unique(mesh.strip[idx])
    pts, areas = [], []
    for s in strips:
        p = np.nonzero(mesh.strip == s)[0]
        le = 0.5 * (mesh.panel_corners[p[0], 0] + mesh.panel_corners[p[0], 1])
        te = 0.5 * (mesh.panel_corners[p[-1], 2] + mesh.panel_corners[p[-1], 3])
        pts.append(le + 0.25 * (te - le))
        areas.append(mesh.strip_area[s])
    pts = np.array(pts)
    if len(pts) < 2:
        return 0.0
    d = np.diff(pts, axis=0)
    span = np.hypot(d[:, 1], d[:, 2])
    ang = np.degrees(np.arctan2(np.abs(d[:, 0]), np.maximum(span, 1e-12)))
    w = 0.5 * (np.array(areas[1:]) + np.array(areas[:-1]))
    ok = span > 1e-9
    return float(np.sum(ang[ok] * w[ok]) / np.sum(w[ok])) if ok.any() else 0.0
