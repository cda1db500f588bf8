"""The parent's front door (issue 14): memory before the mesh, timing with the set-up, the
advice on running out of memory, unknown mesh keys, ``FILE: KEY:`` errors, help, output
paths, ``parent validate``'s exit code and table, the run plot and the hysteresis arrows.

The command line through a subprocess where the process is what is tested (exit code,
the one-line error, help, where outputs land); in-process otherwise, on small meshes
(the compiled kernels are the other parent tests' own).
"""

import functools
import importlib.util
import inspect
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from fightersim import parent
from fightersim.cli import parent as cli
from fightersim.errors import SimulationError
from fightersim.uvlm import memory
from fightersim.uvlm import validation as V

RECT = "mesh: {type: rectangular, span: 6.0, n_chord: 2, n_span: 4}\n"
STEADY = "motion: {steady: {speed: 10, alpha_deg: 5}}\n"
TIME = "dt: 0.02\nt_final: 0.04\n"
ERROR_LINE = re.compile(r"^fightersim: error: (?P<file>[^:]+\.yaml): (?P<key>[\w.\-/, ]+): .+\n$")


def _cli(args, cwd, timeout=300):
    return subprocess.run([sys.executable, "-m", "fightersim.cli.main", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=timeout, check=False)


def _main(argv):
    from fightersim.cli.main import main

    return main(argv)


@pytest.fixture(autouse=True)
def _in_tmp(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # outputs land in the current directory: never the repository's


def _write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


# ------------------------------------------------------------------ memory before the mesh
def test_a_lattice_beyond_memory_is_refused_before_the_mesh_is_built(tmp_path, capsys, monkeypatch):
    from fightersim.aircraft.f16.parent import configuration

    @functools.wraps(configuration.f16_configuration)  # the same signature: the keys are checked on it
    def not_built(*a, **k):
        pytest.fail("built the mesh")

    monkeypatch.setattr(configuration, "f16_configuration", not_built)
    monkeypatch.setattr(memory, "available_memory", lambda: 24_000_000_000)
    p = _write(tmp_path / "big.yaml", "mesh: {type: f16, n_panels: 100000}\n" + STEADY + TIME)
    assert _main(["parent", "run", str(p)]) == 2
    err = capsys.readouterr().err
    assert ERROR_LINE.match(err) and ERROR_LINE.match(err)["key"] == "mesh", err
    # the estimate, the machine's memory and what to do, with the figures: 56 B x 1e10 pairs
    assert "100000 panels need about 560 GB" in err and "24 GB available" in err, err
    fit = int((24e9 / memory.LATTICE_BYTES_PER_PAIR) ** 0.5)
    assert f"use fewer panels: at most about {fit} fit (mesh.n_panels <= {fit})" in err, err
    assert not list(tmp_path.glob("*.h5"))


def test_memory_refusal_through_the_process(tmp_path):
    # the real machine's memory: 1e6 panels need 56 TB, beyond any; refused in start-up time
    _write(tmp_path / "huge.yaml", "mesh: {type: rectangular, n_chord: 100, n_span: 10000}\n" + STEADY + TIME)
    r = _cli(["parent", "run", "huge.yaml"], tmp_path)
    assert r.returncode == 2 and ERROR_LINE.match(r.stderr), r.stderr
    assert "1000000 panels need about 56 TB" in r.stderr, r.stderr
    assert "(mesh.n_chord x mesh.n_span <= " in r.stderr and "Traceback" not in r.stderr


def test_a_lattice_past_half_the_memory_runs_with_a_warning(tmp_path, capsys, monkeypatch):
    need = memory.lattice_bytes(8)
    monkeypatch.setattr(memory, "available_memory", lambda: int(1.5 * need))
    p = _write(tmp_path / "s.yaml", RECT + STEADY + TIME)
    assert _main(["parent", "run", str(p), "--json"]) == 0
    cap = capsys.readouterr()
    warn = [ln for ln in cap.err.splitlines() if ln.startswith("fightersim: warning: ")]
    assert len(warn) == 1 and f"s.yaml: mesh: about 8 panels need about {memory.format_bytes(need)}" in warn[0]
    assert "fewer panels (mesh.n_chord x mesh.n_span) use less" in warn[0]
    summary = json.loads(cap.out)
    assert summary["warnings"] == [warn[0][len("fightersim: warning: "):]]
    assert summary["memory_estimate_bytes"] == need == 56 * 8 ** 2


def test_the_solver_refuses_its_exact_lattice_and_run_histories(monkeypatch):
    mesh = parent.rectangular_wing(n_chord=2, n_span=4)
    monkeypatch.setattr(memory, "available_memory", lambda: memory.lattice_bytes(8) - 1)
    with pytest.raises(SimulationError, match=r"8 panels need about 3\.58 kB .* use fewer panels: at most about 7 "):
        parent.UVLM(mesh)
    monkeypatch.setattr(memory, "available_memory", lambda: 10 ** 12)
    s = parent.UVLM(mesh)
    assert s.memory_estimate == 56 * 64
    # 1e6 steps x (8 panels + 4 strips + 41) x 8 bytes = 424 MB of histories
    monkeypatch.setattr(memory, "available_memory", lambda: 100_000_000)
    with pytest.raises(SimulationError, match=r"1000001 steps on 8 panels need about 424 MB .* ask for fewer steps"):
        s.run(parent.Motion.steady(10.0, 5.0), dt=1e-6, t_final=1.0)


def test_memory_error_advice_fits_the_stage(tmp_path, capsys, monkeypatch):
    from fightersim.uvlm import solver

    p = _write(tmp_path / "s.yaml", RECT + STEADY + TIME)

    def oom(*a, **k):
        raise MemoryError

    # set-up: the influence matrix -> fewer panels (never "fewer steps")
    monkeypatch.setattr(solver, "BoundLattice", oom)
    assert _main(["parent", "run", str(p)]) == 2
    err = capsys.readouterr().err
    assert ERROR_LINE.match(err)["key"] == "mesh" and "use fewer panels" in err and "steps" not in err, err
    monkeypatch.undo()
    monkeypatch.chdir(tmp_path)
    # the time loop -> fewer steps
    monkeypatch.setattr(solver.UVLM, "step", oom)
    assert _main(["parent", "run", str(p)]) == 2
    err = capsys.readouterr().err
    assert ERROR_LINE.match(err)["key"] == "t_final" and "out of memory during the run stage; ask for fewer steps" \
        in err, err


# ------------------------------------------------------------------ keys, errors, help
@pytest.mark.parametrize("mesh, match", [
    ("{type: f16, n_panel: 100}", "mesh: n_panel is not known (type f16); accepted: n_panels, lex, forebody, body, body_data, type"),
    ("{type: rectangular, n_chords: 2}", ("mesh: n_chords is not known (type rectangular); accepted: span, chord, "
                                          "n_chord, n_span, ref_point, spacing, type")),
    ("{type: blimp}", "mesh.type: 'blimp' is not known; accepted: f16, rectangular, elliptic, swept"),
])
def test_unknown_mesh_keys_name_the_accepted_ones(tmp_path, capsys, mesh, match):
    p = _write(tmp_path / "s.yaml", f"mesh: {mesh}\n" + STEADY + TIME)
    assert _main(["parent", "run", str(p)]) == 2
    err = capsys.readouterr().err
    assert ERROR_LINE.match(err) and f"s.yaml: {match}\n" in err, err


def test_errors_are_one_line_file_key_exit_2_through_the_process(tmp_path):
    _write(tmp_path / "s.yaml", "mesh: {type: f16, n_panel: 100}\n" + STEADY + TIME)
    r = _cli(["parent", "run", "s.yaml"], tmp_path)
    assert r.returncode == 2 and r.stdout == "", r
    assert r.stderr == ("fightersim: error: s.yaml: mesh: n_panel is not known (type f16); accepted: n_panels, lex, "
                        "forebody, body, body_data, type\n")
    # the same form as fightersim run's, for a file that is not there
    r = _cli(["parent", "run", "nothere.yaml"], tmp_path)
    assert r.returncode == 2 and r.stderr == ("fightersim: error: nothere.yaml: cannot read the scenario file (No "
                                              "such file or directory)\n"), r.stderr


def test_parent_alone_prints_its_help(tmp_path):
    r = _cli(["parent"], tmp_path)
    assert r.returncode == 0 and "required" not in r.stdout + r.stderr, r
    assert r.stdout.startswith("usage: fightersim parent") and "run" in r.stdout and "validate" in r.stdout
    r = _cli(["parent", "run", "--help"], tmp_path)
    assert r.returncode == 0 and "relative to the current directory" in " ".join(r.stdout.split())


# ------------------------------------------------------------------ outputs and the report
def test_outputs_land_in_the_current_directory_and_the_report_counts_the_set_up(tmp_path):
    scen = _write(tmp_path / "scen" / "s.yaml", RECT + "solver: {wake_rows: 10}\n" + STEADY + TIME + "plot: s.png\n")
    work = tmp_path / "work"
    work.mkdir()
    r = _cli(["parent", "run", str(scen)], work)
    assert r.returncode == 0, r.stderr
    assert (work / "s.h5").is_file() and (work / "s.png").is_file()
    assert not (tmp_path / "scen" / "s.h5").exists() and not (tmp_path / "scen" / "s.png").exists()
    timing, wrote, final = r.stdout.splitlines()
    m = re.match(r"3 steps on 8 panels: set-up (\S+) s \(mesh (\S+) s, influence matrix and LU (\S+) s\), run (\S+) s "
                 r"\(time loop (\S+) s: (\S+) ms/step\), outputs (\S+) s; total (\S+) s \((\S+) s since the process "
                 r"started\)$", timing)
    assert m, timing
    setup, mesh, lattice, run, loop, per_step, out, total, process = map(float, m.groups())
    assert process >= total  # the start-up (Python, imports) the run's own clock cannot see
    # the set-up counted (issue 14: 3.5 min left out of "21 steps ... in 13.0 s"), and everything in the total
    # (to the 3 significant digits printed)
    assert setup == pytest.approx(mesh + lattice, rel=1e-2, abs=2e-3)
    assert total >= (setup + run + out) * (1 - 1e-2) - 5e-3
    assert loop <= run and per_step == pytest.approx(1e3 * loop / 3, rel=0.05, abs=0.01)
    assert wrote == "wrote s.h5, s.png"
    # wind-axis forces and body-axis moments once each: no CY beside Cy; round-off prints as 0
    assert re.fullmatch(r"final \(t = 0\.04 s\): CL \S+  CD \S+  CY 0 \(wind axes\); Cl 0  Cm \S+  Cn 0 "
                        r"\(body axes, about the reference point\)", final), final
    assert "Cy" not in final and "Cx" not in final


def test_dash_o_moves_every_output(tmp_path, capsys):
    p = _write(tmp_path / "scen" / "s.yaml",
               RECT + STEADY + TIME + "output: runs/r.h5\nplot: /elsewhere/p.png\nvtu: v\nvtu_every: 1\n")
    assert _main(["parent", "run", str(p), "-o", "out", "--json"]) == 0
    s = json.loads(capsys.readouterr().out)
    out = tmp_path / "out"
    # every output in -o by its name: the snapshot file, the plot and the VTU series
    assert (out / "r.h5").is_file() and (out / "p.png").is_file() and (out / "v").is_dir()
    assert s["files"][0] == str(Path("out", "r.h5")) and s["files"][-1] == str(Path("out", "p.png"))
    assert sorted(x.name for x in tmp_path.iterdir()) == ["out", "scen"]
    # a file name given as -o is not silently made a folder
    assert _main(["parent", "run", str(p), "-o", "x.h5"]) == 2
    err = capsys.readouterr().err
    assert "-o/--output: 'x.h5' looks like a file name; -o is the output folder" in err and not (tmp_path / "x.h5").exists()


# ------------------------------------------------------------------ validate
def _checks(extra_fail: bool):
    rows = [V.Check("helmbold elliptic AR8", "CL_alpha [1/rad]", 4.84, 4.906, 0.03),
            V.Check("theodorsen plunge k=0.5 AR1000", "|CL|/(CLa amp) (norm.)", 0.607, 0.606, 0.05),
            V.Check("f16 vs HIFI", "Cm_alpha (-5..5 deg, LEF 0) [1/rad]", -0.052, 0.148, 0.10),
            V.Check("f16 vs HIFI", "alpha at CL_max [deg] (LEF 0)", 38.0, 35.0, 5.0, "abs")]
    if extra_fail:
        rows.append(V.Check("wagner AR1000", "CL/CLss at s=4 (worst)", 0.9, 0.76, 0.05))
    return rows


@pytest.mark.parametrize("extra_fail", [False, True])
def test_validate_exits_0_on_the_known_gaps_alone(monkeypatch, capsys, extra_fail):
    from fightersim.aircraft.f16.parent import validation as f16v

    monkeypatch.setattr(V, "run_all", lambda quick=False: _checks(extra_fail)[:2] + _checks(extra_fail)[4:])
    monkeypatch.setattr(f16v, "validation_checks", lambda quick=False: _checks(extra_fail)[2:4])
    rc = _main(["parent", "validate", "--quick"])
    out = capsys.readouterr().out.splitlines()
    assert rc == (1 if extra_fail else 0)
    last = out[-1]
    assert "fails as documented (known gap: Cm_alpha)" in last
    assert ("1 unexpected failure: exit 1" in last) if extra_fail else last.endswith("no unexpected failure: exit 0")
    table = out[:-1]
    # columns aligned: every row's result starts under the header's "result", its figures end
    # under the header's figures; the known gap carries its reason
    col = table[0].index("result")
    assert all(row[col:col + 4] in ("pass", "FAIL") for row in table[2:]), "\n".join(table)
    end = table[0].index("measured") + len("measured")
    assert all(row[end - 1] != " " and row[end] == " " for row in table[2:]), "\n".join(table)
    gap = next(row for row in table if "Cm_alpha" in row)
    assert "FAIL  known gap: slender-body fuselage, about 20 % short" in gap


def test_the_known_gap_names_the_check_case_f16_makes():
    from fightersim.aircraft.f16.parent.validation import case_f16

    # the pair KNOWN_GAPS matches is the one the F-16 validation builds (its source, not a 15-s run)
    assert 'Check("f16 vs HIFI", "Cm_alpha (-5..5 deg, LEF 0) [1/rad]"' in inspect.getsource(case_f16)
    assert cli.known_gap("f16 vs HIFI", "Cm_alpha (-5..5 deg, LEF 0) [1/rad]")
    assert not cli.known_gap("f16 vs HIFI", "CL_alpha (-5..5 deg, LEF 0) [1/rad]")


# ------------------------------------------------------------------ the run plot
@pytest.fixture(scope="module")
def steady_result():
    s = parent.UVLM(parent.rectangular_wing(span=6.0, n_chord=2, n_span=4), wake_rows=10)
    return s.run(parent.Motion.steady(10.0, 5.0), dt=0.02, t_final=0.1)


def test_run_plot_shows_the_motion_and_no_round_off_signals(steady_result):
    import matplotlib.pyplot as plt

    fig = steady_result.plot()
    try:
        axes = fig.axes
        # the motion first: alpha to read the loads against, in degrees, named without the unit
        assert axes[0].get_ylabel() == "angle [deg]"
        assert [ln.get_label() for ln in axes[0].lines] == ["alpha"]
        assert np.allclose(axes[0].lines[0].get_ydata(), 5.0)
        labels = [ax.get_ylabel() for ax in axes[1:]]
        assert labels == ["CL", "CD", "Cm", "CY", "Cl", "Cn"] and not any("[deg]" in x for x in labels)
        for ax in axes[1:]:
            y = ax.lines[0].get_ydata()
            lo, hi = ax.get_ylim()
            if ax.get_ylabel() in ("CY", "Cl", "Cn"):  # a symmetric case: round-off
                assert np.max(np.abs(y)) < 1e-12 and (lo, hi) == (-0.01, 0.01)
                assert any(t.get_text().startswith("zero to round-off") for t in ax.texts)
            else:
                assert hi - lo > 10 * np.ptp(y) * 0.05 and not ax.texts
        # the title inside the figure (it clipped at the right edge)
        fig.canvas.draw()
        box = fig._suptitle.get_window_extent()
        assert box.x0 >= 0 and box.x1 <= fig.bbox.width and "8 panels, dt 0.02 s, 10-row prescribed wake" in \
            fig._suptitle.get_text()
    finally:
        plt.close(fig)


def test_run_plot_draws_every_channel_that_moves():
    import matplotlib.pyplot as plt

    mesh = parent.rectangular_wing(span=6.0, n_chord=2, n_span=4)
    t = np.linspace(0, 0.2, 11)
    mot = parent.Motion.from_arrays(t, speed=10.0 + t, alpha_deg=5.0 * t, q=0.1 + 0 * t)
    fig = parent.UVLM(mesh, wake_rows=10).run(mot, dt=0.02, t_final=0.2).plot(names=("CL",))
    try:
        assert [ax.get_ylabel() for ax in fig.axes] == ["angle [deg]", "rate [rad/s]", "speed [length/s]", "CL"]
        assert [ln.get_label() for ln in fig.axes[1].lines] == ["q"]  # p and r never move: left out
    finally:
        plt.close(fig)


def test_hysteresis_loops_carry_arrows_in_time_order():
    spec = importlib.util.spec_from_file_location(
        "f16_hysteresis_plot", Path(__file__).resolve().parents[2] / "examples" / "parent" / "f16_hysteresis_plot.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    th = np.linspace(0, 2 * np.pi, 80)
    x, y = 30 + 15 * np.sin(th), 1.4 + 0.3 * np.sin(th + 0.8)
    ax.plot(x, y)
    arrows = mod.loop_arrows(ax, x, y, n=6)
    try:
        assert len(arrows) == 6 and all(a.arrow_patch is not None for a in arrows)
        for a in arrows:  # each points from a sample to the next one in time
            (x0, y0), (x1, y1) = a.xyann, a.xy
            i = int(np.argmin(np.hypot(x - x0, y - y0)))
            assert (x1, y1) == (x[i + 1], y[i + 1])
        # both strokes: arrows pointing to larger and to smaller alpha
        dx = [a.xy[0] - a.xyann[0] for a in arrows]
        assert min(dx) < 0 < max(dx)
    finally:
        plt.close(fig)


@pytest.mark.parametrize("name", memory.__all__[1:])
def test_memory_functions_document_their_parameters(name, documented):
    f = getattr(memory, name)
    assert documented(inspect.getdoc(f)) == list(inspect.signature(f).parameters), name
