"""Vortex-ring lattice: lifting surfaces, panels, strips and control surfaces.

A :class:`Surface` is a structured grid of panel corner points ``corners[i, j]``
with ``i`` running from the leading edge to the trailing edge and ``j`` along the
span.  A :class:`Mesh` assembles surfaces into flat panel arrays used by the solver:
vortex rings (bound vortex on the panel's quarter chord, ring extended a quarter panel
chord behind the panel), collocation points at three-quarter chord, unit normals,
tangents, areas, spanwise strips, trailing-edge panels and the control surfaces with
their hinge lines.

Axes are Stevens & Lewis body axes (x forward, y right, z down); lengths in any
consistent unit (ft for the F-16).  Panel normals point "up" (-z) on horizontal
surfaces for a surface whose span index runs towards +y.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import MeshError
from .body import Body
from .separation import SeparationParams

__all__ = ["Surface", "ControlSurface", "Mesh"]


@dataclass
class Surface:
    """One lifting surface: a structured grid of panel corners.

    Parameters
    ----------
    name : str
        Surface name (``"wing"``, ``"stabilator"``, ``"fin"``...).
    corners : ndarray (n_chord + 1, n_span + 1, 3)
        Panel corner points [length], ``i`` leading edge to trailing edge, ``j`` along
        the span.
    """

    name: str
    corners: np.ndarray

    @property
    def n_chord(self) -> int:
        return self.corners.shape[0] - 1

    @property
    def n_span(self) -> int:
        return self.corners.shape[1] - 1


@dataclass
class ControlSurface:
    """A movable surface: a set of panels rotating about a hinge line.

    Parameters
    ----------
    name : str
        Name used in motions (e.g. ``"flaperon_right"``).
    panels : ndarray of int
        Indices of the mesh panels that rotate.
    hinge_point : ndarray (3,)
        A point on the hinge line [length].
    hinge_axis : ndarray (3,)
        Unit vector along the hinge; a positive deflection is a right-handed rotation
        about it (for the F-16: trailing edge down, leading-edge flap down, rudder
        trailing edge left).
    limits_deg : tuple of float
        Position limits (min, max) [deg].
    rate_limit_dps : float
        Rate limit [deg/s].
    """

    name: str
    panels: np.ndarray
    hinge_point: np.ndarray
    hinge_axis: np.ndarray
    limits_deg: tuple[float, float] = (-30.0, 30.0)
    rate_limit_dps: float = 120.0


def _ring_corners(c: np.ndarray) -> np.ndarray:
    """Vortex-ring corner grid from panel corner grid (quarter-chord shift)."""
    r = np.empty_like(c)
    r[:-1] = c[:-1] + 0.25 * (c[1:] - c[:-1])
    r[-1] = c[-1] + 0.25 * (c[-1] - c[-2])
    return r


@dataclass
class Mesh:
    """An assembled vortex-lattice mesh.

    Parameters
    ----------
    surfaces : list of Surface
        The lifting surfaces.
    ref_area : float
        Reference area S [length^2].
    ref_span : float
        Reference span b [length].
    ref_chord : float
        Reference (mean aerodynamic) chord c [length].
    ref_point : ndarray (3,)
        Moment reference point and centre of rotation of the body [length].
    control_surfaces : dict of str to ControlSurface, optional
        Movable surfaces by name.
    mixer : dict, optional
        Pilot-level controls (``elevator_deg``...) to surface deflections: for each
        control a dict ``{surface_name: gain}``.
    name : str
        Configuration name.
    description : str
        Free text (geometry sources, options).
    separation_params : SeparationParams, optional
        The configuration's own calibration of the strip separation model, which
        ``UVLM(mesh, separation=True)`` uses (None: the generic ``SeparationParams()``).
        The separation model's constants depend on the configuration, so the mesh that
        defines the configuration carries them.
    body : Body, optional
        A slender fuselage whose loads the solver adds to the lattice's
        (:mod:`fightersim.uvlm.body`) and whose zero-lift drag build-up
        (:mod:`fightersim.uvlm.drag_buildup`) it adds as profile drag; None: thin surfaces only.
    """

    surfaces: list[Surface]
    ref_area: float
    ref_span: float
    ref_chord: float
    ref_point: np.ndarray = field(default_factory=lambda: np.zeros(3))
    control_surfaces: dict[str, ControlSurface] = field(default_factory=dict)
    mixer: dict[str, dict[str, float]] = field(default_factory=dict)
    name: str = "mesh"
    description: str = ""
    separation_params: SeparationParams | None = None
    body: Body | None = None

    def __post_init__(self) -> None:
        if self.body is not None and not isinstance(self.body, Body):
            raise MeshError(f"mesh body={self.body!r} is invalid; a fightersim.uvlm.body.Body or None is accepted")
        if self.separation_params is not None and not isinstance(self.separation_params, SeparationParams):
            raise MeshError(f"mesh separation_params={self.separation_params!r} is invalid; a SeparationParams "
                            f"or None is accepted")
        self.ref_point = np.asarray(self.ref_point, dtype=float).reshape(3)
        for key in ("ref_area", "ref_span", "ref_chord"):
            v = float(getattr(self, key))
            if not np.isfinite(v) or v <= 0.0:
                raise MeshError(f"mesh {key}={v!r} is invalid; a positive finite number is accepted")
            setattr(self, key, v)
        if not self.surfaces:
            raise MeshError("mesh has no surfaces; at least one Surface is required")
        for s in self.surfaces:
            _check_surface(s)
        self._assemble()
        for cs in self.control_surfaces.values():
            self._check_control(cs)

    # ------------------------------------------------------------------ assembly
    def _assemble(self) -> None:
        with np.errstate(invalid="ignore", divide="ignore"):
            self._assemble_unchecked()
        _check_lattice(self)

    def _assemble_unchecked(self) -> None:
        rings, panels, coll, nrm, ti, tj, dc, db, area = [], [], [], [], [], [], [], [], []
        prev_i, prev_j, next_j, strip, surf_id = [], [], [], [], []
        te_panel, te_pts, pt_off, strip_off, n_span = [], [], [], [], []
        off = 0
        s_off = 0
        p_off = 0
        for k, s in enumerate(self.surfaces):
            c = s.corners
            r = _ring_corners(c)
            nc, ns = s.n_chord, s.n_span
            for i in range(nc):
                for j in range(ns):
                    A, B, C, D = r[i, j], r[i, j + 1], r[i + 1, j + 1], r[i + 1, j]
                    rings.append((A, B, C, D))
                    pa, pb, pc, pd = c[i, j], c[i, j + 1], c[i + 1, j + 1], c[i + 1, j]
                    panels.append((pa, pb, pc, pd))
                    n = np.cross(pc - pa, pb - pd)
                    area.append(0.5 * np.linalg.norm(n))
                    nrm.append(n / np.linalg.norm(n))
                    le = 0.5 * (pa + pb)
                    te = 0.5 * (pc + pd)
                    coll.append(le + 0.75 * (te - le))
                    t = te - le
                    dc.append(np.linalg.norm(t))
                    ti.append(t / np.linalg.norm(t))
                    sp = 0.5 * ((pb - pa) + (pc - pd))
                    db.append(np.linalg.norm(sp))
                    tj.append(sp / np.linalg.norm(sp))
                    idx = off + i * ns + j
                    prev_i.append(idx - ns if i > 0 else -1)
                    prev_j.append(idx - 1 if j > 0 else -1)
                    next_j.append(idx + 1 if j < ns - 1 else -1)
                    strip.append(s_off + j)
                    surf_id.append(k)
            te_panel.extend(off + (nc - 1) * ns + np.arange(ns))
            te_pts.append(r[nc])
            pt_off.append(p_off)
            strip_off.append(s_off)
            n_span.append(ns)
            off += nc * ns
            s_off += ns
            p_off += ns + 1
        self.rings = np.ascontiguousarray(np.array(rings, dtype=float))
        self.panel_corners = np.array(panels, dtype=float)
        self.collocation = np.array(coll, dtype=float)
        self.normals = np.array(nrm, dtype=float)
        self.tangent_chord = np.array(ti, dtype=float)
        self.tangent_span = np.array(tj, dtype=float)
        self.panel_chord = np.array(dc, dtype=float)
        self.panel_span = np.array(db, dtype=float)
        self.areas = np.array(area, dtype=float)
        self.prev_chord = np.array(prev_i, dtype=np.int64)
        self.prev_span = np.array(prev_j, dtype=np.int64)
        self.next_span = np.array(next_j, dtype=np.int64)
        self.strip = np.array(strip, dtype=np.int64)
        self.surface_index = np.array(surf_id, dtype=np.int64)
        self.te_panels = np.array(te_panel, dtype=np.int64)
        self.te_points = np.ascontiguousarray(np.concatenate(te_pts, axis=0))
        self.wake_point_offset = np.array(pt_off, dtype=np.int64)
        self.wake_strip_offset = np.array(strip_off, dtype=np.int64)
        self.wake_n_span = np.array(n_span, dtype=np.int64)
        self.n_strips = s_off
        self.strip_area = np.bincount(self.strip, weights=self.areas, minlength=s_off)
        # mean strip chord [length]: area / mean panel span of the strip
        span_w = np.bincount(self.strip, weights=self.panel_span, minlength=s_off)
        cnt = np.bincount(self.strip, minlength=s_off)
        self.strip_chord = self.strip_area / (span_w / cnt)

    def _check_control(self, cs: ControlSurface) -> None:
        p = np.asarray(cs.panels, dtype=np.int64)
        if p.size == 0 or p.min() < 0 or p.max() >= self.n_panels:
            raise MeshError(f"control surface {cs.name!r}: panel indices must be in [0, {self.n_panels}), "
                            f"got {p.size} indices in [{p.min() if p.size else None}, {p.max() if p.size else None}]")
        ax = np.asarray(cs.hinge_axis, dtype=float)
        nax = np.linalg.norm(ax)
        if not np.isfinite(nax) or nax < 1e-12:
            raise MeshError(f"control surface {cs.name!r}: hinge_axis={ax.tolist()} is not a nonzero vector")
        cs.panels = p
        cs.hinge_axis = ax / nax
        cs.hinge_point = np.asarray(cs.hinge_point, dtype=float).reshape(3)
        lo, hi = cs.limits_deg
        if not lo < hi:
            raise MeshError(f"control surface {cs.name!r}: limits_deg={cs.limits_deg} must be (min, max) with min < max")

    # ------------------------------------------------------------------ properties
    @property
    def n_panels(self) -> int:
        """Number of bound panels."""
        return self.rings.shape[0]

    @property
    def wetted_area(self) -> float:
        """Planform area of all panels [length^2]."""
        return float(self.areas.sum())

    def surface_slices(self) -> dict[str, slice]:
        """Panel index range of each surface."""
        out, off = {}, 0
        for s in self.surfaces:
            n = s.n_chord * s.n_span
            out[s.name] = slice(off, off + n)
            off += n
        return out

    def deflected_corners(self, deflections_deg: dict[str, float] | None = None) -> np.ndarray:
        """Panel corners with the control surfaces rotated about their hinges (display).

        Parameters
        ----------
        deflections_deg : dict, optional
            Surface deflections [deg] by control-surface name.

        Returns
        -------
        ndarray (n_panels, 4, 3)
        """
        pc = self.panel_corners.copy()
        for name, d in (deflections_deg or {}).items():
            cs = self.control_surfaces.get(name)
            if cs is None or d == 0.0:
                continue
            R = rotation_about(cs.hinge_axis, np.radians(d))
            pc[cs.panels] = (pc[cs.panels] - cs.hinge_point) @ R.T + cs.hinge_point
        return pc

    def __repr__(self) -> str:
        return (f"Mesh({self.name!r}, surfaces={[s.name for s in self.surfaces]}, n_panels={self.n_panels}, "
                f"S={self.ref_area:g}, b={self.ref_span:g}, c={self.ref_chord:g}, "
                f"controls={list(self.control_surfaces)})")


def rotation_about(axis: np.ndarray, angle_rad: float) -> np.ndarray:
    """Right-handed rotation matrix about a unit axis (Rodrigues).

    Parameters
    ----------
    axis : ndarray (3,)
        Unit rotation axis.
    angle_rad : float
        Rotation angle [rad].

    Returns
    -------
    ndarray (3, 3)
    """
    x, y, z = axis
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    C = 1.0 - c
    return np.array([[c + x * x * C, x * y * C - z * s, x * z * C + y * s],
                     [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
                     [z * x * C - y * s, z * y * C + x * s, c + z * z * C]])


def _check_surface(s: Surface) -> None:
    c = np.asarray(s.corners, dtype=float)
    if c.ndim != 3 or c.shape[2] != 3 or c.shape[0] < 2 or c.shape[1] < 2:
        raise MeshError(f"surface {s.name!r}: corners must have shape (n_chord+1 >= 2, n_span+1 >= 2, 3), "
                        f"got {c.shape}")
    if not np.all(np.isfinite(c)):
        bad = np.argwhere(~np.isfinite(c))[0]
        raise MeshError(f"surface {s.name!r}: corners contain non-finite value at index {tuple(bad.tolist())}; "
                        f"finite coordinates are required")
    s.corners = c


def _check_lattice(m: Mesh) -> None:
    pc = m.panel_corners
    scale = max(m.ref_chord, 1e-300)
    # bow-tie (self-intersecting) quadrilaterals: the two triangles must face the same way
    a, b, c, d = pc[:, 0], pc[:, 1], pc[:, 2], pc[:, 3]
    n1 = np.cross(b - a, d - a)
    n2 = np.cross(d - c, b - c)
    bad = np.nonzero(np.einsum("ij,ij->i", n1, n2) < 0.0)[0]
    if bad.size:
        raise MeshError(f"mesh {m.name!r}: {bad.size} self-intersecting (bow-tie or folded) panel(s), first "
                        f"panel {bad[0]} with corners {np.round(pc[bad[0]], 4).tolist()}; corners must go round "
                        f"the panel without crossing")
    bad = np.nonzero(m.areas < 1e-10 * scale * scale)[0]
    if bad.size:
        raise MeshError(f"mesh {m.name!r}: {bad.size} degenerate panel(s) with zero area, first panel {bad[0]} "
                        f"(area {m.areas[bad[0]]:.3g}); panels must have positive area")
    for name, v in (("chord", m.panel_chord), ("span", m.panel_span)):
        bad = np.nonzero(~(v > 1e-8 * scale))[0]
        if bad.size:
            raise MeshError(f"mesh {m.name!r}: panel {bad[0]} has zero {name} length ({v[bad[0]]:.3g}); "
                            f"corner rows/columns must be distinct")
    # folded lattice: neighbouring panels of a surface must not face opposite ways
    for prev in (m.prev_chord, m.prev_span):
        k = np.nonzero(prev >= 0)[0]
        dots = np.einsum("ij,ij->i", m.normals[k], m.normals[prev[k]])
        bad = k[dots < 0.0]
        if bad.size:
            raise MeshError(f"mesh {m.name!r}: self-intersecting lattice, panel {bad[0]} faces opposite to its "
                            f"neighbour {prev[bad[0]]}; the surface folds back on itself")
    # chordwise order: the collocation point must lie between the panel's LE and TE
    # (checked by panel chord > 0 above); chordwise tangents of a strip must not reverse
    k = np.nonzero(m.prev_chord >= 0)[0]
    dots = np.einsum("ij,ij->i", m.tangent_chord[k], m.tangent_chord[m.prev_chord[k]])
    bad = k[dots <= 0.0]
    if bad.size:
        raise MeshError(f"mesh {m.name!r}: chordwise corner order reverses at panel {bad[0]}; corners must run "
                        f"from leading edge to trailing edge")
    # the chord must run aft (x forward in body axes): a surface given trailing edge first
    # would shed its wake from the leading edge across itself (CL -1159 at 5 deg, unchecked)
    bad = np.nonzero(m.tangent_chord[:, 0] > -0.05)[0]
    if bad.size:
        sname = m.surfaces[int(m.surface_index[bad[0]])].name
        raise MeshError(f"mesh {m.name!r}: surface {sname!r} panel {bad[0]} runs forward or across the flow "
                        f"(chordwise direction {np.round(m.tangent_chord[bad[0]], 3).tolist()}); corner rows must "
                        f"run from the leading edge aft to the trailing edge (x forward, body axes)")
