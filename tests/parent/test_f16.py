"""The F-16 configuration against the HIFI tables (NASA TP 1538); skipped without them."""

import numpy as np
import pytest

from fightersim import parent
from fightersim.errors import InputError
from fightersim.aircraft.f16.parent import F16_GEOMETRY, F16_SEPARATION
from fightersim.aircraft.f16.parent.hifi_reference import HifiReference
from fightersim.aircraft.f16.parent.validation import static_stall


@pytest.fixture(scope="module")
def f16(hifi_path):
    h = HifiReference(hifi_path)
    s = parent.UVLM(parent.f16_configuration(500), separation=True)
    return h, s


def _slope(s, name, a0=-5.0, a1=5.0):
    return (s.steady(a1).coefficients[name] - s.steady(a0).coefficients[name]) / np.radians(a1 - a0)


def test_lift_slope_within_10_percent(f16):
    h, s = f16
    assert _slope(s, "CL") == pytest.approx(h.slope(h.cl()), rel=0.10)


@pytest.mark.xfail(strict=True, reason="with the fuselage (slender body, Multhopp, inlet): Cm_alpha +0.118 /rad at 500 "
                   "panels, M 0 (thin surfaces -0.050) vs HIFI +0.148 (LEF 0): 20 % short, within 0.03 /rad only here "
                   "(docs/parent.md, 'The fuselage'); the issue-13 targets are in test_body.py")
def test_pitching_moment_slope_within_10_percent(f16):
    h, s = f16
    assert _slope(s, "Cm") == pytest.approx(h.slope(h.cm_total()), rel=0.10)


def test_pitching_moment_slope_with_the_fuselage(f16):
    # measured on this revision (500 panels, M 0, -5..5 deg): the body moves the neutral point
    # from 0.364 c to 0.318 c (HIFI 0.311 c): relaxed stability like the tables
    h, s = f16
    cma, cla = _slope(s, "Cm"), _slope(s, "CL")
    assert cma == pytest.approx(0.118, abs=0.005)
    assert 0.35 - cma / cla == pytest.approx(0.35 - h.slope(h.cm_total()) / h.slope(h.cl()), abs=0.01)


def _kutta_joukowski_cm(s, alpha_deg):
    """Cm of the linear vortex lattice: free stream x (bound-segment circulation), segment by segment."""
    m = s.mesh
    g = s.steady(alpha_deg).gamma
    dg = g - np.where(m.prev_chord >= 0, g[m.prev_chord], 0.0)  # the ring's front (bound) segment
    a, b = m.rings[:, 0], m.rings[:, 1]
    al = np.radians(alpha_deg)
    f = 2.0 * dg[:, None] * np.cross(-np.array([np.cos(al), 0.0, np.sin(al)]), b - a)  # force / q
    return np.cross(0.5 * (a + b) - m.ref_point, f).sum(axis=0)[1] / (m.ref_area * m.ref_chord)


def test_pitching_moment_slope_matches_bound_vortex_forces():
    # the pressure-jump forces against the classic lattice forces on the swept panels of the
    # LEX (76 deg) and forebody (up to 87 deg): 0.27 vs -0.07 /rad before the spanwise
    # term used contravariant velocity components; now equal to 3e-4
    s = parent.UVLM(parent.f16_configuration(300, body=False))  # the lattice's own forces
    cma = (s.steady(2.0).coefficients["Cm"] - s.steady(-2.0).coefficients["Cm"]) / np.radians(4.0)
    kj = (_kutta_joukowski_cm(s, 2.0) - _kutta_joukowski_cm(s, -2.0)) / np.radians(4.0)
    assert cma == pytest.approx(kj, abs=0.002)


def test_forebody_planform():
    g = F16_GEOMETRY
    for n in (150, 300, 500, 900):
        for fb in (True, False):
            for body in (True, False):
                m = parent.f16_configuration(n, forebody=fb, body=body)  # the mesh checks run on construction
                assert abs(m.n_panels - n) <= 0.05 * n
    # the thin-surface planform (with the fuselage the ogive is cut off: test_geometry)
    m, old = parent.f16_configuration(500, body=False), parent.f16_configuration(500, forebody=False, body=False)
    trap = parent.f16_configuration(500, lex=False, forebody=False, body=False)
    w = m.surface_slices()["wing"]
    area = {k: v.areas[w].sum() for k, v in (("fb", m), ("old", old), ("trap", trap))}
    # planform ahead of the trapezoid: 60.3 ft^2 with the forebody (ogive 32.6, fuselage strip
    # 16.2, LEX 11.4; the ogive's two-strip polygon at 500 panels has 3 ft^2 less), 32.7 without
    assert area["fb"] - area["trap"] == pytest.approx(60.3, abs=4.0)
    assert area["old"] - area["trap"] == pytest.approx(32.7, abs=1.0)
    c = m.surfaces[0].corners
    j0 = c.shape[1] // 2
    assert c[0, j0, 1] == pytest.approx(0.0, abs=1e-12) and c[0, j0, 0] == pytest.approx(g["nose_x"])
    # the ogive ends on the LEX edge at the fuselage side (the LEX apex)
    ja = int(np.argmin(np.abs(c[0, :, 1] - g["forebody_half_width"])))
    tl, tlex = np.tan(np.radians(g["wing_sweep_le_deg"])), np.tan(np.radians(g["lex_sweep_deg"]))
    x_wing_apex = c[0, -1, 0] + 0.5 * g["b"] * tl  # wing leading edge at the tip, run in to y = 0
    yj, a = g["lex_y_junction"], g["forebody_half_width"]
    assert c[0, ja, 0] == pytest.approx(x_wing_apex - yj * tl + (yj - a) * tlex, abs=1e-9)
    assert set(m.control_surfaces) == set(old.control_surfaces)


def test_control_derivatives_at_alpha_5(f16):
    h, s = f16
    ref = h.control_derivatives(5.0)
    base = s.steady(5.0).coefficients
    de = s.steady(5.0, elevator_deg=1.0).coefficients
    da = s.steady(5.0, aileron_deg=1.0).coefficients
    dr = s.steady(5.0, rudder_deg=1.0).coefficients
    cm_de, cl_da, cn_dr = de["Cm"] - base["Cm"], da["Cl"] - base["Cl"], dr["Cn"] - base["Cn"]
    assert np.sign(cm_de) == np.sign(ref["Cm_de"]) == -1
    assert np.sign(cl_da) == np.sign(ref["Cl_da"]) == -1
    assert np.sign(cn_dr) == np.sign(ref["Cn_dr"]) == -1
    assert cl_da == pytest.approx(ref["Cl_da"], rel=0.30)
    assert cn_dr == pytest.approx(ref["Cn_dr"], rel=0.30)
    # measured +20 % (docs/parent.md): thin tail, no fuselage shielding beyond the fixed root
    assert cm_de == pytest.approx(ref["Cm_de"], rel=0.30)


@pytest.mark.parametrize("lef", [0.0, 25.0])
def test_static_stall(f16, hifi_path, lef):
    # LEF 0 against the LEF-0 data, LEF 25 against the base tables (the flaps at 25 deg)
    _, s = f16
    st = static_stall(s, HifiReference(hifi_path, lef_deg=lef), F16_SEPARATION)
    assert st["CL_max"] == pytest.approx(st["CL_max_hifi"], rel=0.15)
    assert abs(st["alpha_max"] - st["alpha_max_hifi"]) <= 5.0
    assert st["CL"][-1] < st["CL_max"]  # lift falls past the stall


def test_static_stall_is_mesh_converged():
    # the separation state follows the strips' sectional effective angle, which converges with
    # the mesh; with the wake-induced flow angle the stall moved from 45 to 40 deg and CL_max by
    # 8 % between 300 and 900 panels
    from fightersim.uvlm.steady import attached_sweep, static_coefficients

    a = np.array([30.0, 35.0, 40.0, 45.0])
    out = []
    for n in (300, 900):
        s = parent.UVLM(parent.f16_configuration(n), separation=True)
        out.append(static_coefficients(s, attached_sweep(s, a), a, F16_SEPARATION)["CL"])
    np.testing.assert_allclose(out[0], out[1], rtol=0.03)
    assert int(np.argmax(out[0])) == int(np.argmax(out[1]))


def test_hifi_reference_flap_pairing(hifi_path):
    # nlplant adds the LEF increments times (1 - lef/25): the base tables are the flaps at
    # 25 deg, the *0820 tables the flaps at 0 deg (to alpha 45)
    d = hifi_path
    beta = np.loadtxt(d / "BETA1.dat").ravel()
    jb = int(np.argmin(np.abs(beta)))
    a1, a2 = np.loadtxt(d / "ALPHA1.dat").ravel(), np.loadtxt(d / "ALPHA2.dat").ravel()
    dcm = np.loadtxt(d / "CM9999_ALPHA1_brett.dat").ravel()
    base = np.loadtxt(d / "CM0120_ALPHA1_BETA1_DH1_101.dat").ravel().reshape(5, 19, 20)[2, jb]
    lef0 = np.loadtxt(d / "CM0820_ALPHA2_BETA1_102.dat").ravel().reshape(19, 14)[jb]
    h25, h0 = HifiReference(d, lef_deg=25.0), HifiReference(d, lef_deg=0.0)
    np.testing.assert_allclose(h25.cm_total(), base + dcm, atol=1e-12)
    assert h25.alpha[-1] == 90.0 and h0.alpha[-1] == 45.0
    np.testing.assert_allclose(h0.cm_total(), lef0 + np.interp(a2, a1, dcm), atol=1e-12)
    with pytest.raises(InputError, match="lef_deg=30"):
        HifiReference(d, lef_deg=30.0)


def test_pitch_oscillation_hysteresis():
    mesh = parent.f16_configuration(150)
    V, c, k = 300.0, 11.32, 0.1
    f = k * 2 * V / c / (2 * np.pi)
    dt = c / V / 2
    # two cycles and the step that closes the second loop (steps stop at t_final)
    mot = parent.Motion.pitch_oscillation(V, 30.0, 15.0, f, 2.0 / f + dt)
    r = parent.UVLM(mesh, wake_rows=30, separation=True).run(mot, dt=dt, t_final=2.0 / f + 0.5 * dt)
    last = r.t >= 1.0 / f
    a, cl, q = r.motion["alpha_deg"][last], r.coefficients["CL"][last], r.motion["q"][last]
    x = r.separation[last].mean(axis=1)
    loop = abs(np.sum(0.5 * (cl[1:] + cl[:-1]) * np.diff(np.radians(a))))
    assert loop > 0.05  # closed CL-alpha loop of finite area
    up, dn = q > 0, q < 0
    for a0 in (30.0, 38.0):
        iu = np.argmin(np.where(up, abs(a - a0), np.inf))
        idn = np.argmin(np.where(dn, abs(a - a0), np.inf))
        # separation lags: more attached flow on the upstroke than on the downstroke
        assert x[iu] > x[idn] + 0.03
        assert cl[iu] > cl[idn]
