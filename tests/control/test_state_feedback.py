"""LQR / LQI: designs, closed-loop linearization against python-control, flights, bad input."""

from __future__ import annotations

import math
import warnings

import control
import numpy as np
import pytest

import fightersim as fs
from fightersim.analysis.linearize import LinearModel


@pytest.fixture(scope="module")
def ideal_lofi():
    f16 = fs.F16(xcg=0.35).set_actuators(ideal=True)
    tp = fs.trim(f16, vt=500.0, alt=10000.0)
    return f16, tp, fs.linearize(f16, tp)


@pytest.fixture(scope="module")
def relaxed_lofi():
    """The relaxed-stability airframe with its real actuators and the all-axes LQI design: the
    composition the snapshot test and the README fly too (each distinct composition costs a
    numba compile; the half-limit and anti-windup checks below reuse this one)."""
    f16 = fs.F16(xcg=0.35)
    tp = fs.trim(f16, vt=500.0, alt=10000.0)
    return f16, tp, fs.linearize(f16, tp)


def _match(ev, ref) -> float:
    """Largest relative distance from each reference eigenvalue to the nearest of ``ev``."""
    return max(min(abs(e - r) / max(abs(r), 1e-9) for e in ev) for r in ref)


def _lqi_augmented(A, B, ctl, names, T=None):
    nz = len(ctl.integrated)
    C = np.zeros((nz, A.shape[0]))
    for i, s in enumerate(ctl.integrated):
        C[i, names.index(s)] = 1.0
    if T is None:
        return np.block([[A - B @ ctl.gain, -B @ ctl.integral_gain], [C, np.zeros((nz, nz))]])
    return np.block([[A - B @ ctl.gain, -B @ ctl.integral_gain], [T * C, np.eye(nz)]])


def test_lqr_closed_loop_equals_a_minus_b_k(ideal_lofi):
    f16, tp, lin = ideal_lofi
    ctl = fs.control.lqr(lin)
    assert ctl.gain.shape == (len(lin.input_names), len(lin.state_names))
    cl = fs.linearize(f16, tp, controller=ctl)
    assert cl.state_names == lin.state_names
    ref = np.linalg.eigvals(lin.A - lin.B @ ctl.gain)
    assert _match(cl.eigenvalues(), ref) < 1e-6
    # the bare airframe at xcg 0.35 has an unstable pole; the loop has none but the kinematic zeros
    assert np.max(lin.eigenvalues().real) > 0
    assert np.max(cl.eigenvalues().real) < 1e-8


def test_lqi_closed_loop_is_the_augmented_system(ideal_lofi):
    f16, tp, lin = ideal_lofi
    ctl = fs.control.lqi(lin)
    assert ctl.integrated == ("vt", "theta", "beta", "phi")
    cl = fs.linearize(f16, tp, controller=ctl)
    assert cl.state_names[-4:] == ("lqi.int_vt", "lqi.int_theta", "lqi.int_beta", "lqi.int_phi")
    ref = np.linalg.eigvals(_lqi_augmented(lin.A, lin.B, ctl, list(lin.state_names)))
    assert _match(cl.eigenvalues(), ref) < 1e-6


@pytest.mark.parametrize("kind", ["lqr", "lqi"])
def test_sampled_data_loop_at_64_hz(ideal_lofi, kind):
    f16, tp, lin = ideal_lofi
    ctl = getattr(fs.control, kind)(lin, rate_hz=64.0)
    cl = fs.linearize(f16, tp, controller=ctl)
    T = 1.0 / 64.0
    assert cl.dt == pytest.approx(T)
    sysd = control.c2d(control.ss(lin.A, lin.B, np.eye(lin.n_states), 0), T, "zoh")
    if kind == "lqr":
        ref = np.linalg.eigvals(sysd.A - sysd.B @ ctl.gain)
    else:
        ref = np.linalg.eigvals(_lqi_augmented(sysd.A, sysd.B, ctl, list(lin.state_names), T))
    assert _match(cl.eigenvalues(), ref) < 1e-6
    assert np.max(np.abs(cl.eigenvalues())) <= 1.0 + 1e-9  # inside the unit circle (kinematic ones on it)
    assert cl.to_control().dt == pytest.approx(T)


def test_lqi_returns_the_relaxed_stability_airframe_to_trim():
    f16 = fs.F16(xcg=0.35)  # real actuators: lag, position and rate limits
    tp = fs.trim(f16, vt=500.0, alt=10000.0)
    ctl = fs.control.lqi(fs.linearize(f16, tp), rate_hz=64.0)
    th = fs.simulate(f16, tp, t_final=30.0, dt=1 / 120, controller=ctl,
                     inputs={"elevator_deg": fs.inputs.doublet(2.0, start=1.0, width=0.5)},
                     open_loop={"elevator_deg": (0.0, 2.0)})
    assert th.completed
    # open loop during the doublet: the command is the trim plus the input, exactly
    during = (th.t > 1.0) & (th.t < 1.5)
    assert np.allclose(th["elevator_cmd_deg"][during], tp.u[1] + 2.0)
    assert abs(th["vt"][-1] - tp.x[0]) < 1.0 and abs(th["alpha_deg"][-1] - tp.alpha_deg) < 0.1
    # the same doublet with no controller diverges (unstable short-period root)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fs.SimulationWarning)
        bare = fs.simulate(f16, tp, t_final=30.0, inputs={"elevator_deg": fs.inputs.doublet(2.0, start=1.0, width=0.5)})
    assert not bare.completed or np.max(np.abs(bare["alpha_deg"] - tp.alpha_deg)) > 5.0


def test_half_limits_keep_commands_in_half_the_travel(relaxed_lofi):
    f16, tp, lin = relaxed_lofi
    assert fs.control.lqr(lin, limits="half", aircraft=f16).surface_limits["elevator_deg"] == (-12.5, 12.5)
    # flown with the LQI law: the limits are the same code for both laws, and so is the composition
    ctl = fs.control.lqi(lin, limits="half", aircraft=f16)
    assert ctl.surface_limits["elevator_deg"] == (-12.5, 12.5)
    x = tp.x.copy()
    x[7] = 0.5  # a large pitch-rate upset: the law asks for a full deflection
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fs.SimulationWarning)
        th = fs.simulate(f16, (x, tp.u), t_final=0.5, controller=ctl)
    assert np.max(np.abs(th["ctl_elevator_deg"])) <= 12.5 + 1e-12
    assert np.max(np.abs(th["ctl_elevator_deg"])) == pytest.approx(12.5)


def _model(A, B, states, inputs):
    n, m = len(states), len(inputs)
    return LinearModel(A=np.asarray(A, float), B=np.asarray(B, float), C=np.eye(n), D=np.zeros((n, m)),
                       state_names=tuple(states), input_names=tuple(inputs), output_names=tuple(states),
                       x0=np.zeros(n), u0=np.zeros(m))


@pytest.mark.parametrize("kwargs, match", [
    ({"Q": {"vt": -1.0}}, "positive semi-definite"),
    ({"Q": {"gamma": 1.0}}, "'gamma' is not a design state"),
    ({"R": {"elevator_deg": 0.0}}, "R must be positive definite"),
    ({"Q": np.eye(3)}, "ambiguous"),
    ({"reference": {"speed": 500.0}}, "reference state 'speed'"),
    ({"rate_hz": 0.0}, "rate_hz=0.0 is invalid"),
    ({"axes": "vertical"}, "axis 'vertical'"),
    ({"limits": "quarter"}, "limits='quarter'"),
    ({"limits": "half"}, "needs aircraft="),
])
def test_bad_designs_are_refused(ideal_lofi, kwargs, match):
    with pytest.raises(fs.InputError, match=match):
        fs.control.lqr(ideal_lofi[2], **kwargs)


def test_wrong_shape_matrix_weight(ideal_lofi):
    with pytest.raises(fs.InputError, match=r"Q has shape \(3, 3\)"):
        fs.control.lqr(ideal_lofi[2], Q=np.eye(3), axes="lateral")


def test_unstabilizable_design_is_refused():
    # an unstable lateral mode the inputs cannot reach
    lin = _model(np.diag([0.5, -1.0, -2.0, -1.0]), [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.0, 0.0]],
                 ("beta", "p", "r", "phi"), ("aileron_deg", "rudder_deg"))
    with pytest.raises(fs.InputError, match="not stabilizable"):
        fs.control.lqr(lin, axes="lateral")


def test_rates_and_windows_that_do_not_fit(ideal_lofi):
    f16, tp, lin = ideal_lofi
    fast = fs.control.lqr(lin, rate_hz=240.0)
    with pytest.raises(fs.InputError, match=r"rate_hz=240 is faster than the plant step"):
        fs.simulate(f16, tp, t_final=1.0, dt=1 / 120, controller=fast)
    ctl = fs.control.lqr(lin)
    with pytest.raises(fs.InputError, match="open_loop key 'flap'"):
        fs.simulate(f16, tp, t_final=1.0, controller=ctl, open_loop={"flap": (0.0, 1.0)})
    with pytest.raises(fs.InputError, match=r"t_start <= t_end"):
        fs.simulate(f16, tp, t_final=1.0, controller=ctl, open_loop={"elevator_deg": (2.0, 1.0)})
    with pytest.raises(fs.InputError, match="needs a controller"):
        fs.simulate(f16, tp, t_final=1.0, open_loop={"elevator_deg": (0.0, 1.0)})


def test_bryson_defaults_are_documented(ideal_lofi):
    ctl = fs.control.lqr(ideal_lofi[2], axes="longitudinal")
    Q = ctl.designs["longitudinal"]["Q"]
    assert Q[0, 0] == pytest.approx(1.0 / fs.control.BRYSON_STATE["vt"] ** 2)
    assert Q[1, 1] == pytest.approx(1.0 / math.radians(2.0) ** 2)
    assert set(ctl.driven) == {"throttle", "elevator_deg"}


def test_half_limits_also_bound_an_injected_open_loop_input(relaxed_lofi):
    f16, tp, lin = relaxed_lofi
    ctl = fs.control.lqi(lin, limits="half", aircraft=f16)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fs.SimulationWarning)
        th = fs.simulate(f16, tp, t_final=1.5, controller=ctl, open_loop={"elevator_deg": (0.0, 1.3)},
                         inputs={"elevator_deg": fs.inputs.pulse(-20.0, start=1.0, width=0.3)})
    assert np.min(th["elevator_cmd_deg"]) == pytest.approx(-12.5)
    assert np.min(th["elevator_deg"]) >= -12.5 - 1e-9  # the surface (an actuator lag) follows inside it
    assert np.min(th["elevator_deg"]) < -10.0
    assert th.units["ctl_elevator_deg"] == "deg"


def test_integrators_hold_while_a_command_saturates():
    # a speed error the throttle cannot close (a climb at full throttle is beyond reach): with
    # anti-windup the speed integrator stops growing while the throttle is at its stop.  All
    # axes: the law with anti-windup is then the composition other tests compile already
    f16 = fs.F16(xcg=0.30)
    tp = fs.trim(f16, vt=500.0, alt=10000.0)
    lin = fs.linearize(f16, tp)
    held = fs.control.lqi(lin, reference={"vt": 600.0})
    free = fs.control.lqi(lin, reference={"vt": 600.0}, anti_windup=False)
    a = fs.simulate(f16, tp, t_final=2.0, controller=held)
    b = fs.simulate(f16, tp, t_final=2.0, controller=free)
    assert a.completed and b.completed
    assert np.all(b["ctl_throttle"] > 1.0)  # the throttle is asked beyond its stop throughout
    assert abs(a.snapshot.states["lqi.int_vt"]) < 1e-9 < abs(b.snapshot.states["lqi.int_vt"])


def test_a_design_on_a_model_with_actuator_states_is_refused(ideal_lofi):
    f16, tp, _ = ideal_lofi
    with pytest.raises(fs.InputError, match="carries actuator states"):
        fs.control.lqr(fs.linearize(f16, tp, actuators=True))
