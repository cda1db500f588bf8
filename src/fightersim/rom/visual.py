"""Mode shapes for ParaView (VTU via meshio) and as a picture on the planform."""

from __future__ import annotations

import os

import numpy as np

from ..errors import InputError

__all__ = ["write_modes_vtu", "plot_modes"]


def write_modes_vtu(model, path: str, corners: np.ndarray) -> str:
    """One ``.vtu`` surface with every mode as a cell field (``mode_01`` ...) and the panel areas.

    Parameters
    ----------
    model : ROM
    path : str
        File name (``.vtu``).
    corners : ndarray (panels, k, 3)
        Panel corners of the training mesh (``Snapshots.corners``).

    Returns
    -------
    str
        The path written.
    """
    import meshio

    corners = np.asarray(corners, float)
    if corners.shape[0] != model.n_panels:
        raise InputError(f"corners: {corners.shape[0]} panels but the ROM has {model.n_panels}")
    n, k = corners.shape[:2]
    cells = [("quad" if k == 4 else "triangle", np.arange(n * k).reshape(n, k))]
    data = {f"mode_{i + 1:02d}": [model.modes[:, i]] for i in range(model.n_modes)}
    data["area"] = [model.areas]
    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d):
        raise InputError(f"{path}: directory {d!r} does not exist")
    meshio.write(path, meshio.Mesh(corners.reshape(-1, 3), cells, cell_data=data))
    return path


def plot_modes(model, corners: np.ndarray, path: str | None = None, n: int = 6):
    """The first ``n`` modes drawn on the planform (x forward up, y right), each with its energy share.

    Parameters
    ----------
    model : ROM
    corners : ndarray (panels, k, 3)
    path : str, optional
        Save there.
    n : int
        Modes drawn.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection

    n = min(int(n), model.n_modes)
    cols = min(n, 3)
    rows = int(np.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 4.2 * rows), layout="constrained", squeeze=False)
    share = model.energy / model.energy.sum()
    poly = np.asarray(corners)[:, :, [1, 0]]  # y to the right, x up: the planform seen from above
    for i, ax in enumerate(axes.flat):
        ax.set_axis_off()
        if i >= n:
            continue
        v = model.modes[:, i]
        lim = float(np.abs(v).max()) or 1.0
        pc = PolyCollection(poly, array=v, cmap="RdBu_r", edgecolors="none")
        pc.set_clim(-lim, lim)
        ax.add_collection(pc)
        ax.autoscale_view()
        ax.set_aspect("equal")
        ax.set_title(f"mode {i + 1}: {100 * share[i]:.3g} % of the energy", fontsize="small")
        fig.colorbar(pc, ax=ax, shrink=0.7)
    fig.suptitle(f"POD modes of delta_cp ({model.n_panels} panels, area inner product)")
    if path:
        fig.savefig(path, dpi=110)
    return fig
