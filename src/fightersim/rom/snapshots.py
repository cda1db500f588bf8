"""Surface snapshots for training and evaluation: the parent's results and files, external CFD.

A :class:`Snapshots` holds what a reduced-order model needs from a high-fidelity run: the
time grid, the pressure of every panel at every step, the operational variables, the
integrated coefficients and the surface (panel areas, normals, moment arms, reference
quantities).  It is read from

* a parent :class:`fightersim.uvlm.Result` (:meth:`Snapshots.from_result`);
* a parent snapshot file (the layout of :mod:`fightersim.uvlm.snapshots`);
* an external CFD file (:data:`CFD_FORMAT`), laid out as::

      /mesh/points   (n_points, 3)   surface vertices, body axes [length]
      /mesh/cells    (panels, k) int vertex indices of each surface cell (k = 3 or 4)
      /mesh attrs    ref_area, ref_span, ref_chord, ref_point (3,)   (defaults 1, 1, 1, 0)
      /t             (steps,)        time [s]
      /pressure      (steps, panels) cell-centred pressure coefficient (cp, or delta cp of a thin surface)
      /coefficients/<name> (steps,)  optional CL CD CY Cl Cm Cn ...
      attrs          format = "fightersim-rom-cfd"

  with the operational variables in a CSV motion file (columns ``t`` and the variables,
  as :meth:`fightersim.uvlm.Motion.from_file` reads them), interpolated onto ``/t``.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError

__all__ = ["Snapshots", "read", "mesh_fingerprint", "CFD_FORMAT", "write_cfd"]

#: ``format`` attribute of an external CFD snapshot file
CFD_FORMAT = "fightersim-rom-cfd"


def mesh_fingerprint(corners: np.ndarray) -> str:
    """A short hash of the surface geometry (panel corners rounded to 1e-9 length units).

    Parameters
    ----------
    corners : ndarray (panels, k, 3)
        Panel corner points.

    Returns
    -------
    str
        16 hex digits; equal for the same mesh, different for any other.
    """
    c = np.ascontiguousarray(np.round(np.asarray(corners, dtype=float), 9))
    h = hashlib.sha1(str(c.shape).encode())
    h.update(c.tobytes())
    return h.hexdigest()[:16]


@dataclass
class Snapshots:
    """Pressure snapshots of one run with its motion and its surface.

    Attributes
    ----------
    t : ndarray (steps,)
        Time [s], uniform.
    pressure : ndarray (steps, panels)
        Pressure(-jump) coefficient of every panel.
    motion : dict of str to ndarray (steps,)
        Operational variables (``speed``, ``alpha_deg``, ...).
    coefficients : dict of str to ndarray (steps,)
        Integrated coefficients when the source has them.
    areas : ndarray (panels,)
        Panel areas [length^2] (the POD inner product).
    normals : ndarray (panels, 3)
        Unit normals the pressure acts along (undeflected).
    arms : ndarray (panels, 3)
        Moment arms of the panel forces about the reference point [length].
    corners : ndarray (panels, k, 3)
        Panel corners (for ParaView and the fingerprint).
    ref : dict
        ``area``, ``span``, ``chord``.
    source : str
        Where the snapshots came from.
    """

    t: np.ndarray
    pressure: np.ndarray
    motion: dict
    coefficients: dict
    areas: np.ndarray
    normals: np.ndarray
    arms: np.ndarray
    corners: np.ndarray
    ref: dict
    source: str = ""
    settings: dict = field(default_factory=dict)

    def __post_init__(self):
        self.t = np.asarray(self.t, dtype=float)
        self.pressure = np.asarray(self.pressure, dtype=float)
        n = self.t.size
        if self.pressure.ndim != 2 or self.pressure.shape[0] != n:
            raise InputError(f"{self.source}: pressure has shape {self.pressure.shape}; (steps={n}, panels) "
                             "is accepted")
        if self.pressure.shape[1] != self.areas.size:
            raise InputError(f"{self.source}: pressure has {self.pressure.shape[1]} panels but the mesh "
                             f"{self.areas.size}; one value per panel is accepted")
        if not np.all(np.isfinite(self.pressure)):
            k = int(np.argmax(~np.isfinite(self.pressure).all(axis=1)))
            raise InputError(f"{self.source}: pressure is not finite at step {k} (t={self.t[k]:g} s); finite "
                             "snapshots are accepted")
        if n >= 3:
            d = np.diff(self.t)
            if np.any(d <= 0) or np.ptp(d) > 1e-6 * d.mean():
                raise InputError(f"{self.source}: t is not uniform (steps {d.min():g}..{d.max():g} s); snapshots "
                                 "at a constant step are accepted")

    @property
    def n_steps(self) -> int:
        return int(self.t.size)

    @property
    def n_panels(self) -> int:
        return int(self.areas.size)

    @property
    def dt(self) -> float:
        """The snapshot step [s]."""
        return float(self.t[1] - self.t[0]) if self.t.size > 1 else 0.0

    @property
    def fingerprint(self) -> str:
        """:func:`mesh_fingerprint` of the surface."""
        return mesh_fingerprint(self.corners)

    def slice(self, start: int, stop: int | None = None) -> "Snapshots":
        """The steps ``start:stop`` (a held-out part, less training data).

        Parameters
        ----------
        start, stop : int
            Step indices as in Python slicing.

        Returns
        -------
        Snapshots
        """
        s = slice(start, stop)
        return Snapshots(self.t[s], self.pressure[s], {k: v[s] for k, v in self.motion.items()},
                         {k: v[s] for k, v in self.coefficients.items()}, self.areas, self.normals, self.arms,
                         self.corners, self.ref, self.source, self.settings)

    # ------------------------------------------------------------- constructors
    @classmethod
    def from_result(cls, res) -> "Snapshots":
        """Snapshots of a parent :class:`fightersim.uvlm.Result` (run with ``store_pressure=True``).

        Parameters
        ----------
        res : fightersim.uvlm.Result
            The run.

        Returns
        -------
        Snapshots
        """
        if res.delta_cp.shape[0] == 0:
            raise InputError("parent result has no delta_cp (run with store_pressure=False); a run that kept "
                             "its pressure is accepted")
        m = res.mesh
        return cls(res.t[:res.n_steps or None], res.delta_cp, dict(res.motion), dict(res.coefficients),
                   np.asarray(m.areas, float), np.asarray(m.normals, float), _quarter_chord_arms(m.panel_corners,
                                                                                                 m.ref_point),
                   np.asarray(m.panel_corners, float),
                   dict(area=float(m.ref_area), span=float(m.ref_span), chord=float(m.ref_chord)),
                   source=f"parent result ({m.name}, {m.n_panels} panels)", settings=dict(res.settings))


def _quarter_chord_arms(corners: np.ndarray, ref_point) -> np.ndarray:
    """The parent's moment arms: each panel's quarter-chord point minus the reference point."""
    le = 0.5 * (corners[:, 0] + corners[:, 1])
    te = 0.5 * (corners[:, 2] + corners[:, 3])
    return le + 0.25 * (te - le) - np.asarray(ref_point, dtype=float)


def _read_parent(f, path: str) -> Snapshots:
    g = f["mesh"]
    for key in ("panel_corners", "areas", "normals"):
        if key not in g:
            raise InputError(f"{path}: mesh/{key}: missing; a parent snapshot file has mesh/panel_corners, "
                             "mesh/areas, mesh/normals")
    corners = g["panel_corners"][()]
    ref_point = np.asarray(g.attrs.get("ref_point", np.zeros(3)), dtype=float)
    if "delta_cp" not in f or f["delta_cp"].shape[0] == 0:
        raise InputError(f"{path}: delta_cp: missing or empty (run with store_pressure=False?); snapshots of "
                         "every step are required")
    n = int(f.attrs.get("steps_written", f["t"].shape[0]))
    mot = {k: f["motion"][k][:n] for k in f["motion"]} if "motion" in f else {}
    coef = {k: f["coefficients"][k][:n] for k in f["coefficients"]} if "coefficients" in f else {}
    settings = json.loads(f.attrs["settings"]) if "settings" in f.attrs else {}
    return Snapshots(f["t"][:n], f["delta_cp"][:n], mot, coef, g["areas"][()], g["normals"][()],
                     _quarter_chord_arms(corners, ref_point), corners,
                     dict(area=float(g.attrs.get("ref_area", 1.0)), span=float(g.attrs.get("ref_span", 1.0)),
                          chord=float(g.attrs.get("ref_chord", 1.0))), source=path, settings=settings)


def _cell_geometry(points: np.ndarray, cells: np.ndarray, path: str):
    """Areas, unit normals and centroids of polygonal cells (fan triangulation)."""
    if cells.ndim != 2 or cells.shape[1] not in (3, 4):
        raise InputError(f"{path}: mesh/cells: shape {cells.shape}; (panels, 3) or (panels, 4) is accepted")
    if cells.min() < 0 or cells.max() >= len(points):
        raise InputError(f"{path}: mesh/cells: vertex index out of 0..{len(points) - 1}")
    p = points[cells]
    vec = np.zeros((len(cells), 3))
    for k in range(1, cells.shape[1] - 1):
        vec += 0.5 * np.cross(p[:, k] - p[:, 0], p[:, k + 1] - p[:, 0])
    area = np.linalg.norm(vec, axis=1)
    if np.any(area <= 0):
        raise InputError(f"{path}: mesh/cells: cell {int(np.argmin(area))} has zero area")
    return area, vec / area[:, None], p.mean(axis=1), p


def _read_cfd(f, path: str, motion_path: str | None) -> Snapshots:
    from ..uvlm.motion import Motion

    for key in ("mesh/points", "mesh/cells", "t", "pressure"):
        if key not in f:
            raise InputError(f"{path}: {key}: missing; an external CFD snapshot file ({CFD_FORMAT}) has "
                             "mesh/points, mesh/cells, t, pressure")
    if motion_path is None:
        raise InputError(f"{path}: motion: an external CFD snapshot file needs its motion CSV (motion=PATH: "
                         "columns t, speed, alpha_deg, ...)")
    pts = np.asarray(f["mesh/points"][()], dtype=float)
    cells = np.asarray(f["mesh/cells"][()], dtype=int)
    area, nrm, cen, corners = _cell_geometry(pts, cells, path)
    g = f["mesh"]
    ref_point = np.asarray(g.attrs.get("ref_point", np.zeros(3)), dtype=float)
    t = f["t"][()]
    mot = Motion.from_file(motion_path)
    samples = {k: v for k, v in mot.sample_all(t).items()}
    coef = {k: f["coefficients"][k][()] for k in f["coefficients"]} if "coefficients" in f else {}
    return Snapshots(t, f["pressure"][()], samples, coef, area, nrm, cen - ref_point, corners,
                     dict(area=float(g.attrs.get("ref_area", 1.0)), span=float(g.attrs.get("ref_span", 1.0)),
                          chord=float(g.attrs.get("ref_chord", 1.0))), source=path)


def read(source, motion: str | None = None) -> Snapshots:
    """Snapshots from a parent result, a parent snapshot file or an external CFD file.

    Parameters
    ----------
    source : Snapshots, fightersim.uvlm.Result or str
        The run, or the path of an HDF5 snapshot file (parent layout, or :data:`CFD_FORMAT`).
    motion : str, optional
        The motion CSV of an external CFD file.

    Returns
    -------
    Snapshots
    """
    if isinstance(source, Snapshots):
        return source
    if hasattr(source, "delta_cp") and hasattr(source, "mesh"):
        return Snapshots.from_result(source)
    if not isinstance(source, (str, os.PathLike)):
        raise InputError(f"snapshots: {type(source).__name__} is not accepted; a parent Result or an HDF5 "
                         "snapshot path is accepted")
    path = os.fspath(source)
    if not os.path.isfile(path):
        raise InputError(f"{path}: snapshot file does not exist")
    import h5py

    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise InputError(f"{path}: not a readable HDF5 file ({e})") from None
    with f:
        if f.attrs.get("format", "") == CFD_FORMAT:
            return _read_cfd(f, path, motion)
        if "mesh" not in f or "t" not in f:
            raise InputError(f"{path}: mesh, t: missing; a parent snapshot file or an external CFD file "
                             f"(format={CFD_FORMAT!r}) is accepted")
        return _read_parent(f, path)


def write_cfd(path: str, points: np.ndarray, cells: np.ndarray, t: np.ndarray, pressure: np.ndarray,
              ref: dict | None = None, coefficients: dict | None = None) -> None:
    """Write an external CFD snapshot file in the :data:`CFD_FORMAT` layout (module docstring).

    Parameters
    ----------
    path : str
        File name.
    points : ndarray (n_points, 3)
        Surface vertices.
    cells : ndarray (panels, 3 or 4) int
        Vertex indices of the cells.
    t : ndarray (steps,)
        Time [s].
    pressure : ndarray (steps, panels)
        Cell-centred pressure coefficient.
    ref : dict, optional
        ``ref_area``, ``ref_span``, ``ref_chord``, ``ref_point``.
    coefficients : dict, optional
        Integrated coefficient histories.
    """
    import h5py

    with h5py.File(path, "w") as f:
        f.attrs["format"] = CFD_FORMAT
        g = f.create_group("mesh")
        g.create_dataset("points", data=np.asarray(points, float))
        g.create_dataset("cells", data=np.asarray(cells, np.int64))
        for k, v in (ref or {}).items():
            g.attrs[k] = v
        f.create_dataset("t", data=np.asarray(t, float))
        f.create_dataset("pressure", data=np.asarray(pressure, float))
        if coefficients:
            c = f.create_group("coefficients")
            for k, v in coefficients.items():
                c.create_dataset(k, data=np.asarray(v, float))
