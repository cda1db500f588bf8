"""Figures of the paper's kind: the inputs and the responses of the two flights overlaid.

(The coefficient overlays of Figures 9, 11, 13, 15-17 are the comparisons' own plots,
:meth:`fightersim.metrics.Comparison.plot`; :func:`save_comparison_plot` writes one.)
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["plot_inputs", "plot_response", "save_comparison_plot"]

_INPUTS = (("pitch_stick", "pitch stick (-1..1)"), ("roll_stick", "roll stick (-1..1)"), ("pedal", "pedal (-1..1)"),
           ("elevator_deg", "elevator (deg)"), ("aileron_deg", "aileron (deg)"), ("rudder_deg", "rudder (deg)"),
           ("lef_deg", "leading-edge flap (deg)"))
_RESPONSE = (("alpha_deg", "alpha (deg)"), ("beta_deg", "beta (deg)"), ("nz", "nz (g)"), ("p_deg_s", "p (deg/s)"),
             ("q_deg_s", "q (deg/s)"), ("r_deg_s", "r (deg/s)"))


def _overlay(th_parent, th_tables, rows, path, title):
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    rows = [(c, label) for c, label in rows if c in th_parent.channels or c in th_tables.channels]
    fig, axes = plt.subplots(len(rows), 1, figsize=(8, 1.6 * len(rows) + 0.8), sharex=True, squeeze=False)
    for ax, (c, label) in zip(axes[:, 0], rows):
        if c in th_tables.channels:
            ax.plot(th_tables.t, th_tables[c], "k-", lw=1.2, label="HIFI tables")
        if c in th_parent.channels:
            ax.plot(th_parent.t, th_parent[c], "r--", lw=1.2, label="parent")
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8, loc="best")
    axes[-1, 0].set_xlabel("t (s)")
    fig.suptitle(title)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_inputs(th_parent, th_tables, path, title: str = "") -> Path:
    """Pilot inputs and actual surfaces of both flights (the paper's Figures 8, 10, 12, 14).

    Parameters
    ----------
    th_parent, th_tables : TimeHistory
        The two flights of one maneuver.
    path : str or Path
        The PNG.
    title : str
        Figure title.

    Returns
    -------
    Path
    """
    return _overlay(th_parent, th_tables, _INPUTS, path, f"{title}: inputs and surfaces")


def plot_response(th_parent, th_tables, path, title: str = "") -> Path:
    """Angles, load factor and rates of both flights.

    Parameters
    ----------
    th_parent, th_tables : TimeHistory
        The two flights of one maneuver.
    path : str or Path
        The PNG.
    title : str
        Figure title.

    Returns
    -------
    Path
    """
    return _overlay(th_parent, th_tables, _RESPONSE, path, f"{title}: response")


def save_comparison_plot(comparison, path, title: str) -> Path:
    """Write a comparison's overlay plot and close it.

    Parameters
    ----------
    comparison : Comparison
        From :func:`fightersim.metrics.compare`.
    path : str or Path
        The PNG.
    title : str
        Figure title.

    Returns
    -------
    Path
    """
    import matplotlib.pyplot as plt

    fig = comparison.plot(path, title=title)
    plt.close(fig)
    return Path(path)
