"""Virtual flight tests on a small parent: real trim, restart, the coupled closed loop (HIFI)."""

from __future__ import annotations

import numpy as np
import pytest

import fightersim as fs
from fightersim import vft
from fightersim.signals import inputs as sig
from fightersim.vft import figures

DT = vft.DEFAULT_DT


@pytest.fixture(scope="module")
def trimmed(hifi_data):
    f16 = fs.F16(aero="hifi", xcg=0.35, hifi_data=hifi_data)
    tp = vft.pre_trim(f16, mach=0.6, alt=10000.0)
    aero = vft.parent_aero(f16, tp.outputs["mach"], n_panels=120, attitude=(0.0, tp.x[4], 0.0))
    u = np.concatenate([tp.u[:4], [tp.outputs["lef_deg"]]])
    c, _, _ = vft.settle(aero, tp.x, u, DT, max_steps=600)
    aero.cd0 = vft.profile_drag([tp.outputs[k] for k in ("Cx", "Cy", "Cz", "Cl", "Cm", "Cn")], c, tp.x[1], tp.x[2])
    settled = aero.save_state()
    rt = vft.real_trim(f16, aero, tp, DT, start_state=settled)
    restart = vft.Restart(rt, aero.save_state(), "120 panels")
    return f16, tp, aero, restart, settled


def test_real_trim_meets_the_thresholds_and_is_an_equilibrium_of_the_settled_parent(trimmed):
    f16, tp, _, restart, _ = trimmed
    rt = restart.trim
    assert rt.residual.max_linear_g < vft.ACCEL_TOL_G
    assert rt.residual.max_angular < vft.RATE_TOL
    # the residual is recomputed from the solver's coefficients at the trim, not taken from the trim
    check = vft.SteadyAccelerations(f16).evaluate(rt.x, rt.u, rt.coefficients)
    assert check.max_linear_g < vft.ACCEL_TOL_G and check.max_angular < vft.RATE_TOL
    assert abs(rt.outputs["nz"] - 1.0) < 2e-3  # level flight carries the weight
    changes = rt.changes()
    assert set(changes) >= {"alpha_deg", "elevator_deg", "throttle", "lef_deg", "thrust_lbf"}
    # the flap sits on the FLCS's steady schedule at the real trim's alpha
    assert rt.lef_deg == pytest.approx(f16.lef_schedule(rt.x), abs=1e-9)
    assert changes["alpha_deg"][0] == pytest.approx(np.degrees(tp.x[1]))


def test_hands_off_from_the_restart_builds_no_rates(trimmed):
    f16, _, aero, restart, _ = trimmed
    check = vft.verify_restart(f16, restart, aero, t_final=0.5)
    assert check["max_rate"] < 1e-4
    assert check["max_dnz"] < 1e-3


def test_two_flights_from_the_restart_are_bit_identical_and_survive_save_and_load(trimmed, tmp_path):
    f16, _, aero, restart, _ = trimmed
    inputs = {"pitch_stick": sig.doublet(0.2, start=0.1, width=0.2)}
    a = vft.fly_restart(f16, restart, aero, inputs=inputs, t_final=0.5)
    b = vft.fly_restart(f16, restart, aero, inputs=inputs, t_final=0.5)
    loaded = vft.Restart.load(restart.save(tmp_path / "restart.pkl"))
    c = vft.fly_restart(f16, loaded, aero, inputs=inputs, t_final=0.5)
    for ch in ("alpha", "q", "nz", "elevator_deg", "lef_deg", "vt"):
        assert np.array_equal(a[ch], b[ch]), ch
        assert np.array_equal(a[ch], c[ch]), ch
    assert np.ptp(a["q"]) > 1e-3  # the doublet moved the aircraft


def test_the_coupled_loop_flies_the_flcs_on_the_flow_solver_and_moves_the_flaps(trimmed):
    f16, _, aero, restart, _ = trimmed
    th = vft.fly_restart(f16, restart, aero, inputs={"pitch_stick": sig.step(0.3, start=0.05)}, t_final=1.0)
    n = th.t.size
    assert th.status == "completed" and th.meta["lef"] == "commanded"
    assert th.meta["flow_steps"] >= n - 1  # one flow-solver step per plant step
    assert np.ptp(th["lef_deg"]) > 0.5  # the FLCS's flap law follows the alpha the parent gives
    assert np.ptp(th["ctl_elevator_deg"]) > 0.5
    assert th["nz"].max() > 1.3
    m = aero.last_motion
    assert m.matrix.shape == (8, 15) and m.names[0] == "body"
    k = m.names.index("lef_left")
    rel = m.rotation(0).T @ m.rotation(k)  # the flap grid turned about its hinge by the flap angle
    assert np.degrees(np.arccos(np.clip((np.trace(rel) - 1) / 2, -1, 1))) == pytest.approx(th["lef_deg"][-1], abs=0.2)


def test_a_trim_that_cannot_converge_reports_its_residual(trimmed):
    f16, tp, aero, _, settled = trimmed
    with pytest.raises(fs.TrimError, match=r"body accelerations .* g \(accepted below 0\.001 g\)") as info:
        vft.real_trim(f16, aero, tp, DT, max_iter=0, start_state=settled)
    assert info.value.best is not None and info.value.cost > 1.0


def test_the_papers_kind_of_figures_are_written(trimmed, tmp_path):
    f16, tp, aero, restart, _ = trimmed
    inputs = {"pedal": sig.doublet(0.3, start=0.1, width=0.2)}
    th_p = vft.fly_restart(f16, restart, aero, inputs=inputs, t_final=0.5)
    th_t = vft.fly_tables(f16, tp, inputs=inputs, t_final=0.5)
    cmp = fs.metrics.compare(vft.coefficient_history(th_t, f16, ["CY", "Cn"]),
                             vft.coefficient_history(th_p, f16, ["CY", "Cn"]), labels=("HIFI tables", "parent"))
    paths = [figures.plot_inputs(th_p, th_t, tmp_path / "in.png", "yaw"),
             figures.plot_response(th_p, th_t, tmp_path / "resp.png", "yaw"),
             figures.save_comparison_plot(cmp, tmp_path / "cmp.png", "yaw")]
    for p in paths:
        assert p.is_file() and p.read_bytes()[:4] == b"\x89PNG"
