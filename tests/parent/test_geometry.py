"""Meshes: sizes, areas, control surfaces and clear errors for bad geometry."""

import numpy as np
import pytest

from fightersim.errors import MeshError
from fightersim.parent import Mesh, Surface, elliptic_wing, f16_configuration, rectangular_wing, swept_wing


def test_rectangular_counts_and_area():
    m = rectangular_wing(span=8.0, chord=1.0, n_chord=8, n_span=32)
    assert m.n_panels == 256
    assert m.areas.sum() == pytest.approx(8.0, rel=1e-12)
    assert m.n_strips == 32
    np.testing.assert_allclose(m.normals, np.tile([0.0, 0.0, -1.0], (256, 1)), atol=1e-12)


def test_elliptic_area_and_aspect_ratio():
    m = elliptic_wing(span=8.0, root_chord=1.2732, n_chord=8, n_span=32)
    ar = m.ref_span ** 2 / m.ref_area
    assert ar == pytest.approx(8.0, rel=1e-4)
    # polygonal panels under-fill the ellipse slightly; the error falls with n_span
    assert m.areas.sum() == pytest.approx(m.ref_area, rel=5e-3)


def test_swept_wing_sweep():
    m = swept_wing(span=10.0, root_chord=2.0, taper=0.5, sweep_le_deg=30.0, n_chord=4, n_span=16)
    c = m.surfaces[0].corners
    tip_le, root_le = c[0, -1], c[0, 8]
    assert np.degrees(np.arctan2(root_le[0] - tip_le[0], tip_le[1] - root_le[1])) == pytest.approx(30.0)


def test_f16_configuration_figures():
    # the thin-surface planform (the default with the fuselage cuts the forebody ogive off)
    m = f16_configuration(n_panels=500, body=False)
    assert abs(m.n_panels - 500) <= 25
    assert (m.ref_area, m.ref_span, m.ref_chord) == (300.0, 30.0, 11.32)
    assert set(m.control_surfaces) == {"lef_left", "lef_right", "flaperon_left", "flaperon_right", "stab_left",
                                       "stab_right", "rudder"}
    sl = m.surface_slices()
    assert m.areas[sl["fin"]].sum() == pytest.approx(54.75, rel=0.01)
    assert m.areas[sl["stabilator"]].sum() == pytest.approx(108.0, rel=0.03)
    # the wing trapezoid alone is 300 ft^2; the LEX and the forebody add planform ahead of the
    # root: 60.3 ft^2 (forebody ogive 32.6, fuselage strip 16.2, LEX 11.4), 32.7 without forebody
    assert m.areas[sl["wing"]].sum() > 300.0
    trapezoid = f16_configuration(500, lex=False, forebody=False, body=False).areas[sl["wing"]].sum()
    assert m.areas[sl["wing"]].sum() == pytest.approx(trapezoid + 60.0, abs=6.0)
    assert f16_configuration(500, forebody=False, body=False).areas[sl["wing"]].sum() == pytest.approx(
        trapezoid + 32.0, abs=6.0)
    # with the fuselage (the default) the ogive is the body's: the strip (16.2) and the LEX (11.4) remain
    assert f16_configuration(500).areas[sl["wing"]].sum() == pytest.approx(trapezoid + 27.6, abs=1.0)
    # hinge lines coincide with panel edges: flaperon panels all lie aft of 75 % chord
    fl = m.control_surfaces["flaperon_right"]
    assert len(fl.panels) > 0 and np.all(m.collocation[fl.panels, 1] > 3.39)


@pytest.mark.parametrize("kw, field", [
    (dict(span=-1.0), "span"), (dict(chord=0.0), "chord"), (dict(n_chord=0), "n_chord"),
    (dict(n_span=2.5), "n_span"), (dict(spacing="log"), "spacing"),
])
def test_bad_parameters_name_the_field(kw, field):
    with pytest.raises(MeshError, match=field):
        rectangular_wing(**kw)


def test_degenerate_panel():
    c = np.zeros((3, 3, 3))
    c[..., 0] = -np.linspace(0, 1, 3)[:, None]
    c[..., 1] = np.linspace(0, 1, 3)[None, :]
    c[:, 1, 1] = c[:, 0, 1]  # collapse a spanwise column: zero-width panels
    with pytest.raises(MeshError, match="zero"):
        Mesh([Surface("w", c)], 1.0, 1.0, 1.0)


def test_self_intersecting_panel():
    c = np.zeros((2, 2, 3))
    c[0, 0] = (0, 0, 0)
    c[0, 1] = (0, 1, 0)
    c[1, 0] = (-1, 1, 0)  # trailing corners swapped: a bow-tie
    c[1, 1] = (-1, 0, 0)
    with pytest.raises(MeshError, match="self-intersecting"):
        Mesh([Surface("w", c)], 1.0, 1.0, 1.0)


def test_folded_lattice():
    c = np.zeros((3, 2, 3))
    c[0, :, 0], c[1, :, 0], c[2, :, 0] = 0.0, -1.0, 0.0  # chordwise rows fold back to the LE
    c[:, 1, 1] = 1.0
    c[2, :, 2] = -1e-3
    with pytest.raises(MeshError):
        Mesh([Surface("w", c)], 1.0, 1.0, 1.0)


def test_nan_corner():
    c = np.zeros((2, 2, 3))
    c[1, :, 0] = -1
    c[:, 1, 1] = 1
    c[0, 0, 2] = np.nan
    with pytest.raises(MeshError, match="non-finite"):
        Mesh([Surface("w", c)], 1.0, 1.0, 1.0)
