"""The parent's fuselage: slender-body invariants, the F-16 body against HIFI, bad input.

The F-16 body's station table is read from ``$FIGHTERSIM_BODY_DATA`` or ``<repo>/../shared/
data/f16_body``; the tests that need it skip without it, those that compare with the HIFI
tables skip without those too.
"""

import os
from pathlib import Path

import numpy as np
import pytest

from fightersim import parent
from fightersim.errors import DataError, MeshError
from fightersim.uvlm.body import Body, BodyLoads
from fightersim.uvlm.drag_buildup import turbulent_skin_friction

_TABLE = "f16_body_stations.csv"


def _body_dir():
    for c in (os.environ.get("FIGHTERSIM_BODY_DATA"),
              Path(__file__).resolve().parents[3] / "shared" / "data" / "f16_body"):
        if c and Path(c, _TABLE).is_file():
            return Path(c)
    return None


@pytest.fixture(scope="module")
def body_dir():
    d = _body_dir()
    if d is None:
        pytest.skip("F-16 body station table not found (set FIGHTERSIM_BODY_DATA)")
    return d


def _far_wing():
    # a small wing far behind the body: its induced velocity at the stations is negligible
    # and it covers none of them
    return parent.rectangular_wing(1.0, 1.0, 2, 4).surfaces[0]


def _spindle(n=201, length=10.0, radius=0.5, base=0.0):
    s = np.linspace(0.0, length, n)
    r = radius * np.sqrt(np.clip(1.0 - (2.0 * s / length - 1.0) ** 2, 0.0, None))  # an ellipsoid
    if base:
        r = np.where(s > 0.5 * length, np.maximum(r, base), r)
    x = 5.0 - s
    return Body(x, r, 2.0 * r)


def _loads(body, alpha, q=0.0, ref=(0.0, 0.0, 0.0)):
    surf = _far_wing()
    surf.corners = surf.corners + np.array([-500.0, 0.0, 0.0])
    mesh = parent.Mesh([surf], ref_area=1.0, ref_span=1.0, ref_chord=1.0, ref_point=np.array(ref))
    bl = BodyLoads(body, mesh)
    assert not bl.covered.any()
    V = 100.0
    vb = V * np.array([np.cos(alpha), 0.0, np.sin(alpha)])
    c = bl.crossflow(vb, np.array([0.0, q, 0.0]), np.zeros((bl.n_points, 3)))
    f, m = bl.loads(c, V, vb[0], None)
    return f, m, bl


def test_closed_body_has_no_net_force_and_the_munk_moment():
    b = _spindle()
    b.eta = 0.0  # potential flow only
    for alpha in np.radians([1.0, 4.0, -3.0]):
        f, m, _ = _loads(b, alpha)
        # zero net normal force, moment 2 Vol alpha q (sin a cos a in the discrete sums, exactly)
        pot = 2.0 * b.munk_volume * np.sin(alpha) * np.cos(alpha)
        assert abs(f[2]) < 1e-12 * abs(pot)
        assert m[1] == pytest.approx(pot, rel=1e-12)
    # Munk's volume of the ellipsoid: (2/3) pi r^2 L
    assert b.munk_volume == pytest.approx(2.0 / 3.0 * np.pi * 0.25 * 10.0, rel=1e-3)


def test_munk_moment_is_a_couple():
    b = Body(*(_spindle().__dict__[k] for k in ("x", "half_width", "height")), eta=0.0)
    alpha = np.radians(3.0)
    m1 = _loads(b, alpha)[1][1]
    m2 = _loads(b, alpha, ref=(3.0, 0.0, 0.0))[1][1]
    assert abs(_loads(b, alpha)[0][2]) < 1e-12
    assert m1 == pytest.approx(2.0 * b.munk_volume * np.sin(alpha) * np.cos(alpha), rel=1e-12)
    assert m2 == pytest.approx(m1, rel=1e-12)


def test_body_with_base_lifts_by_its_base_area():
    b = _spindle(base=0.3)
    b.eta = 0.0
    alpha = np.radians(2.0)
    f, _, _ = _loads(b, alpha)
    assert -f[2] == pytest.approx(2.0 * np.pi * 0.3 ** 2 * np.sin(alpha) * np.cos(alpha), rel=1e-9)


def test_pitch_rate_is_the_munk_moment_of_the_local_angle():
    # Multhopp: M = 2 q int S alpha_local ds; rotating about the centroid a closed body
    # feels no moment, about a point 3 length units ahead the local angle -q (x - 3) / V
    b = _spindle()
    b.eta = 0.0
    assert abs(_loads(b, 0.0, q=0.1)[1][1]) < 1e-15
    m = _loads(b, 0.0, q=0.1, ref=(3.0, 0.0, 0.0))[1][1]
    assert m == pytest.approx(-2.0 / 100.0 * 0.1 * np.trapezoid(b.area_vertical * (b.x - 3.0), b.s), rel=1e-12)
    assert m > 0.0


def test_viscous_crossflow_is_allen_perkins():
    b = _spindle()
    alpha = np.radians(30.0)
    f, _, _ = _loads(b, alpha)
    pot = _loads(Body(b.x, b.half_width, b.height, eta=0.0), alpha)[0]
    visc = -(f[2] - pot[2])
    ref = b.eta * b.cdc * np.trapezoid(2.0 * b.half_width, b.s) * np.sin(alpha) ** 2
    assert visc == pytest.approx(ref, rel=1e-3)


@pytest.mark.parametrize("kw, match", [
    ({"x": [0.0, 1.0, -1.0]}, "decrease strictly"),
    ({"half_width": [0.1, -0.2, 0.1]}, "half_width.*negative"),
    ({"height": [0.1, 0.2, np.nan]}, "not finite"),
    ({"x": [1.0, 0.0]}, "at least 3"),
])
def test_bad_body(kw, match):
    args = {"x": [1.0, 0.0, -1.0], "half_width": [0.1, 0.2, 0.1], "height": [0.1, 0.2, 0.1]}
    args.update(kw)
    if len(args["x"]) != 3:
        args["half_width"], args["height"] = args["half_width"][:2], args["height"][:2]
    with pytest.raises(MeshError, match=match):
        Body(**args)


def test_bad_table_path(tmp_path, monkeypatch):
    monkeypatch.delenv("FIGHTERSIM_BODY_DATA", raising=False)
    with pytest.raises(DataError, match="FIGHTERSIM_BODY_DATA") as e:
        parent.f16_configuration(150, body_data=tmp_path)
    assert str(tmp_path) in str(e.value)
    monkeypatch.setenv("FIGHTERSIM_BODY_DATA", str(tmp_path / "nowhere"))
    with pytest.raises(DataError, match="nowhere"):
        parent.f16_configuration(150)
    parent.f16_configuration(150, body=False)  # the thin surfaces need no table


def _write_table(d, body_dir, edit):
    lines = (body_dir / _TABLE).read_text().splitlines()
    rows = [ln for ln in lines if ln and not ln.startswith("#")]
    head = rows[0].split(",")
    out = [rows[0]]
    for i, r in enumerate(rows[1:]):
        v = r.split(",")
        edit(i, head, v)
        out.append(",".join(v))
    (d / _TABLE).write_text("\n".join(out) + "\n")


def test_bad_table_content(tmp_path, body_dir):
    def swap_x(i, head, v):
        if i == 5:
            v[head.index("x_ft")] = "1.5"

    _write_table(tmp_path, body_dir, swap_x)
    with pytest.raises(DataError, match="x_ft .* increase strictly"):
        parent.f16_configuration(150, body_data=tmp_path)

    def negative(i, head, v):
        if i == 10:
            v[head.index("half_width_body_ft")] = "-0.5"

    _write_table(tmp_path, body_dir, negative)
    with pytest.raises(DataError, match="half_width_body_ft.*negative"):
        parent.f16_configuration(150, body_data=tmp_path)


# the thin-surface parent on the revision before the body (8247d77), full precision: body=False
# reproduces it bit for bit on the development machine; 1e-12 leaves room for another BLAS
_THIN_300 = {-5.0: (-0.31663858102714554, 0.027702286274809956, 0.0011372937705031029),
             5.0: (0.32525795871658886, 0.02845638410928452, -0.007955064090562904),
             20.0: (1.200705056945804, 0.43702090086117806, -0.058439801988535545)}


def test_body_off_is_the_thin_surface_parent():
    s = parent.UVLM(parent.f16_configuration(300, body=False), separation=True)
    assert s.body is None
    for a, (cl, cd, cm) in _THIN_300.items():
        c = s.steady(a).coefficients
        assert (c["CL"], c["CD"], c["Cm"]) == pytest.approx((cl, cd, cm), rel=1e-12, abs=1e-15)
    m = parent.Motion.pitch_oscillation(500.0, 5.0, 2.0, 1.0, 0.1)
    r = parent.UVLM(parent.f16_configuration(150, body=False), wake_rows=10).run(m, dt=0.01, t_final=0.1)
    assert (r.coefficients["CL"][-1], r.coefficients["Cm"][-1]) == pytest.approx(
        (0.42094836087326554, -0.024769229946494914), rel=1e-12, abs=1e-15)
    assert r.body_normal_force is None


def test_f16_body_geometry(body_dir):
    m = parent.f16_configuration(300, body_data=body_dir)
    b = m.body
    assert b.n_stations == 51
    # x stretched by 1.05, mesh wing apex on the lattice's: radome 26.8 ft ahead of 0.35 c
    assert b.x[3] == pytest.approx(26.76, abs=0.02)
    assert b.length == pytest.approx(1.05 * 45.35, rel=1e-9)
    s = parent.UVLM(m)
    w = s.body.model.weight
    # the nose is the body's, the wing root the lattice's, the nozzle the body's again
    assert w[5] == 1.0 and w[30] == 0.0 and w[-1] == 1.0
    assert np.all((w >= 0.0) & (w <= 1.0))
    # the zero-lift drag build-up: every component positive, friction of order 0.002-0.004
    parts = s.body.drag.breakdown(500.0, s.rho, s.body.viscosity, 0.4)
    assert set(parts) == {"body", "wing", "stabilator", "fin"} and all(v > 0 for v in parts.values())
    assert 0.008 < sum(parts.values()) < 0.03
    assert turbulent_skin_friction(1e7) == pytest.approx(0.455 / 7.0 ** 2.58)


def test_unsteady_run_converges_to_the_steady_body_loads(body_dir, tmp_path):
    m = parent.f16_configuration(150, body_data=body_dir)
    s = parent.UVLM(m, wake_rows=40)
    st = s.steady(5.0, speed=500.0).coefficients
    r = s.run(parent.Motion.steady(500.0, 5.0), dt=0.02, t_final=0.8, snapshot_path=str(tmp_path / "b.h5"))
    assert r.coefficients["Cm"][-1] == pytest.approx(st["Cm"], abs=0.004)
    assert r.coefficients["CD"][-1] == pytest.approx(st["CD"], rel=0.05)
    nf = r.body_normal_force[-1]
    assert nf.shape == (m.body.n_stations - 1,) and np.all(np.isfinite(nf))
    from fightersim.uvlm.snapshots import read_snapshots

    snap = read_snapshots(str(tmp_path / "b.h5"))
    np.testing.assert_array_equal(snap["body_normal_force"], r.body_normal_force)
    assert snap["body"]["x"].size == m.body.n_stations
    files = r.write_vtu(str(tmp_path / "vtu"), every=20)
    assert any(f.endswith("body_series.pvd") for f in files)


@pytest.fixture(scope="module")
def f16_body_sweeps(body_dir, hifi_path):
    from fightersim.aircraft.f16.parent.hifi_reference import HifiReference

    h = HifiReference(hifi_path, lef_deg=0.0)
    a = np.arange(-5.0, 10.5, 2.5)
    s = parent.UVLM(parent.f16_configuration(500, body_data=body_dir), separation=True, mach=0.4)
    c = [s.steady(float(x)).coefficients for x in a]
    k = (h.alpha >= -5.0) & (h.alpha <= 10.0)
    return {"a": a, "CL": np.array([v["CL"] for v in c]), "Cm": np.array([v["Cm"] for v in c]),
            "CD": np.array([v["CD"] for v in c]), "h": h, "hk": k, "s": s}


def _slope(a, v):
    return float(np.polyfit(np.radians(a), v, 1)[0])


def test_f16_body_lift_slope_and_static_margin_sign(f16_body_sweeps):
    d = f16_body_sweeps
    h, k = d["h"], d["hk"]
    cla, cma = _slope(d["a"], d["CL"]), _slope(d["a"], d["Cm"])
    cla_h, cma_h = _slope(h.alpha[k], h.cl()[k]), _slope(h.alpha[k], h.cm_total()[k])
    assert cla == pytest.approx(cla_h, rel=0.10)
    # relaxed stability like the tables: neutral point ahead of 0.35 c
    assert np.sign(cma) == np.sign(cma_h) == 1.0
    assert -cma / cla < 0 and -cma_h / cla_h < 0


@pytest.mark.xfail(strict=True, reason="body on: Cm_alpha +0.07 /rad at M 0.4 over -5..10 deg (500 panels) vs "
                   "HIFI +0.148; neutral point 0.332 c vs 0.311 c (docs/parent.md, 'The fuselage')")
def test_f16_body_pitching_moment_slope_within_0p03(f16_body_sweeps):
    d = f16_body_sweeps
    h, k = d["h"], d["hk"]
    assert _slope(d["a"], d["Cm"]) == pytest.approx(_slope(h.alpha[k], h.cm_total()[k]), abs=0.03)


@pytest.mark.xfail(strict=True, reason="friction build-up CD0 0.0120 at M 0.4 vs the tables' minimum drag 0.0195 "
                   "(-38 %): no inlet, nozzle, leakage or protuberance drag (docs/parent.md, 'The fuselage')")
def test_f16_zero_lift_drag_within_20_percent(f16_body_sweeps):
    d = f16_body_sweeps
    h = d["h"]
    cd_h = [-(c := h.coefficients(a))["Cx"] * np.cos(np.radians(a)) - c["Cz"] * np.sin(np.radians(a))
            for a in np.arange(-3.0, 3.5, 0.5)]
    cd0 = d["s"].steady(0.0).coefficients["CD"]
    assert cd0 == pytest.approx(min(cd_h), rel=0.20)
