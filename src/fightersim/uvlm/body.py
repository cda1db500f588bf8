"""A slender fuselage beside the lattice: potential, inlet and viscous-crossflow loads.

The body is a line of stations along the x axis of the lattice's body axes (in the plane
of symmetry), each with a half-width, a height and the height of its axis; it knows no
aircraft.  Its loads are added to the lattice's in :class:`~fightersim.uvlm.solver.UVLM`
(steady and unsteady) when the mesh carries one (``Mesh(..., body=Body(...))``).

Method
------
* **Slender-body potential loads** (Munk; Multhopp's treatment of the local flow).  Per unit
  length the normal force is ``f = rho (d/dt + U d/ds) (m c)`` with ``s`` the distance aft of
  the nose, ``U`` the axial speed of the air relative to the body, ``c = (c_y, c_z)`` the
  crossflow of the air relative to the station (body axes) and ``m = diag(pi (h/2)^2,
  pi w^2)`` the apparent-mass areas of the section for lateral and vertical crossflow
  (those of an ellipse of half-width ``w`` and half-height ``h/2``).  The crossflow holds
  the free stream (``alpha``, ``beta``), the rotation (``q``, ``r`` times the arm) and the
  velocity the lattice and its wake induce at the station (Multhopp's up- and downwash);
  ``d/dt`` (alpha-dot, plunge, pitch acceleration) is a backward difference over the step.
  A closed body in a uniform stream has zero net force and the Munk moment
  ``2 q Vol alpha`` (``Vol`` the volume of ``pi w^2``).
* **Induced velocity at the stations** is that of the bound rings and the wake with every
  segment's kernel regularized by the station's half-width
  (:func:`~fightersim.uvlm.influence.point_core_induced_velocity`): the mean crossflow over
  the section rather than the field on its axis, which is singular where the axis passes
  a lattice edge.
* **Carry-over rule** (slender wing-body theory with the gross-wing approximation).  A
  horizontal lattice plate of half-span ``s`` continuous from the centreline
  (:func:`lattice_half_span`) carries the vertical apparent mass ``pi s^2`` of the section,
  so the body adds only ``pi (w^2 - s^2)`` where ``s < w`` and nothing where the lattice
  spans the body (:func:`covered_stations`: the lattice's carry-through planform carries
  the body's share of the lift there).  The fall of ``m c`` to zero where the lattice
  widens past the body puts the forebody's lift back onto the lattice (the lift of a
  slender combination is that of its largest section, so the nose's lift is a
  redistribution and its net effect a couple); where the lattice ends the afterbody starts
  from the local (downwash-reduced) crossflow.  A body base (nonzero last section) keeps
  its load.  Lateral apparent mass and crossflow are the body's all along (a horizontal
  plate carries none).
* **Inlet**: the captured stream tube (capture area times a mass-flow ratio) is turned to
  the duct axis; its crossflow momentum ``rho A U c`` is a force at the capture plane,
  applied whether or not the lattice covers that station (it is internal flow).
* **Viscous crossflow** (Allen & Perkins, NACA TR 1048): ``eta Cdc (1/2) rho |c| c`` times
  the section's breadth across the crossflow (``2 w`` vertically, ``h`` laterally) per unit
  length, on the uncovered stations; ``eta`` from the body's fineness ratio.

Loads are coefficients on the mesh's reference area (forces) and area times length
(moments, about the mesh's reference point); the per-segment normal force (``-z``, per unit
dynamic pressure and reference area) is what snapshots store.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._numba import njit
from ..errors import MeshError

__all__ = ["Body", "BodyLoads", "covered_stations", "lattice_half_span", "allen_perkins_eta", "ALLEN_PERKINS_ETA"]

#: Allen & Perkins' ratio of a finite cylinder's crossflow drag to the infinite one's against
#: the fineness ratio (NACA TR 1048, its figure as read for this model; +-0.02)
ALLEN_PERKINS_ETA = ((1.0, 0.53), (2.0, 0.57), (4.0, 0.60), (6.0, 0.63), (8.0, 0.66), (10.0, 0.68),
                     (15.0, 0.71), (20.0, 0.74), (30.0, 0.78), (40.0, 0.82), (1e6, 1.0))


def allen_perkins_eta(fineness: float) -> float:
    """Crossflow-drag ratio ``eta`` of a body of revolution of the given fineness ratio.

    Parameters
    ----------
    fineness : float
        Length over (equivalent) maximum diameter.

    Returns
    -------
    float
        Linear interpolation in :data:`ALLEN_PERKINS_ETA`.
    """
    f, e = np.array(ALLEN_PERKINS_ETA).T
    return float(np.interp(fineness, f, e))


def _array(name: str, v, n: int | None = None) -> np.ndarray:
    a = np.asarray(v, dtype=float).ravel()
    if n is not None and a.size != n:
        raise MeshError(f"body {name} has {a.size} values; one per station ({n}) is accepted")
    bad = np.nonzero(~np.isfinite(a))[0]
    if bad.size:
        raise MeshError(f"body {name}[{bad[0]}] = {a[bad[0]]!r} is not finite; finite numbers are accepted")
    return a


@dataclass
class Body:
    """A slender body on the x axis of a lattice's body axes (plane of symmetry).

    Parameters
    ----------
    x : array-like (n,)
        Station positions in body axes [length], x forward: strictly decreasing (nose first).
    half_width : array-like (n,)
        Half-width of each section [length], >= 0.
    height : array-like (n,)
        Height of each section [length], >= 0.
    z : array-like (n,), optional
        Height of the axis (the section's centre) in body axes [length], z down; default 0.
    name : str
        Label (snapshot attributes).
    inlet : tuple of float, optional
        ``(x, z, capture_area)`` of an inlet's capture plane [length, length, length^2].
    inlet_mass_flow_ratio : float
        Captured stream-tube area over the capture area (1: full capture).
    cdc : float
        Crossflow drag coefficient of a circular cylinder (subcritical, 1.2).
    eta : float, optional
        Allen-Perkins ratio; default from the fineness ratio (:func:`allen_perkins_eta`).
    surface_thickness : dict of str to float
        Thickness ratio of each lattice surface by name (zero-lift drag build-up,
        :mod:`fightersim.uvlm.drag_buildup`); surfaces not named count as t/c = 0.
    interference : dict of str to float
        Interference factor ``Q`` of each component of the build-up (``"body"`` and the
        surface names); default 1.
    roughness : float
        Equivalent sand roughness of the skin [length] (0: smooth), the build-up's cut-off
        Reynolds number.

    Raises
    ------
    MeshError
        Fewer than 3 stations, arrays of different lengths, non-finite values, x not
        strictly decreasing, negative widths or heights, or bad inlet / coefficients.
    """

    x: np.ndarray
    half_width: np.ndarray
    height: np.ndarray
    z: np.ndarray | None = None
    name: str = "body"
    inlet: tuple | None = None
    inlet_mass_flow_ratio: float = 1.0
    cdc: float = 1.2
    eta: float | None = None
    surface_thickness: dict = field(default_factory=dict)
    interference: dict = field(default_factory=dict)
    roughness: float = 0.0

    def __post_init__(self) -> None:
        self.x = _array("x", self.x)
        n = self.x.size
        if n < 3:
            raise MeshError(f"body has {n} stations; at least 3 are accepted")
        self.half_width = _array("half_width", self.half_width, n)
        self.height = _array("height", self.height, n)
        self.z = np.zeros(n) if self.z is None else _array("z", self.z, n)
        d = np.diff(self.x)
        if np.any(d >= 0.0):
            k = int(np.nonzero(d >= 0.0)[0][0])
            raise MeshError(f"body x must decrease strictly from the nose (body axes, x forward): x[{k}] = "
                            f"{self.x[k]:g}, x[{k + 1}] = {self.x[k + 1]:g}")
        for name in ("half_width", "height"):
            v = getattr(self, name)
            if np.any(v < 0.0):
                k = int(np.nonzero(v < 0.0)[0][0])
                raise MeshError(f"body {name}[{k}] = {v[k]:g} is negative; widths and heights >= 0 are accepted")
        if self.inlet is not None:
            inl = _array("inlet", self.inlet)
            if inl.size != 3 or inl[2] <= 0.0:
                raise MeshError(f"body inlet={self.inlet!r} is invalid; (x, z, capture_area > 0) is accepted")
            self.inlet = tuple(float(v) for v in inl)
        for name in ("inlet_mass_flow_ratio", "cdc", "roughness"):
            v = float(getattr(self, name))
            if not (np.isfinite(v) and v >= 0.0):
                raise MeshError(f"body {name}={v!r} is invalid; a finite number >= 0 is accepted")
            setattr(self, name, v)
        if self.eta is None:
            self.eta = allen_perkins_eta(self.fineness)
        elif not (np.isfinite(self.eta) and 0.0 <= self.eta <= 1.0):
            raise MeshError(f"body eta={self.eta!r} is invalid; a ratio in [0, 1] or None is accepted")
        for name in ("surface_thickness", "interference"):
            for k, v in dict(getattr(self, name)).items():
                if not (np.isfinite(v) and v >= 0.0):
                    raise MeshError(f"body {name}[{k!r}] = {v!r} is invalid; a finite number >= 0 is accepted")

    # ------------------------------------------------------------------ geometry
    @property
    def n_stations(self) -> int:
        """Number of stations."""
        return self.x.size

    @property
    def s(self) -> np.ndarray:
        """Distance of each station aft of the first [length]."""
        return self.x[0] - self.x

    @property
    def length(self) -> float:
        """Length from the first to the last station [length]."""
        return float(self.x[0] - self.x[-1])

    @property
    def area_vertical(self) -> np.ndarray:
        """Apparent-mass area for vertical crossflow, ``pi w^2`` [length^2]."""
        return np.pi * self.half_width ** 2

    @property
    def area_lateral(self) -> np.ndarray:
        """Apparent-mass area for lateral crossflow, ``pi (h/2)^2`` [length^2]."""
        return np.pi * (0.5 * self.height) ** 2

    @property
    def section_area(self) -> np.ndarray:
        """Area of the elliptic section, ``pi w h / 2`` [length^2]."""
        return np.pi * self.half_width * 0.5 * self.height

    @property
    def perimeter(self) -> np.ndarray:
        """Perimeter of the elliptic section (Ramanujan's second formula) [length]."""
        a, b = self.half_width, 0.5 * self.height
        with np.errstate(invalid="ignore", divide="ignore"):
            hh = np.where(a + b > 0, ((a - b) / (a + b)) ** 2, 0.0)
        return np.pi * (a + b) * (1.0 + 3.0 * hh / (10.0 + np.sqrt(4.0 - 3.0 * hh)))

    @property
    def munk_volume(self) -> float:
        """Volume of the vertical apparent-mass area, ``int pi w^2 ds`` [length^3]."""
        return float(np.trapezoid(self.area_vertical, self.s))

    @property
    def volume(self) -> float:
        """Volume of the elliptic sections [length^3]."""
        return float(np.trapezoid(self.section_area, self.s))

    @property
    def wetted_area(self) -> float:
        """Surface area of the elliptic sections' envelope (sides only, no base) [length^2]."""
        return float(np.trapezoid(self.perimeter, self.s))

    @property
    def max_diameter(self) -> float:
        """Diameter of the circle of the largest section's area [length]."""
        return float(np.sqrt(4.0 * self.section_area.max() / np.pi))

    @property
    def fineness(self) -> float:
        """Length over :attr:`max_diameter`."""
        d = self.max_diameter
        return self.length / d if d > 0 else float("inf")

    def half_width_at(self, x: np.ndarray) -> np.ndarray:
        """Half-width at body-axis positions ``x`` (0 outside the body) [length].

        Parameters
        ----------
        x : array-like
            Positions [length].
        """
        return np.interp(x, self.x[::-1], self.half_width[::-1], left=0.0, right=0.0)

    def contains(self, points: np.ndarray) -> np.ndarray:
        """Whether points (n, 3) lie inside the body's elliptic sections.

        Parameters
        ----------
        points : ndarray (n, 3)
            Body-axis points [length].

        Returns
        -------
        ndarray of bool (n,)
        """
        p = np.atleast_2d(points)
        xr = self.x[::-1]
        w = np.interp(p[:, 0], xr, self.half_width[::-1], left=0.0, right=0.0)
        h = 0.5 * np.interp(p[:, 0], xr, self.height[::-1], left=0.0, right=0.0)
        zc = np.interp(p[:, 0], xr, self.z[::-1])
        with np.errstate(invalid="ignore", divide="ignore"):
            r = (p[:, 1] / w) ** 2 + ((p[:, 2] - zc) / h) ** 2
        return (w > 0) & (h > 0) & (r < 1.0)


def _inside_quads(pc: np.ndarray, px: float, py: np.ndarray) -> np.ndarray:
    """Whether points (px, py[i]) lie in any of the planform quads ``pc`` (n, 4, 2)."""
    a = pc[None, :, :, :]
    b = np.roll(pc, -1, axis=1)[None]
    y = py[:, None, None]
    cond = (a[..., 1] > y) != (b[..., 1] > y)
    with np.errstate(invalid="ignore", divide="ignore"):
        xc = a[..., 0] + (y - a[..., 1]) * (b[..., 0] - a[..., 0]) / (b[..., 1] - a[..., 1])
    hits = np.sum(cond & (xc > px), axis=2)  # ray along +x: odd crossings inside
    return np.any(hits % 2 == 1, axis=1)


def lattice_half_span(body: Body, panel_corners: np.ndarray, normals: np.ndarray, ref_length: float,
                      n_samples: int = 64) -> np.ndarray:
    """Half-span of the lattice's planform continuous from the centreline at every station.

    The largest ``s <= w`` (the station's half-width) such that the line from ``(x, 0)`` to
    ``(x, s)`` lies in horizontal panels (``|n_z| > 0.5``), sampled at ``n_samples`` points
    (and at ``-y``, the larger side counting); 0 where the centreline is not covered.

    Parameters
    ----------
    body : Body
        The body.
    panel_corners : ndarray (n_panels, 4, 3)
        Panel corners (body axes).
    normals : ndarray (n_panels, 3)
        Unit panel normals.
    ref_length : float
        Length scale of the tolerance (a station on a panel edge counts as covered).
    n_samples : int
        Samples across the half-width.

    Returns
    -------
    ndarray (n_stations,)
    """
    pc = panel_corners[np.abs(normals[:, 2]) > 0.5][:, :, :2]
    eps = 1e-7 * ref_length
    out = np.zeros(body.n_stations)
    for k, (xk, wk) in enumerate(zip(body.x, body.half_width)):
        # stations on a lattice's spanwise edge (a ring row at x = const) count as covered
        if wk <= 0.0:
            continue
        ys = eps + (wk - eps) * np.arange(n_samples + 1) / n_samples
        best = 0.0
        for sign in (1.0, -1.0):
            inside = _inside_quads(pc, xk, sign * ys)
            if not inside[0]:
                continue
            gap = np.nonzero(~inside)[0]
            best = max(best, wk if gap.size == 0 else float(ys[gap[0] - 1]))
        out[k] = best
    return out


def covered_stations(body: Body, panel_corners: np.ndarray, normals: np.ndarray, ref_length: float) -> np.ndarray:
    """Stations where the lattice spans the body's whole width (:func:`lattice_half_span`).

    Parameters
    ----------
    body : Body
        The body.
    panel_corners : ndarray (n_panels, 4, 3)
        Panel corners (body axes).
    normals : ndarray (n_panels, 3)
        Unit panel normals.
    ref_length : float
        Length scale of the tolerance.

    Returns
    -------
    ndarray of bool (n_stations,)
    """
    s = lattice_half_span(body, panel_corners, normals, ref_length)
    return (body.half_width > 0) & (s >= body.half_width * (1.0 - 1e-9))


@njit(cache=True)
def _station_loads(c, U, V, dgdt, weight, weight_y, ay, az, width, height, ds, xm, zm, eta_cdc, inlet_c, inlet_a,
                   inlet_x, inlet_z, ref, f_seg, out):
    """Forces and moments of the body (per dynamic pressure) from the stations' crossflow.

    ``c`` (n, 2) crossflow (y, z); ``dgdt`` (n, 2) time derivative of ``weight * area * c``;
    ``f_seg`` (n-1, 2) receives each segment's force per q, ``out`` (6,) the total force and
    moment per q (body axes, about ``ref``).
    """
    n = c.shape[0]
    k2 = 2.0 / (V * V)
    for i in range(6):
        out[i] = 0.0
    for j in range(n - 1):
        g0y = weight_y[j] * ay[j] * c[j, 0]
        g0z = weight[j] * az[j] * c[j, 1]
        g1y = weight_y[j + 1] * ay[j + 1] * c[j + 1, 0]
        g1z = weight[j + 1] * az[j + 1] * c[j + 1, 1]
        fy = U * (g1y - g0y) + ds[j] * 0.5 * (dgdt[j, 0] + dgdt[j + 1, 0])
        fz = U * (g1z - g0z) + ds[j] * 0.5 * (dgdt[j, 1] + dgdt[j + 1, 1])
        # viscous crossflow, mean of the two ends' breadth x |c| c
        vy = 0.0
        vz = 0.0
        for e in (j, j + 1):
            cm = np.sqrt(c[e, 0] * c[e, 0] + c[e, 1] * c[e, 1])
            vy += weight_y[e] * height[e] * cm * c[e, 0]
            vz += weight[e] * 2.0 * width[e] * cm * c[e, 1]
        fy += 0.25 * eta_cdc * ds[j] * vy
        fz += 0.25 * eta_cdc * ds[j] * vz
        fy *= k2
        fz *= k2
        f_seg[j, 0] = fy
        f_seg[j, 1] = fz
        rx = xm[j] - ref[0]
        ry = -ref[1]
        rz = zm[j] - ref[2]
        out[1] += fy
        out[2] += fz
        out[3] += ry * fz - rz * fy
        out[4] += -rx * fz
        out[5] += rx * fy
    if inlet_a > 0.0:
        fy = k2 * inlet_a * U * inlet_c[0]
        fz = k2 * inlet_a * U * inlet_c[1]
        rx = inlet_x - ref[0]
        ry = -ref[1]
        rz = inlet_z - ref[2]
        out[1] += fy
        out[2] += fz
        out[3] += ry * fz - rz * fy
        out[4] += -rx * fz
        out[5] += rx * fy


class BodyLoads:
    """The body's loads in a solver: station points, carry-over weights, time-derivative state.

    Parameters
    ----------
    body : Body
        The body.
    mesh : Mesh
        The physical lattice (panels for the carry-over rule, reference point, quantities).
    beta : float
        Prandtl-Glauert factor: the induced velocity is evaluated at the stations' images in
        the lattice's stretched frame (the slender-body loads themselves do not depend on
        Mach number).
    """

    def __init__(self, body: Body, mesh, beta: float = 1.0):
        self.body = body
        self.ref_point = np.asarray(mesh.ref_point, dtype=float).copy()
        self.ref_area = float(mesh.ref_area)
        self.lattice_half_span = lattice_half_span(body, mesh.panel_corners, mesh.normals, mesh.ref_chord)
        w = body.half_width
        with np.errstate(invalid="ignore", divide="ignore"):
            # the lattice's plate of half-span s carries pi s^2 of the section's pi w^2
            self.weight = np.where(w > 0, 1.0 - np.minimum(self.lattice_half_span / np.where(w > 0, w, 1.0), 1.0) ** 2,
                                   1.0)
        self.covered = self.weight <= 0.0
        # a horizontal plate carries no lateral apparent mass: the side loads are the body's all along
        self.weight_y = np.ones(body.n_stations)
        n = body.n_stations
        self.points = np.stack([body.x, np.zeros(n), body.z], axis=1)
        x0 = self.ref_point[0]
        self._beta = float(beta)
        self.core = np.maximum(body.half_width, 1e-3 * mesh.ref_chord)
        pts = self.points.copy()
        if self.inlet_area > 0.0:
            xi, zi, _ = body.inlet
            pts = np.vstack([pts, [[xi, 0.0, zi]]])
            self.core = np.append(self.core, np.sqrt(self.inlet_area / np.pi))
        self.n_points = pts.shape[0]
        px = x0 + (pts[:, 0] - x0) / self._beta
        self.px, self.py, self.pz = (np.ascontiguousarray(v) for v in (px, pts[:, 1], pts[:, 2]))
        self.r_points = pts - self.ref_point
        self.ds = np.ascontiguousarray(np.diff(body.s))
        self.x_mid = np.ascontiguousarray(0.5 * (body.x[1:] + body.x[:-1]))
        self.z_mid = np.ascontiguousarray(0.5 * (body.z[1:] + body.z[:-1]))
        self.ay = np.ascontiguousarray(body.area_lateral)
        self.az = np.ascontiguousarray(body.area_vertical)
        self.segment_force = np.zeros((n - 1, 2))
        self._out = np.zeros(6)
        self.reset()

    @property
    def inlet_area(self) -> float:
        """Captured stream-tube area (capture area times the mass-flow ratio) [length^2]."""
        b = self.body
        return 0.0 if b.inlet is None else b.inlet[2] * b.inlet_mass_flow_ratio

    def reset(self) -> None:
        """Forget the previous step (the next one starts with zero time derivative)."""
        self.g_prev = None

    def state(self):
        """The time-derivative memory (for :meth:`restore`)."""
        return None if self.g_prev is None else self.g_prev.copy()

    def restore(self, state) -> None:
        """Restore :meth:`state`.

        Parameters
        ----------
        state : ndarray or None
            From :meth:`state`.
        """
        self.g_prev = None if state is None else np.array(state)

    def crossflow(self, vb: np.ndarray, omega: np.ndarray, v_ind: np.ndarray) -> np.ndarray:
        """Crossflow (y, z) of the air relative to every station (and the inlet) [length/time].

        Parameters
        ----------
        vb : ndarray (3,)
            Body velocity (body axes).
        omega : ndarray (3,)
            Body rates [rad/s].
        v_ind : ndarray (n_points, 3)
            Velocity induced by the lattice and wake at the points.

        Returns
        -------
        ndarray (n_points, 2)
        """
        r = self.r_points
        # y and z of -(vb + omega x r) + v_ind (written out: np.cross costs more than the rest)
        out = np.empty((r.shape[0], 2))
        out[:, 0] = -(vb[1] + omega[2] * r[:, 0] - omega[0] * r[:, 2]) + v_ind[:, 1]
        out[:, 1] = -(vb[2] + omega[0] * r[:, 1] - omega[1] * r[:, 0]) + v_ind[:, 2]
        return out

    def loads(self, c: np.ndarray, speed: float, axial: float, dt: float | None) -> tuple[np.ndarray, np.ndarray]:
        """Force and moment coefficients of the body for a crossflow.

        Parameters
        ----------
        c : ndarray (n_points, 2)
            Crossflow from :meth:`crossflow`.
        speed : float
            Flight speed (the dynamic pressure's) [length/time].
        axial : float
            Axial speed of the air relative to the body [length/time].
        dt : float or None
            Step since the previous call (None: steady, no time derivative and no memory).

        Returns
        -------
        force : ndarray (3,)
            Force / (q S) in body axes.
        moment : ndarray (3,)
            Moment / (q S) about the reference point [length].
        """
        b = self.body
        n = b.n_stations
        cs = c[:n]
        g = np.stack([self.weight_y * self.ay * cs[:, 0], self.weight * self.az * cs[:, 1]], axis=1)
        if dt is None or self.g_prev is None:
            dgdt = np.zeros_like(g)
        else:
            dgdt = (g - self.g_prev) / dt
        if dt is not None:
            self.g_prev = g
        ic = c[n] if self.inlet_area > 0.0 else np.zeros(2)
        xi, zi = (b.inlet[0], b.inlet[1]) if b.inlet is not None else (0.0, 0.0)
        _station_loads(cs, float(axial), float(speed), np.ascontiguousarray(dgdt), self.weight, self.weight_y, self.ay, self.az,
                       b.half_width, b.height, self.ds, self.x_mid, self.z_mid, b.eta * b.cdc,
                       np.ascontiguousarray(ic), self.inlet_area, xi, zi, self.ref_point, self.segment_force,
                       self._out)
        return self._out[:3] / self.ref_area, self._out[3:] / self.ref_area

    @property
    def normal_force(self) -> np.ndarray:
        """Normal force (``-z``) of every segment of the last call / (q S) (n_stations - 1,)."""
        return -self.segment_force[:, 1] / self.ref_area
