"""The F-16 parent with and without its fuselage against the HIFI tables (LEF 0).

Prints a table of CL, CD, Cm against alpha (-5..10 deg) for the parent with the body
(``f16_configuration(500)``), without it (``body=False``) and the HIFI build-up, the slopes
over -5..10 deg at Mach 0.2, 0.4 and 0.6, the neutral point, the zero-lift drag, and writes
``parent_body_coefficients.png`` (and the table as ``parent_body_table.md``) to OUTDIR.

Run: ``python examples/parent/body_validation.py [OUTDIR] [N_PANELS]`` (OUTDIR default
docs/figures; needs ``$FIGHTERSIM_HIFI_DATA`` and the body table, see docs/parent.md).
"""

from __future__ import annotations

import os
import sys

import numpy as np

from fightersim import parent
from fightersim.aircraft.f16.parent.hifi_reference import HifiReference

ALPHAS = np.arange(-5.0, 10.5, 1.0)
MACHS = (0.2, 0.4, 0.6)
XCG = 0.35


def sweep(solver, alphas=ALPHAS):
    out = {k: [] for k in ("CL", "CD", "Cm")}
    for a in alphas:
        c = solver.steady(float(a)).coefficients
        for k in out:
            out[k].append(c[k])
    return {k: np.array(v) for k, v in out.items()}


def slope(alphas, v, a0=-5.0, a1=10.0):
    k = (alphas >= a0 - 1e-9) & (alphas <= a1 + 1e-9)
    return float(np.polyfit(np.radians(alphas[k]), v[k], 1)[0])


def hifi_rows(h, alphas=ALPHAS):
    cl, cd, cm = [], [], []
    for a in alphas:
        c = h.coefficients(float(a))
        ar = np.radians(a)
        cl.append(c["CL"])
        cd.append(-c["Cx"] * np.cos(ar) - c["Cz"] * np.sin(ar))
        cm.append(c["Cm"])
    return {"CL": np.array(cl), "CD": np.array(cd), "Cm": np.array(cm)}


def min_drag(alphas, cd):
    """Minimum of a drag polar, by a parabola through the three lowest points."""
    i = int(np.clip(np.argmin(cd), 1, len(cd) - 2))
    p = np.polyfit(alphas[i - 1:i + 2], cd[i - 1:i + 2], 2)
    return float(np.polyval(p, -p[1] / (2 * p[0]))) if p[0] > 0 else float(cd[i])


def figures(n_panels=500):
    h = HifiReference(lef_deg=0.0)
    ref = hifi_rows(h)
    fine = np.arange(-5.0, 10.01, 0.5)
    ref_fine = hifi_rows(h, fine)
    rows = {"HIFI": {"CL_alpha": slope(ALPHAS, ref["CL"]), "Cm_alpha": slope(ALPHAS, ref["Cm"]),
                     "CL_alpha_5": slope(ALPHAS, ref["CL"], -5.0, 5.0), "Cm_alpha_5": slope(ALPHAS, ref["Cm"], -5.0, 5.0),
                     "CD_min": min_drag(fine, ref_fine["CD"]), "CD0_buildup": float("nan")}}
    curves = {"HIFI": ref}
    meshes = {"body": parent.f16_configuration(n_panels), "no body": parent.f16_configuration(n_panels, body=False)}
    for mach in MACHS:
        for name, mesh in meshes.items():
            s = parent.UVLM(mesh, separation=True, mach=mach)
            c = sweep(s)
            key = f"{name}, M {mach:g}"
            curves[key] = c
            cd0 = s.body.cd0(s.body.reynolds_speed) if s.body is not None else 0.0
            rows[key] = {"CL_alpha": slope(ALPHAS, c["CL"]), "Cm_alpha": slope(ALPHAS, c["Cm"]),
                         "CL_alpha_5": slope(ALPHAS, c["CL"], -5.0, 5.0), "Cm_alpha_5": slope(ALPHAS, c["Cm"], -5.0, 5.0),
                         "CD_min": min_drag(ALPHAS, c["CD"]), "CD0_buildup": cd0}
    for r in rows.values():
        r["x_np"] = XCG - r["Cm_alpha"] / r["CL_alpha"]
        r["x_np_5"] = XCG - r["Cm_alpha_5"] / r["CL_alpha_5"]
    return rows, curves


def table(rows, curves) -> str:
    lines = ["| case | CL_alpha -5..10 (-5..5) [1/rad] | Cm_alpha -5..10 (-5..5) [1/rad] | neutral point -5..10 "
             "(-5..5) [c] | static margin at 0.35 | min CD | build-up CD0 |",
             "|---|---|---|---|---|---|---|"]
    for k, r in rows.items():
        lines.append(f"| {k} | {r['CL_alpha']:.3f} ({r['CL_alpha_5']:.3f}) | {r['Cm_alpha']:+.4f} "
                     f"({r['Cm_alpha_5']:+.4f}) | {r['x_np']:.4f} ({r['x_np_5']:.4f}) | {r['x_np'] - XCG:+.4f} | "
                     f"{r['CD_min']:.4f} | {r['CD0_buildup']:.4f} |")
    lines += ["", "| alpha | " + " | ".join(f"{k} CL, CD, Cm" for k in curves) + " |",
              "|---|" + "---|" * len(curves)]
    for i, a in enumerate(ALPHAS):
        lines.append(f"| {a:g} | " + " | ".join(f"{c['CL'][i]:.3f}, {c['CD'][i]:.4f}, {c['Cm'][i]:+.4f}"
                                               for c in curves.values()) + " |")
    return "\n".join(lines)


def plot(curves, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), layout="constrained")
    for k, c in curves.items():
        if k != "HIFI" and "M 0.4" not in k:
            continue
        style = {"color": "k", "lw": 2} if k == "HIFI" else {"ls": "-" if k.startswith("body") else "--"}
        for ax, name in zip(axes, ("CL", "CD", "Cm")):
            ax.plot(ALPHAS, c[name], label="HIFI tables (LEF 0)" if k == "HIFI" else f"parent, {k}", **style)
    for ax, name in zip(axes, ("CL", "CD", "Cm")):
        ax.set_xlabel("alpha [deg]")
        ax.set_ylabel(name + (" (about 0.35 c)" if name == "Cm" else ""))
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize="small")
    fig.suptitle("F-16 parent (500 panels, separation on) with and without the fuselage vs HIFI, LEF 0")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join("docs", "figures")
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 500
    os.makedirs(out, exist_ok=True)
    rows, curves = figures(n)
    text = table(rows, curves)
    print(text)
    with open(os.path.join(out, "parent_body_table.md"), "w") as f:
        f.write(text + "\n")
    plot(curves, os.path.join(out, "parent_body_coefficients.png"))


if __name__ == "__main__":
    main()
