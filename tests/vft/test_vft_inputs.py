"""Virtual flight tests: bad input is refused with a message naming what was wrong."""

from __future__ import annotations

import numpy as np
import pytest

import fightersim as fs
from fightersim import vft
from fightersim.cli.main import main


def test_unknown_maneuver_names_the_accepted_ones():
    with pytest.raises(fs.InputError, match=r"'loop' is not a maneuver of the study; accepted: pitch_doublet"):
        vft.study_maneuver("loop")


def test_the_study_maneuvers_fly_about_forty_seconds():
    total = sum(vft.study_maneuver(n).t_final for n in vft.STUDY_MANEUVERS)
    assert 35.0 <= total <= 45.0


def test_steady_accelerations_refuse_bad_shapes_and_match_the_tables():
    f16 = fs.F16(aero="lofi")
    acc = vft.SteadyAccelerations(f16)
    with pytest.raises(fs.InputError, match="coefficients"):
        acc.evaluate(np.zeros(13), [0.5, 0, 0, 0], [0.0] * 5)
    tp = fs.trim(f16, vt=500.0, alt=10000.0)
    out = tp.outputs
    res = acc.evaluate(tp.x, tp.u, [out[k] for k in ("Cx", "Cy", "Cz", "Cl", "Cm", "Cn")])
    assert res.max_linear_g < 1e-9 and res.max_angular < 1e-9  # the tables' own trim is an equilibrium
    kicked = acc.evaluate(tp.x, tp.u, [out["Cx"], out["Cy"], out["Cz"] - 0.01, out["Cl"], out["Cm"], out["Cn"]])
    qbar_s_over_w = out["qbar"] * f16.wing_area / (f16.mass * vft.accelerations.G0)
    assert kicked.linear_g[2] == pytest.approx(-0.01 * qbar_s_over_w, rel=0.01)  # w_dot = qbar S dCz / m, Cz down


def test_restart_load_refuses_other_files(tmp_path):
    p = tmp_path / "x.pkl"
    p.write_bytes(b"not a pickle")
    with pytest.raises(fs.DataError, match="not a virtual-flight-test restart"):
        vft.Restart.load(p)
    with pytest.raises(fs.DataError, match="cannot read"):
        vft.Restart.load(tmp_path / "missing.pkl")


def test_published_figures_path_must_exist(tmp_path):
    with pytest.raises(fs.InputError, match="no such file"):
        vft.load_published(tmp_path / "none.json")


def test_cli_refuses_a_mesh_too_small(capsys):
    assert main(["vft", "--panels", "50", "--out", "unused"]) == 2
    assert "--panels 50" in capsys.readouterr().err


def test_flow_solver_aero_attitude_and_restart_of_a_small_wing():
    from fightersim import parent
    from fightersim.uvlm.flow_solver import UVLMFlowSolver

    flow = UVLMFlowSolver(parent.UVLM(parent.rectangular_wing(n_chord=2, n_span=4), wake_rows=5))
    with pytest.raises(fs.InputError, match=r"\(phi, theta, psi\)"):
        fs.aero.FlowSolverAero(flow, attitude=(float("nan"), 0.0, 0.0))
    aero = fs.aero.FlowSolverAero(flow, attitude=(0.0, 0.1, 0.0))
    # the body z axis tilts back with the pitch: its north component is sin(theta)
    assert aero.kinematics.R[0, 2] == pytest.approx(np.sin(0.1))
    args = (0.01, 100.0, 0.05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    first = [aero(0.0, *args) for _ in range(3)]
    state = aero.save_state()
    a = [aero(0.0, *args) for _ in range(4)]
    aero.restore_state(state)
    b = [aero(0.0, *args) for _ in range(4)]
    assert a == b and first[0] != a[0]
    assert aero.last_motion.matrix.shape == (1, 15) and aero.steps == 7
