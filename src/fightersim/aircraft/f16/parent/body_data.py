"""The F-16 fuselage of the parent, from the station table of the public FlightGear model.

The table (``f16_body_stations.csv``, 51 stations: half-width, height, section centre,
inlet duct area; its README says how it was measured) is read at run time from a
directory: ``body_data=DIR``, else ``$FIGHTERSIM_BODY_DATA``, else ``<repo>/../shared/
data/f16_body`` (the copy beside a checkout).  It is never copied into the package.

**Scale and placement.**  The mesh is about 5 % short in x against published lengths
(README: stretching x by 1.050 gives the 15.03 m overall length and a 300.7 ft^2 wing
trapezoid); x is stretched by :data:`X_SCALE` = 1.050, so that the mesh's wing matches the
lattice's S = 300 ft^2, and y, z are kept (the README finds their scale right).  The
body is placed so that the mesh's theoretical wing apex (root leading edge run in to
y = 0: 19.51 ft from the probe tip, README) sits on the lattice's wing apex; the radome
tip then lands 26.8 ft ahead of 0.35 c (the thin-surface forebody's estimated nose was at
30.0 ft) and the nozzle exit 18.2 ft behind it.  Heights: the wing plane is taken at the
mean section centre over the wing root chord (the table has no wing height; an estimate),
so the stations' axis is their section centre relative to it (z down in body axes).

**Sections.**  Each station is an ellipse of the table's body half-width and height
(strakes, wing and tails excluded, canopy and inlet included); its vertical apparent mass is
``pi w^2``.  The inlet's capture plane is the first station with a duct area (15.82 ft,
6.39 ft^2), at the mouth's centre height (README: z = -1.79 ft in the mesh frame).
"""

from __future__ import annotations

import csv
import os
from pathlib import Path

import numpy as np

from fightersim.errors import DataError
from fightersim.uvlm.body import Body

__all__ = ["BODY_DATA_ENV", "STATION_FILE", "X_SCALE", "body_data_dir", "read_station_table", "f16_body",
           "F16_SURFACE_THICKNESS", "F16_INTERFERENCE", "F16_ROUGHNESS_FT"]

BODY_DATA_ENV = "FIGHTERSIM_BODY_DATA"
STATION_FILE = "f16_body_stations.csv"
#: stretch of the table's x (README: 1.050 gives the published length and a 300 ft^2 trapezoid)
X_SCALE = 1.050
#: the mesh's theoretical wing apex, ft from the probe tip (README, key stations)
TABLE_WING_APEX_FT = 19.51
#: the inlet mouth's centre height in the mesh frame, ft, z up (README, key stations)
TABLE_INLET_Z_FT = -1.79
#: thickness ratios of the build-up: wing NACA 64A204 (public F-16 data); tails estimates
F16_SURFACE_THICKNESS = {"wing": 0.04, "stabilator": 0.045, "fin": 0.045}
#: interference factors (Raymer ch. 12): blended wing-body 1.0, tails 1.05 (estimate)
F16_INTERFERENCE = {"body": 1.0, "wing": 1.0, "stabilator": 1.05, "fin": 1.05}
#: camouflage paint on aluminium (Raymer table 12.5), ft
F16_ROUGHNESS_FT = 3.33e-5

_COLUMNS = ("x_ft", "half_width_body_ft", "height_ft", "z_mid_ft", "inlet_duct_area_ft2")


def _default_dir() -> Path:
    # <repo>/src/fightersim/aircraft/f16/parent/body_data.py -> <repo>/../shared/data/f16_body
    return Path(__file__).resolve().parents[5].parent / "shared" / "data" / "f16_body"


def body_data_dir(path: str | os.PathLike | None = None) -> Path:
    """Directory of the body station table: the argument, ``$FIGHTERSIM_BODY_DATA``, or the default.

    Parameters
    ----------
    path : path-like, optional
        Explicit directory (or the CSV file itself).

    Returns
    -------
    Path
        The directory holding ``f16_body_stations.csv``.

    Raises
    ------
    DataError
        If the table is not where the first given source points (or, with none given, not in
        the default place); the message lists where it looked and how to set it.
    """
    tried = []
    if path is not None:
        p = Path(path).expanduser()
        if p.is_file():
            p = p.parent
        tried.append(f"{p} (body_data=)")
    elif os.environ.get(BODY_DATA_ENV, "").strip():
        p = Path(os.environ[BODY_DATA_ENV].strip()).expanduser()
        tried.append(f"{p} (${BODY_DATA_ENV})")
    else:
        p = _default_dir()
        tried.append(f"{p} (default <repo>/../shared/data/f16_body)")
    if (p / STATION_FILE).is_file():
        return p
    raise DataError(f"F-16 body station table {STATION_FILE} not found; looked in {'; '.join(tried)}. Pass "
                    f"body_data=DIR to f16_configuration or set {BODY_DATA_ENV} to the folder holding it, or "
                    f"use body=False for the thin-surface lattice")


def read_station_table(path: str | os.PathLike) -> dict[str, np.ndarray]:
    """Read the station table's columns used by the parent (comment lines start with ``#``).

    Parameters
    ----------
    path : path-like
        The CSV file.

    Returns
    -------
    dict of str to ndarray
        ``x_ft``, ``half_width_body_ft``, ``height_ft``, ``z_mid_ft``, ``inlet_duct_area_ft2``.

    Raises
    ------
    DataError
        If a column is missing, a value is not a finite number, ``x_ft`` does not increase
        strictly, or a width, height or area is negative; the message names the file, row
        and column.
    """
    path = Path(path)
    try:
        lines = [ln for ln in path.read_text(encoding="utf-8").splitlines() if ln.strip() and not ln.startswith("#")]
    except OSError as e:
        raise DataError(f"F-16 body station table {path} cannot be read: {e}") from None
    rows = list(csv.DictReader(lines))
    if not rows:
        raise DataError(f"F-16 body station table {path} holds no rows; a header and at least 3 stations are "
                        "expected")
    missing = [c for c in _COLUMNS if c not in rows[0]]
    if missing:
        raise DataError(f"F-16 body station table {path}: column(s) {missing} missing; expected {list(_COLUMNS)}")
    out = {c: np.empty(len(rows)) for c in _COLUMNS}
    for i, r in enumerate(rows):
        for c in _COLUMNS:
            try:
                v = float(r[c])
            except (TypeError, ValueError):
                v = float("nan")
            if not np.isfinite(v):
                raise DataError(f"F-16 body station table {path}, row {i + 1}, column {c}: {r[c]!r} is not a "
                                "finite number")
            out[c][i] = v
    if len(rows) < 3:
        raise DataError(f"F-16 body station table {path} has {len(rows)} stations; at least 3 are expected")
    d = np.diff(out["x_ft"])
    if np.any(d <= 0):
        i = int(np.nonzero(d <= 0)[0][0])
        raise DataError(f"F-16 body station table {path}, row {i + 2}: x_ft = {out['x_ft'][i + 1]:g} after "
                        f"{out['x_ft'][i]:g}; x_ft must increase strictly from the nose")
    for c in ("half_width_body_ft", "height_ft", "inlet_duct_area_ft2"):
        if np.any(out[c] < 0):
            i = int(np.nonzero(out[c] < 0)[0][0])
            raise DataError(f"F-16 body station table {path}, row {i + 1}, column {c}: {out[c][i]:g} is negative; "
                            "values >= 0 are expected")
    return out


def f16_body(body_data: str | os.PathLike | None = None, x_wing_apex: float = 0.0,
             x_scale: float = X_SCALE) -> Body:
    """The F-16 fuselage in the lattice's body axes (origin 0.35 c, x forward, z down).

    Parameters
    ----------
    body_data : path-like, optional
        Directory of the station table (see :func:`body_data_dir`).
    x_wing_apex : float
        x of the lattice's wing apex [ft], where the mesh's theoretical wing apex is put.
    x_scale : float
        Stretch of the table's x.

    Returns
    -------
    Body
        With the inlet, the F-16's surface thicknesses, interference factors and roughness.
    """
    t = read_station_table(body_data_dir(body_data) / STATION_FILE)
    x = x_wing_apex - x_scale * (t["x_ft"] - TABLE_WING_APEX_FT)
    te_ft = TABLE_WING_APEX_FT + 15.32  # the mesh's root chord (README): the wing root's stations
    root = (t["x_ft"] >= TABLE_WING_APEX_FT) & (t["x_ft"] <= te_ft)
    z_wing = float(np.mean(t["z_mid_ft"][root])) if root.any() else 0.0
    z = -(t["z_mid_ft"] - z_wing)
    k = np.nonzero(t["inlet_duct_area_ft2"] > 0)[0]
    inlet = None
    if k.size:
        i = int(k[0])
        inlet = (float(x[i]), -(TABLE_INLET_Z_FT - z_wing), float(t["inlet_duct_area_ft2"][i]))
    return Body(x, t["half_width_body_ft"], t["height_ft"], z, name="f16_fuselage", inlet=inlet,
                surface_thickness=dict(F16_SURFACE_THICKNESS), interference=dict(F16_INTERFERENCE),
                roughness=F16_ROUGHNESS_FT)
