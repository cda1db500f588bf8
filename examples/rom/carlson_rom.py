"""The ROM study: Carlson-style reduced-order models of the parent, measured on and off design.

``python examples/rom/carlson_rom.py [FIGDIR]`` (default docs/figures) builds ROMs from the
cached parent records of ``rom_records.py`` (500 panels, dt 0.01 s, 30-row wake, separation
on; computed once under /tmp), and writes

* ``rom_table.md``: eq. 7 error beside the POD floor and the NRMSE of CL, CD, Cm, CY, Cl, Cn,
  on design (the training maneuver) and off design (another ramps-and-holds seed), for the
  attached-flow envelope (alpha -5..15 deg) and through stall (alpha -5..40 deg), discrete
  and continuous time, fitted and integrated forces; the build times;
* ``rom_coefficients.png``, ``rom_pressure.png`` (parent and ROM surface pressure side by side),
  ``rom_modes.png``, ``rom_error_vs_modes.png``, ``rom_error_vs_data.png``;
* the mode shapes for ParaView in /tmp/fightersim_rom_cache/rom_modes.vtu.

Errors leave out the first 0.5 s (the parent's impulsive start; the ROM starts from the steady
state at the first sample).
"""

from __future__ import annotations

import json
import os
import sys
import time
import warnings

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rom_records import CACHE, record_path  # noqa: E402

from fightersim import rom  # noqa: E402

SKIP = 0.5
NAMES = ("CL", "CD", "Cm", "CY", "Cl", "Cn")


def evaluate(model, name, forces="fit"):
    ref = rom.read(record_path(name))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        pred = model.predict(ref, range_policy="extrapolate", forces=forces)
    row = {"record": name, "floor": rom.pod_floor(model, ref, skip=SKIP), "extrapolated": len(caught)}
    if not np.all(np.isfinite(pred.a)) or np.abs(pred.a).max() > 1e6:
        row.update(eq7=float("inf"), **{k: float("inf") for k in NAMES})
        return row, ref, None
    row["eq7"] = rom.pressure_error(ref, pred, skip=SKIP)
    row.update(rom.coefficient_errors(ref, pred, NAMES, skip=SKIP))
    return row, ref, pred


def timed_build(path, **kw):
    t0 = time.perf_counter()
    m = rom.build(path, **kw)
    return m, time.perf_counter() - t0


def planform(ax, corners, values, lim, title):
    from matplotlib.collections import PolyCollection

    pc = PolyCollection(corners[:, :, [1, 0]], array=values, cmap="RdBu_r", edgecolors="none")
    pc.set_clim(-lim, lim)
    ax.add_collection(pc)
    ax.autoscale_view()
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_title(title, fontsize="small")
    return pc


def main(figdir="docs/figures"):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(figdir, exist_ok=True)
    rows, builds = [], {}
    models = {}
    for env in ("attached", "stall"):
        train = record_path(f"train_{env}")
        val = record_path(f"val_{env}")
        for time_form in ("discrete", "continuous"):
            m, bt = timed_build(train, validation=val, time=time_form)
            models[(env, time_form)] = m
            builds[f"{env} {time_form}"] = {"build_s": bt, "n_modes": m.n_modes, **m.info["stability"],
                                            "regularization": m.info["regularization"],
                                            "heldout_pct": m.info["heldout_error_pct"]}
            for rec in (f"train_{env}", f"off_{env}") + (("off_attached",) if env == "stall" else ()):
                for forces in (("fit", "integrated") if time_form == "discrete" else ("fit",)):
                    row, _, _ = evaluate(m, rec, forces)
                    row.update(model=f"{env}-trained, {time_form}", forces=forces, n_modes=m.n_modes)
                    rows.append(row)
                    print(json.dumps(row), flush=True)
    # build time from the 30-s, 500-panel snapshot file, search on its own held-out slice
    m_slice, bt_slice = timed_build(record_path("train_attached"))
    builds["attached discrete, held-out slice"] = {"build_s": bt_slice, "n_modes": m_slice.n_modes,
                                                   **m_slice.info["stability"],
                                                   "regularization": m_slice.info["regularization"]}
    row, _, _ = evaluate(m_slice, "off_attached")
    row.update(model="attached-trained, discrete, weights on a held-out slice", forces="fit",
               n_modes=m_slice.n_modes)
    rows.append(row)

    # table
    lines = ["| model | record | modes | forces | eq. 7 [%] | POD floor [%] | " + " | ".join(
        f"{k} NRMSE [%]" for k in NAMES) + " |", "|" + "---|" * (6 + len(NAMES))]
    for r in rows:
        lines.append(f"| {r['model']} | {r['record']} | {r['n_modes']} | {r['forces']} | {r['eq7']:.2f} | "
                     f"{r['floor']:.2f} | " + " | ".join(f"{r[k]:.2f}" for k in NAMES) + " |")
    lines += ["", "| build | time [s] | modes | stability | regularization |", "|---|---|---|---|---|"]
    for k, b in builds.items():
        stab = b.get("max_spectral_radius", b.get("max_real_eigenvalue"))
        lines.append(f"| {k} | {b['build_s']:.1f} | {b['n_modes']} | {stab:.4f} "
                     f"({'stable' if b.get('stable') else 'NOT stable'}) | "
                     + ", ".join(f"{g} {v:.0e}" for g, v in b["regularization"].items()) + " |")
    with open(os.path.join(figdir, "rom_table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

    # coefficient histories and surface pressure, off design in attached flow
    m = models[("attached", "discrete")]
    row, ref, pred = evaluate(m, "off_attached")
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True, layout="constrained")
    for ax, k in zip(axes, ("CL", "Cm", "CY", "Cl")):
        ax.plot(ref.t, ref.coefficients[k], "k", lw=1.2, label="parent")
        ax.plot(pred.t, pred.coefficients[k], "r--", lw=1.0, label="ROM")
        ax.set_ylabel(k)
        ax.grid(alpha=0.3)
    axes[0].legend()
    axes[0].set_title(f"off design (seed 1), attached flow: eq. 7 {row['eq7']:.2f} % (POD floor "
                      f"{row['floor']:.2f} %), {m.n_modes} modes")
    axes[-1].set_xlabel("t [s]")
    fig.savefig(os.path.join(figdir, "rom_coefficients.png"), dpi=110)
    plt.close(fig)
    steps = np.linspace(int(SKIP / ref.dt) + 50, ref.n_steps - 1, 4).astype(int)
    lim = float(np.percentile(np.abs(ref.pressure[steps]), 99))
    fig, axes = plt.subplots(2, 4, figsize=(14, 7), layout="constrained")
    for j, k in enumerate(steps):
        planform(axes[0, j], ref.corners, ref.pressure[k], lim, f"parent, t = {ref.t[k]:.1f} s")
        pc = planform(axes[1, j], ref.corners, pred.delta_cp[k], lim, f"ROM, t = {ref.t[k]:.1f} s")
    fig.colorbar(pc, ax=axes, shrink=0.6, label="delta cp")
    fig.savefig(os.path.join(figdir, "rom_pressure.png"), dpi=100)
    plt.close(fig)
    rom.plot_modes(m, ref.corners, os.path.join(figdir, "rom_modes.png"))
    rom.write_modes_vtu(m, os.path.join(CACHE, "rom_modes.vtu"), ref.corners)

    # error against the number of modes and the amount of training data
    train, val = record_path("train_attached"), record_path("val_attached")
    modes = (6, 8, 12, 16, 20, 24)
    vs_modes = []
    for r in modes:
        mr = rom.build(train, n_modes=r, validation=val)
        row, _, _ = evaluate(mr, "off_attached")
        vs_modes.append((r, row["eq7"], row["floor"], row["CL"], row["Cm"]))
        print("modes", vs_modes[-1], flush=True)
    full = rom.read(train)
    vs_data = []
    for seconds in (10.0, 15.0, 20.0, 30.0):
        part = full.slice(0, int(round(seconds / full.dt)) + 1)
        mr = rom.build(part, n_modes=m.n_modes, validation=val)
        row, _, _ = evaluate(mr, "off_attached")
        vs_data.append((seconds, row["eq7"], row["floor"], row["CL"], row["Cm"]))
        print("data", vs_data[-1], flush=True)
    for fname, data, xlabel in (("rom_error_vs_modes.png", vs_modes, "POD modes"),
                                ("rom_error_vs_data.png", vs_data, "training record [s]")):
        d = np.array(data, dtype=float)
        d[~np.isfinite(d)] = np.nan
        fig, ax = plt.subplots(figsize=(6, 4), layout="constrained")
        ax.semilogy(d[:, 0], d[:, 1], "o-", label="ROM, eq. 7")
        ax.semilogy(d[:, 0], d[:, 2], "s--", label="POD floor")
        ax.semilogy(d[:, 0], d[:, 3], "^:", label="CL NRMSE")
        ax.semilogy(d[:, 0], d[:, 4], "v:", label="Cm NRMSE")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("error [%]")
        ax.set_title("off design (seed 1), attached flow, 500 panels")
        ax.grid(alpha=0.3, which="both")
        ax.legend()
        fig.savefig(os.path.join(figdir, fname), dpi=110)
        plt.close(fig)
    print(json.dumps({"vs_modes": vs_modes, "vs_data": vs_data, "builds": builds}, default=float))


if __name__ == "__main__":
    main(*sys.argv[1:])
