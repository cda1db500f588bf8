"""Snapshot output: HDF5 (h5py), ParaView surface series (VTU via meshio), plots.

HDF5 layout (float64 but for the integer ``strip`` and ``control`` index datasets; every
dataset carries ``units`` and ``description`` attributes)::

    /mesh/panel_corners      (panels, 4, 3)   panel corners, body axes [length]
    /mesh/collocation        (panels, 3)
    /mesh/normals            (panels, 3)
    /mesh/areas              (panels,)
    /mesh/strip              (panels,) int    spanwise strip of each panel
    /mesh/control/<name>     panel indices of each control surface (attrs: hinge)
    /t                       (steps,)  [s]
    /motion/<channel>        (steps,)  operational variables (speed, alpha_deg, ...)
    /deflections/<surface>   (steps,)  surface deflections [deg]
    /delta_cp                (steps, panels)  pressure-jump coefficient
    /separation              (steps, strips)  separation state
    /coefficients/<name>     (steps,)  CL CD CY Cl Cm Cn Cx Cy Cz
    /body/x, half_width, height, z   (stations,)  a mesh's body (fightersim.uvlm.body)
    /body/weight             (stations,)  share of each section's apparent mass the body carries
    /body/x_segment          (segments,)  midpoints of the segments between stations
    /body_normal_force       (steps, segments)  body segment normal force / (q S), -z
    attrs: settings (JSON), steps_written, complete, wall_time [s]

The ParaView series holds the lattice (``step_*.vtu``, ``series.pvd``) and, for a mesh with a
body, the body's axis as line cells with the segments' normal force per unit length and
dynamic pressure (``body_step_*.vtu``, ``body_series.pvd``).
"""

from __future__ import annotations

import json
import os

import numpy as np

from ..errors import InputError

__all__ = ["SnapshotWriter", "write_result", "read_snapshots", "write_vtu_series", "plot_coefficients"]


#: units and description of every dataset (the file should read without this module)
_META = {
    "mesh/panel_corners": ("length", "panel corners in body axes (x forward, y right, z down)"),
    "mesh/collocation": ("length", "collocation points (3/4 chord of each panel)"),
    "mesh/normals": ("1", "unit panel normals"),
    "mesh/areas": ("length^2", "panel areas"),
    "mesh/strip": ("1", "spanwise strip of each panel"),
    "t": ("s", "time"),
    "delta_cp": ("1", "pressure-jump coefficient (lower minus upper surface) / dynamic pressure"),
    "separation": ("1", "separation state per strip (1 attached, 0 separated)"),
    "body/x": ("length", "body station positions in body axes (x forward)"),
    "body/half_width": ("length", "body section half-widths"),
    "body/height": ("length", "body section heights"),
    "body/z": ("length", "body axis height in body axes (z down)"),
    "body/weight": ("1", "share of the section's vertical apparent mass the body carries (the rest is the lattice's)"),
    "body/x_segment": ("length", "midpoints of the segments between body stations"),
    "body_normal_force": ("1", "normal force (-z) of every body segment / (dynamic pressure * reference area)"),
}
_CHANNEL_UNITS = {"speed": "length/s", "p": "rad/s", "q": "rad/s", "r": "rad/s"}


def _describe(f) -> None:
    """Set units/description attributes on every dataset of a snapshot file."""
    for key, (units, desc) in _META.items():
        if key in f:
            f[key].attrs.update(units=units, description=desc)
    for grp, desc in (("coefficients", "aerodynamic coefficient (reference area, span, chord of /mesh)"),
                      ("motion", "operational variable"), ("deflections", "control-surface deflection")):
        if grp in f:
            for k, d in f[grp].items():
                units = "1" if grp == "coefficients" else (
                    "deg" if grp == "deflections" or k.endswith("_deg") else _CHANNEL_UNITS.get(k, "1"))
                d.attrs.update(units=units, description=f"{desc} {k}")
    if "mesh/control" in f:
        for k, d in f["mesh/control"].items():
            d.attrs.update(units="1", description=f"panel indices of control surface {k}")


def _open(path: str, mode: str):
    import h5py

    try:
        return h5py.File(path, mode)
    except OSError as e:
        raise InputError(f"snapshot path {path!r} cannot be written: {e}; a writable file path is accepted") from None


def _write_body(f, mesh) -> None:
    b = mesh.body
    if b is None:
        return
    from .body import BodyLoads

    g = f.create_group("body")
    for k in ("x", "half_width", "height", "z"):
        g.create_dataset(k, data=getattr(b, k))
    g.create_dataset("weight", data=BodyLoads(b, mesh).weight)
    g.create_dataset("x_segment", data=0.5 * (b.x[1:] + b.x[:-1]))
    g.attrs.update(name=b.name, volume=b.volume, wetted_area=b.wetted_area)


def _write_mesh(g, mesh) -> None:
    g.create_dataset("panel_corners", data=mesh.panel_corners)
    g.create_dataset("collocation", data=mesh.collocation)
    g.create_dataset("normals", data=mesh.normals)
    g.create_dataset("areas", data=mesh.areas)
    g.create_dataset("strip", data=mesh.strip)
    g.attrs.update(name=mesh.name, ref_area=mesh.ref_area, ref_span=mesh.ref_span, ref_chord=mesh.ref_chord,
                   ref_point=mesh.ref_point)
    c = g.create_group("control")
    for name, cs in mesh.control_surfaces.items():
        d = c.create_dataset(name, data=cs.panels)
        d.attrs.update(hinge_point=cs.hinge_point, hinge_axis=cs.hinge_axis, limits_deg=cs.limits_deg,
                       rate_limit_dps=cs.rate_limit_dps)


class SnapshotWriter:
    """Incremental HDF5 writer used while a run proceeds (survives a failed run).

    Parameters
    ----------
    path : str
        File name.
    solver : UVLM
        The solver (for settings).
    res : Result
        The (pre-allocated) result being filled.
    """

    def __init__(self, path: str, solver, res):
        d = os.path.dirname(os.path.abspath(path))
        if not os.path.isdir(d):
            raise InputError(f"snapshot path {path!r}: directory {d!r} does not exist")
        if os.path.isdir(path):
            raise InputError(f"snapshot path {path!r} is a directory; a file path is accepted")
        self.f = _open(path, "w")
        f = self.f
        _write_mesh(f.create_group("mesh"), res.mesh)
        n, p = res.t.size, res.mesh.n_panels
        f.create_dataset("t", shape=(0,), maxshape=(n,), dtype="f8")
        f.create_dataset("delta_cp", shape=(0, p), maxshape=(n, p), dtype="f8", chunks=(min(n, 64), p))
        f.create_dataset("separation", shape=(0, res.mesh.n_strips), maxshape=(n, res.mesh.n_strips), dtype="f8")
        if res.body_normal_force is not None:
            _write_body(f, res.mesh)
            nb = res.body_normal_force.shape[1]
            f.create_dataset("body_normal_force", shape=(0, nb), maxshape=(n, nb), dtype="f8")
        for grp, src in (("coefficients", res.coefficients), ("motion", res.motion), ("deflections", res.deflections)):
            g = f.create_group(grp)
            for k in src:
                g.create_dataset(k, shape=(0,), maxshape=(n,), dtype="f8")
        f.attrs["settings"] = json.dumps(res.settings)
        f.attrs["complete"] = False
        f.attrs["steps_written"] = 0
        _describe(f)
        self.written = 0

    def flush(self, res, n: int) -> None:
        f, a = self.f, self.written
        if n <= a:
            return
        f["t"].resize((n,))
        f["t"][a:n] = res.t[a:n]
        if res.delta_cp.shape[0]:
            f["delta_cp"].resize((n, res.mesh.n_panels))
            f["delta_cp"][a:n] = res.delta_cp[a:n]
        f["separation"].resize((n, res.mesh.n_strips))
        f["separation"][a:n] = res.separation[a:n]
        if res.body_normal_force is not None:
            f["body_normal_force"].resize((n, res.body_normal_force.shape[1]))
            f["body_normal_force"][a:n] = res.body_normal_force[a:n]
        for grp, src in (("coefficients", res.coefficients), ("motion", res.motion), ("deflections", res.deflections)):
            for k, v in src.items():
                f[grp][k].resize((n,))
                f[grp][k][a:n] = v[a:n]
        f.attrs["steps_written"] = n
        f.flush()
        self.written = n

    def close(self, complete: bool, wall_time: float | None = None) -> None:
        """Close the file, marking whether the run reached its end.

        Parameters
        ----------
        complete : bool
            The run reached its end.
        wall_time : float, optional
            Wall-clock time of the run [s].
        """
        if self.f:
            self.f.attrs["complete"] = bool(complete)
            if wall_time is not None:
                self.f.attrs["wall_time"] = float(wall_time)
            self.f.close()
            self.f = None


def write_result(path: str, res) -> None:
    """Write a whole :class:`~fightersim.uvlm.results.Result` to HDF5.

    Parameters
    ----------
    path : str
        File name.
    res : Result
        The result.
    """
    if os.path.isdir(path):
        raise InputError(f"snapshot path {path!r} is a directory; a file path is accepted")
    with _open(path, "w") as f:
        _write_mesh(f.create_group("mesh"), res.mesh)
        f.create_dataset("t", data=res.t)
        f.create_dataset("delta_cp", data=res.delta_cp, chunks=True if res.delta_cp.size else None)
        f.create_dataset("separation", data=res.separation)
        if res.body_normal_force is not None:
            _write_body(f, res.mesh)
            f.create_dataset("body_normal_force", data=res.body_normal_force)
        for grp, src in (("coefficients", res.coefficients), ("motion", res.motion), ("deflections", res.deflections)):
            g = f.create_group(grp)
            for k, v in src.items():
                g.create_dataset(k, data=np.asarray(v, dtype="f8"))
        f.attrs["settings"] = json.dumps(res.settings)
        f.attrs["steps_written"] = res.t.size
        f.attrs["complete"] = True
        f.attrs["wall_time"] = res.wall_time
        _describe(f)


def read_snapshots(path: str) -> dict:
    """Read a snapshot file into a dict of arrays (``settings`` parsed from JSON).

    Parameters
    ----------
    path : str
        File name.

    Returns
    -------
    dict
    """
    import h5py

    out: dict = {}
    with h5py.File(path, "r") as f:
        out["settings"] = json.loads(f.attrs["settings"])
        out["complete"] = bool(f.attrs["complete"])
        out["t"] = f["t"][()]
        out["delta_cp"] = f["delta_cp"][()]
        out["separation"] = f["separation"][()]
        for grp in ("coefficients", "motion", "deflections", "mesh"):
            out[grp] = {k: f[grp][k][()] for k in f[grp] if not hasattr(f[grp][k], "keys")}
        if "body" in f:
            out["body"] = {k: f["body"][k][()] for k in f["body"]}
            out["body_normal_force"] = f["body_normal_force"][()]
    return out


def write_vtu_series(directory: str, res, every: int = 1) -> list[str]:
    """ParaView surface time series: one ``.vtu`` per step and a ``.pvd`` collection.

    Parameters
    ----------
    directory : str
        Output directory (created).
    res : Result
        The result (needs ``delta_cp``).
    every : int
        Stride in steps.

    Returns
    -------
    list of str
    """
    import meshio

    if isinstance(every, bool) or not isinstance(every, (int, np.integer)) or every < 1:
        raise InputError(f"every={every!r} is invalid; an integer >= 1 (steps) is accepted")
    try:
        os.makedirs(directory, exist_ok=True)
    except OSError as e:
        raise InputError(f"VTU directory {directory!r} cannot be created: {e}; a writable directory is "
                         "accepted") from None
    mesh = res.mesh
    files = []
    entries = []
    n = mesh.n_panels
    cells = [("quad", np.arange(4 * n).reshape(n, 4))]
    for k in range(0, res.n_steps, int(every)):
        defl = {name: float(v[k]) for name, v in res.deflections.items()}
        pts = mesh.deflected_corners(defl).reshape(-1, 3)
        cd = {"strip": [mesh.strip.astype(float)], "separation": [res.separation[k][mesh.strip]]}
        if res.delta_cp.shape[0]:  # a run with store_pressure=False has none (not zeros)
            cd["delta_cp"] = [res.delta_cp[k]]
        name = f"step_{k:06d}.vtu"
        meshio.write(os.path.join(directory, name), meshio.Mesh(pts, cells, cell_data=cd))
        files.append(os.path.join(directory, name))
        entries.append(f'    <DataSet timestep="{res.t[k]:.9g}" file="{name}"/>')
    pvd = os.path.join(directory, "series.pvd")
    _write_pvd(pvd, entries)
    files.append(pvd)
    if res.body_normal_force is not None:
        files += _write_body_vtu(directory, res, every)
    return files


def _write_pvd(path: str, entries: list[str]) -> None:
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
        f.write("\n".join(entries) + "\n  </Collection>\n</VTKFile>\n")


def _write_body_vtu(directory: str, res, every: int) -> list[str]:
    """The body's axis as line cells with the segments' normal force per unit length and q."""
    import meshio

    b = res.mesh.body
    pts = np.stack([b.x, np.zeros(b.n_stations), b.z], axis=1)
    cells = [("line", np.stack([np.arange(b.n_stations - 1), np.arange(1, b.n_stations)], axis=1))]
    ds = -np.diff(b.x)
    files, entries = [], []
    for k in range(0, res.n_steps, int(every)):
        nf = res.body_normal_force[k] * res.mesh.ref_area
        cd = {"normal_force": [nf], "normal_force_per_length": [nf / ds]}
        name = f"body_step_{k:06d}.vtu"
        meshio.write(os.path.join(directory, name), meshio.Mesh(pts, cells, cell_data=cd,
                                                                 point_data={"half_width": b.half_width}))
        files.append(os.path.join(directory, name))
        entries.append(f'    <DataSet timestep="{res.t[k]:.9g}" file="{name}"/>')
    pvd = os.path.join(directory, "body_series.pvd")
    _write_pvd(pvd, entries)
    return files + [pvd]


#: a coefficient history within this of zero, relative to the largest coefficient of the run
#: (at least 1), is round-off: a symmetric case's CY, Cl, Cn are 1e-16, which autoscaling
#: would draw as full-height signals
ROUNDOFF = 1e-10

#: motion channels drawn on the rates panel [rad/s]; the others but speed are angles [deg]
_RATES = ("p", "q", "r")


def _motion_panels(res, n: int) -> list:
    """The motion's panels: (y-label, [(legend name, history), ...]); constant-zero channels left out."""
    angles, rates, speed = [], [], None
    for name, v in res.motion.items():
        v = np.asarray(v, dtype=float)[:n]
        if name == "speed":
            if v.size and np.ptp(v) > 1e-9 * max(abs(v).max(), 1.0):
                speed = v
        elif not np.any(v != 0.0) and name != "alpha_deg":
            continue  # a channel that never moves says nothing (alpha is the reference: always drawn)
        elif name in _RATES:
            rates.append((name, v))
        else:
            angles.append((name.removesuffix("_deg"), v))
    panels = [("angle [deg]", angles)]
    if rates:
        panels.append(("rate [rad/s]", rates))
    if speed is not None:
        panels.append(("speed [length/s]", [("speed", speed)]))
    return panels


def _title(res) -> str:
    st = res.settings
    wake = f"{st.get('wake_rows', '?')}-row {'free' if st.get('free_wake') else 'prescribed'} wake"
    sep = "separation on" if st.get("separation") else "attached flow"
    dt = st.get("dt")
    return (f"{st.get('mesh', '')}: {st.get('n_panels', '')} panels, " + (f"dt {dt:g} s, " if dt else "")
            + f"{wake}, {sep}")


def plot_coefficients(res, path: str | None = None, names=("CL", "CD", "Cm", "CY", "Cl", "Cn")):
    """Plot coefficient histories of a result under the motion that drives them.

    The top panel draws the motion's angles (alpha always; beta and the deflection channels
    where they move) [deg], then the rates [rad/s] and the speed where they move, then one
    panel per coefficient.  A coefficient that is zero to round-off (within
    :data:`ROUNDOFF` of the run's largest coefficient) is drawn on a fixed +-0.01 scale
    with a note instead of autoscaled.

    Parameters
    ----------
    res : Result
        The result.
    path : str, optional
        Save the figure there.
    names : sequence of str
        Coefficient names.

    Returns
    -------
    matplotlib.figure.Figure
    """
    unknown = [nm for nm in names if nm not in res.coefficients]
    if unknown:
        raise InputError(f"plot names {unknown} are not coefficients of this result; accepted: "
                         f"{', '.join(res.coefficients)}")
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    n = res.n_steps
    t = res.t[:n]
    motion = _motion_panels(res, n)
    rows = len(motion) + len(names)
    # constrained layout keeps the title and the labels inside the figure
    fig, axes = plt.subplots(rows, 1, figsize=(8, 1.5 * rows + 1.2), sharex=True, layout="constrained")
    axes = np.atleast_1d(axes)
    for ax, (label, traces) in zip(axes, motion):
        for name, v in traces:
            ax.plot(t, v, label=name)
        ax.set_ylabel(label)
        # beside the axes, not over the traces (constrained layout makes the room)
        ax.legend(loc="upper left", bbox_to_anchor=(1.005, 1.0), fontsize="small", borderaxespad=0.0)
    hist = {nm: np.asarray(res.coefficients[nm][:n], dtype=float) for nm in names}
    finite = [np.abs(v[np.isfinite(v)]).max() for v in hist.values() if np.isfinite(v).any()]
    scale = max(finite + [1.0])
    for ax, nm in zip(axes[len(motion):], names):
        v = hist[nm]
        ax.plot(t, v)
        ax.set_ylabel(nm)
        peak = np.abs(v[np.isfinite(v)]).max() if np.isfinite(v).any() else 0.0
        if peak <= ROUNDOFF * scale:
            ax.set_ylim(-0.01, 0.01)
            ax.text(0.01, 0.9, f"zero to round-off (max |{nm}| = {peak:.1e})", transform=ax.transAxes,
                    va="top", fontsize="small")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(_title(res))
    if path:
        try:
            fig.savefig(path, dpi=120)
        except (OSError, ValueError) as e:
            plt.close(fig)
            raise InputError(f"plot path {path!r} cannot be written: {e}") from None
    return fig
