"""Public API contract, snapshot files and bad inputs."""

import json

import h5py
import numpy as np
import pytest

from fightersim.errors import InputError, SimulationError
from fightersim import parent
from fightersim.uvlm.snapshots import read_snapshots


def test_contract_snippet(tmp_path):
    mesh = parent.rectangular_wing(span=8.0, chord=1.0, n_chord=4, n_span=8)
    assert mesh.n_panels == 32
    mesh = parent.elliptic_wing(span=8.0, root_chord=1.2732, n_chord=4, n_span=8)
    solver = parent.UVLM(mesh, wake_rows=30, free_wake=False, separation=True, mach=0.0)
    motion = parent.Motion.steady(speed=100.0, alpha_deg=5.0)
    res = solver.run(motion, dt=0.01, t_final=0.2)
    assert res.t.shape == (21,)
    assert res.coefficients["CL"].shape == (21,)
    assert res.delta_cp.shape == (21, mesh.n_panels)
    res.write(str(tmp_path / "run.h5"))
    d = read_snapshots(str(tmp_path / "run.h5"))
    np.testing.assert_array_equal(d["delta_cp"], res.delta_cp)
    np.testing.assert_array_equal(d["coefficients"]["Cm"], res.coefficients["Cm"])
    assert d["settings"]["wake_rows"] == 30 and d["complete"]
    assert d["mesh"]["panel_corners"].shape == (mesh.n_panels, 4, 3)


def test_f16_snapshot_vtu_and_plot(tmp_path):
    mesh = parent.f16_configuration(n_panels=150)
    s = parent.UVLM(mesh, wake_rows=10)
    t = np.linspace(0, 0.2, 21)
    mot = parent.Motion.from_arrays(t, speed=500.0, alpha_deg=5.0 + 2 * t, elevator_deg=-5 * t, rudder_deg=5 * t)
    res = s.run(mot, dt=0.02, t_final=0.2, snapshot_path=str(tmp_path / "f16.h5"), flush_every=3)
    with h5py.File(tmp_path / "f16.h5") as f:
        assert f["delta_cp"].shape == (11, mesh.n_panels)
        assert f.attrs["complete"]
        assert "stab_left" in f["deflections"]
        assert json.loads(f.attrs["settings"])["mesh"] == "f16"
        np.testing.assert_allclose(f["deflections/stab_left"][-1], -1.0)
    files = res.write_vtu(str(tmp_path / "vtu"), every=5)
    # the lattice's 3 steps and series.pvd, then the fuselage's (body_step_*.vtu, body_series.pvd)
    assert files[3].endswith("series.pvd") and files[-1].endswith("body_series.pvd") and len(files) == 8
    import meshio

    m = meshio.read(files[0])
    assert m.cell_data["delta_cp"][0].shape == (mesh.n_panels,)
    res.plot(str(tmp_path / "c.png"))
    assert (tmp_path / "c.png").stat().st_size > 1000


def test_wake_spacing_error():
    s = parent.UVLM(parent.rectangular_wing(n_chord=2, n_span=4))
    with pytest.raises(InputError, match="too large for the wake spacing"):
        s.run(parent.Motion.steady(100.0, 5.0), dt=0.5, t_final=1.0)


def test_surface_limits():
    s = parent.UVLM(parent.f16_configuration(150), wake_rows=5)
    with pytest.raises(InputError, match="stab_left.*limits"):
        s.run(parent.Motion.steady(500.0, 5.0, elevator_deg=30.0), dt=0.02, t_final=0.1)
    t = np.linspace(0, 1, 101)
    with pytest.raises(InputError, match="rate limit"):
        s.run(parent.Motion.from_arrays(t, speed=500.0, rudder_deg=np.where(t > 0.5, 20.0, 0.0)), dt=0.02,
              t_final=1.0)
    with pytest.raises(InputError, match="unknown"):
        s.run(parent.Motion.steady(500.0, 5.0, canard_deg=1.0), dt=0.02, t_final=0.1)


def test_nan_in_motion_file(tmp_path):
    p = tmp_path / "m.csv"
    p.write_text("t,speed,alpha_deg\n0,100,1\n1,100,nan\n2,100,3\n")
    with pytest.raises(InputError, match="alpha_deg.*row 3"):
        parent.Motion.from_file(p)
    with pytest.raises(InputError, match="non-finite"):
        parent.Motion.from_arrays([0.0, 1.0], speed=100.0, alpha_deg=[0.0, np.inf])


def test_mach_and_option_errors():
    m = parent.rectangular_wing(n_chord=2, n_span=4)
    with pytest.raises(InputError, match="mach"):
        parent.UVLM(m, mach=0.9)
    with pytest.raises(InputError, match="wake_rows"):
        parent.UVLM(m, wake_rows=0)


def test_prandtl_glauert_goethert():
    m = parent.rectangular_wing(span=8.0, chord=1.0, n_chord=4, n_span=16)
    cl0 = parent.UVLM(m).steady(2.0).coefficients["CL"]
    cl6 = parent.UVLM(m, mach=0.6).steady(2.0).coefficients["CL"]
    # Goethert: the compressible AR-8 wing behaves like an incompressible AR 6.4 wing / beta
    mb = parent.rectangular_wing(span=8.0 * 0.8, chord=1.0, n_chord=4, n_span=16)
    ref = parent.UVLM(mb).steady(2.0).coefficients["CL"] / 0.8
    assert cl6 == pytest.approx(ref, rel=0.01)
    assert cl6 > cl0


@pytest.mark.filterwarnings("ignore::RuntimeWarning")  # the run is made to blow up
def test_non_finite_run_keeps_snapshots(tmp_path):
    m = parent.rectangular_wing(n_chord=2, n_span=4)
    s = parent.UVLM(m, wake_rows=5)
    t = np.linspace(0.0, 1.0, 11)
    # a speed that collapses to ~0 makes the pressure coefficient overflow to inf
    mot = parent.Motion.from_arrays(t, speed=np.where(t < 0.45, 5.0, 1e-300), alpha_deg=3.0)
    path = str(tmp_path / "bad.h5")
    with pytest.raises(SimulationError, match="non-finite") as e:
        s.run(mot, dt=0.1, t_final=1.0, snapshot_path=path)
    n = e.value.result.n_steps
    assert 0 < n < 11
    d = read_snapshots(path)
    assert d["t"].shape == (n,) and not d["complete"]
    assert np.all(np.isfinite(d["delta_cp"]))


def test_save_restore_state_reproduces():
    m = parent.rectangular_wing(n_chord=2, n_span=6)
    s = parent.UVLM(m, wake_rows=8)
    vals = {"speed": 10.0, "alpha_deg": 4.0, "beta_deg": 0.0, "p": 0.0, "q": 0.0, "r": 0.0}
    for _ in range(5):
        s.step(vals, 0.05)
    st = s.save_state()
    a = [s.step(vals, 0.05)[0]["CL"] for _ in range(3)]
    s.restore_state(st)
    b = [s.step(vals, 0.05)[0]["CL"] for _ in range(3)]
    assert a == b


def test_free_wake_and_float32_agree_with_prescribed_at_small_amplitude():
    m = parent.rectangular_wing(span=6.0, chord=1.0, n_chord=3, n_span=8)
    mot = parent.Motion.pitch_oscillation(10.0, 3.0, 1.0, 2.0, 0.6)
    out = {}
    for key, kw in (("pres", {}), ("free", {"free_wake": True}), ("f32", {"wake_precision": "float32"})):
        out[key] = parent.UVLM(m, wake_rows=40, **kw).run(mot, dt=0.01, t_final=0.5).coefficients["CL"]
    assert np.all(np.isfinite(out["free"]))
    # small amplitude, moderate alpha: wake roll-up changes lift by well under 2 %
    np.testing.assert_allclose(out["free"][10:], out["pres"][10:], rtol=0.02)
    np.testing.assert_allclose(out["f32"], out["pres"], rtol=1e-4)
    assert not np.array_equal(out["free"], out["pres"])


def test_profile_drag_adds_along_the_free_stream():
    m = parent.rectangular_wing(n_chord=3, n_span=8)
    a = parent.UVLM(m).steady(6.0, beta_deg=3.0).coefficients
    b = parent.UVLM(m, cd0=0.02).steady(6.0, beta_deg=3.0).coefficients
    assert b["CD"] - a["CD"] == pytest.approx(0.02, abs=1e-12)
    assert b["CL"] == pytest.approx(a["CL"], abs=1e-12) and b["CY"] == pytest.approx(a["CY"], abs=1e-12)
    assert a["Cx"] == pytest.approx(0.0, abs=1e-12) and b["Cx"] < 0
    with pytest.raises(InputError, match="cd0"):
        parent.UVLM(m, cd0=-1.0)
