"""An F-16-like configuration for the vortex-lattice parent.

Thin lifting surfaces (no thickness, no fuselage volume) in body axes with the origin at
the moment reference point 0.35 c (the HIFI tables' reference, ``xcgr = 0.35``).
Numbers and their sources (F-16A/C public data: Stevens & Lewis *Aircraft Control and
Simulation* 3rd ed. table 3.4-1 and NASA TP 1538 for S, b, c; Jane's / Lockheed
fact sheets for the surface areas, sweeps and the overall length; the rest read off a
three-view or estimated from recalled proportions, marked "estimate"):

=====================  ==========================  =====================================
wing                   S = 300 ft^2, b = 30 ft     NASA TP 1538, Stevens & Lewis
                       c = 11.32 ft, LE sweep 40   (c is reproduced by the trapezoid)
                       taper 0.2275, TE unswept    public F-16A data (root 16.29 ft at
                                                   the centreline, tip 3.71 ft)
LEX                    76 deg sweep inboard from   estimate (three-view).  With the
                       y = 3.4 ft to the fuselage  forebody it meets the fuselage side
                       side (forebody on) or to    at x = 13.70 ft (the LEX apex) and
                       y = 1.0 ft, then flat to    adds 11.4 ft^2; without, it adds
                       the centreline (off)        32.7 ft^2 with the flat front
forebody (nose tip)    x = +30.0 ft ahead of       estimate: overall length without the
                       0.35 c, on the centreline   pitot boom 47.7 ft (public 49.3 ft
                                                   with it) minus 17.7 ft from 0.35 c
                                                   to the aft end, taken at this
                                                   model's fin-tip trailing edge (the
                                                   nozzle exit and stabilator tips
                                                   within about 1 ft of it: recalled
                                                   side view, not measured).
                                                   JSBSim's f16.xml (public estimates)
                                                   puts its radome point 24.8 ft ahead
                                                   of its AERORP, but its wheelbase is
                                                   11.75 ft against a public 13.1 ft
                                                   (recalled): its stations look ~10 %
                                                   short (27.6 ft scaled)
forebody (planform)    flat tangent ogive, tip to  estimate (recalled proportions, no
                       LEX apex (16.3 ft long),    drawing measured): forward fuselage
                       half-width 1.5 ft there     about 0.9 m wide where the strakes
                       (1.0 ft at 7 ft from the    begin; the flat plate of the body's
                       tip); then a fuselage strip plan width carries the body's
                       |y| < 1.5 ft to the wing    slender-body (apparent-mass) lift.
                                                   Adds 32.6 (ogive) + 16.2 (strip)
                                                   ft^2; with the LEX 60.3 ft^2 in all.
                                                   Nose at 24.8 or 27.6 ft, or half-
                                                   width 1.0 ft: Cm_alpha within 0.03
                                                   /rad of this geometry's (measured)
leading-edge flaps     18 % chord, y 3.4..15 ft    estimate; public total 36 ft^2
flaperons              25 % chord, y 3.4..11 ft    estimate; public ~ 31 ft^2 each
stabilators            108 ft^2 (to centreline),   public area and sweep; span 18.3 ft;
                       LE sweep 40, taper 0.3,     taper, 10 deg anhedral and position
                       anhedral 10, apex x -6.5    (1.5 ft behind the wing TE) estimate;
                       moving outboard of y 2.6    the part inside the aft fuselage
                                                   (half-width 2.6 ft, estimate) is fixed
fin + rudder           54.75 ft^2, LE sweep 47.5,  public area and sweep; height 7.7 ft,
                       rudder 28 % chord to 85 %   chords 10.4 / 3.8 ft, root 3 ft above
                       of the height               the wing plane: estimates
=====================  ==========================  =====================================

Mesh: the wing's spanwise stations are uniform inboard of the LEX junction (forebody,
LEX, a station at the stabilator spindle y = 2.6 ft), about 0.7 of the mean spacing apart,
and half-cosine outboard; the forebody strips share the wing's chordwise fractions, so
their panels follow the ogive's leading edge (skewed by up to 86-87 deg).  The solver's
pressure uses contravariant velocity components on such panels (with plain projections
they carried a spurious nose-up moment, +0.16 /rad of Cm_alpha here); the forebody's own
share of Cm_alpha is +0.03 /rad.  See ``tests/parent/test_f16.py`` and docs/parent.md.

With ``body=True`` (the default) the mesh carries the F-16 fuselage from the public
FlightGear model's station table (:mod:`~fightersim.aircraft.f16.parent.body_data`: x scale
1.050, its wing apex on the lattice's) and the ogive of the forebody is cut off at the LEX
apex (the body's nose carries it); ``body=False`` is the thin-surface lattice.

The mesh carries the F-16's separation calibration (``Mesh.separation_params`` =
:data:`~fightersim.aircraft.f16.parent.separation_calibration.F16_SEPARATION`), which
``UVLM(mesh, separation=True)`` uses.

Control conventions (Stevens & Lewis): elevator, flaperon and stabilator positive
trailing edge down; leading-edge flap positive leading edge down; rudder positive
trailing edge left.  Mixer: ``elevator_deg`` moves both stabilators, ``aileron_deg``
moves the right flaperon down and the left one up (positive aileron gives a negative,
left-wing-down rolling moment), ``rudder_deg`` the rudder, ``lef_deg`` both flaps.
"""

from __future__ import annotations

import numpy as np

from fightersim.errors import MeshError
from fightersim.uvlm.geometry import piecewise_cosine_spacing, planform_surface, span_stations
from fightersim.uvlm.mesh import ControlSurface, Mesh

from .body_data import f16_body
from .separation_calibration import F16_SEPARATION

__all__ = ["f16_configuration", "F16_GEOMETRY"]

F16_GEOMETRY = {
    "S": 300.0, "b": 30.0, "cbar": 11.32, "xcg_ref": 0.35,
    "wing_sweep_le_deg": 40.0, "wing_root_chord": 16.29, "wing_tip_chord": 3.71,
    "lex_sweep_deg": 76.0, "lex_y_junction": 3.4, "lex_y_inner": 1.0,
    "nose_x": 30.0, "forebody_half_width": 1.5,
    "lef_chord_fraction": 0.18, "flaperon_hinge_fraction": 0.75, "flaperon_y": (3.4, 11.0),
    "stab_span": 18.3, "stab_area": 108.0, "stab_taper": 0.3, "stab_sweep_le_deg": 40.0,
    "stab_anhedral_deg": 10.0, "stab_apex_x": -6.5, "stab_z": 0.3, "stab_root_y": 2.6,
    "fin_height": 7.7, "fin_root_chord": 10.4, "fin_tip_chord": 3.8, "fin_sweep_le_deg": 47.5,
    "fin_root_le_x": -5.5, "fin_root_z": -3.0, "rudder_hinge_fraction": 0.72, "rudder_height_fraction": 0.85,
}


def _split(n_panels: int) -> tuple[int, int, int, int]:
    """Chordwise and spanwise counts of the wing (60 %) and the stabilators (25 %) budget."""
    nw = 0.6 * n_panels
    nc_w = max(4, int(round(np.sqrt(nw / 3.0))))
    ns_w = max(8, 2 * int(round(nw / nc_w / 2.0)))
    nh = 0.25 * n_panels
    nc_h = max(2, int(round(np.sqrt(nh / 3.0))))
    ns_h = max(4, 2 * int(round(nh / nc_h / 2.0)))
    return nc_w, ns_w, nc_h, ns_h


def _fin_split(nv: float) -> tuple[int, int]:
    nv = max(6.0, nv)
    nc_v = max(3, int(round(np.sqrt(nv))))
    return nc_v, max(2, int(round(nv / nc_v)))


def _wing_half_stations(nh: int, hs: float, root_breaks: list[float], y_junction: float,
                        y_flap_out: float) -> np.ndarray:
    """Wing stations from the centreline to the tip (``nh`` intervals).

    Inboard of the LEX junction the stations are uniform in each interval between the
    breaks (forebody half-width or LEX inner end, stabilator spindle station), about 0.7 of
    the mean spacing ``hs / nh`` apart, two strips at least across the first interval, and
    at most twice the root's uniform share of strips; outboard they are half-cosine, dense
    at the tip, with the flaperon end snapped onto a node.  (The earlier half-cosine over
    the whole half span left one strip each for the LEX and the flat front at 500 panels.)
    """
    d = 0.7 * hs / nh
    edges = [0.0] + sorted(root_breaks) + [y_junction]
    counts = [max(2 if k == 0 else 1, int(round((b - a) / d))) for k, (a, b) in enumerate(zip(edges[:-1], edges[1:]))]
    # coarse meshes: at most twice the root's uniform share of strips, three outboard at least
    cap = max(len(counts), min(nh - 3, int(round(2.0 * nh * y_junction / hs))))
    while sum(counts) > cap and max(counts) > 1:
        counts[int(np.argmax(counts))] -= 1
    root = [0.0]
    for a, b, m in zip(edges[:-1], edges[1:], counts):
        root.extend(a + (b - a) * np.arange(1, m + 1) / m)
    n_out = nh - sum(counts)
    if n_out < 3:
        raise MeshError(f"too few spanwise wing panels ({2 * nh}) for the stations {edges[1:]}; "
                        f"use a larger n_panels")
    out = y_junction + (hs - y_junction) * np.sin(0.5 * np.pi * np.arange(n_out + 1) / n_out)
    k = 1 + int(np.argmin(np.abs(out[1:-1] - y_flap_out)))
    out[k] = y_flap_out
    eta = np.concatenate([np.array(root), out[1:]])
    if np.any(np.diff(eta) <= 1e-6 * hs):
        raise MeshError(f"too few spanwise wing panels ({2 * nh}) for the flaperon edge at {y_flap_out:g}")
    return eta


def _ogive_x(y: float, x_tip: float, length: float, half_width: float) -> float:
    """Leading edge x of a tangent-ogive planform at half-width ``y`` (0 at the tip)."""
    R = (half_width ** 2 + length ** 2) / (2.0 * half_width)
    u = min(max(y, 0.0), half_width) + R - half_width
    return x_tip - (length - np.sqrt(max(R * R - u * u, 0.0)))


def f16_configuration(n_panels: int = 500, lex: bool = True, forebody: bool = True, body: bool = True,
                      body_data=None) -> Mesh:
    """F-16-like wing, LEX, forebody, stabilators and fin with seven control surfaces.

    Parameters
    ----------
    n_panels : int
        Approximate number of bound panels (at least 120); about 60 % go to the wing
        (with the LEX and forebody), 25 % to the stabilators and 15 % to the fin.
    lex : bool
        Include the leading-edge extensions (strakes) ahead of the wing root.
    forebody : bool
        Include the forebody: a flat tangent-ogive planform of the fuselage's plan width
        from the nose tip to the LEX apex, and the fuselage strip (|y| below the forebody
        half-width) from there to the wing.  Without it (and with ``lex``) the LEX runs in
        to y = 1.0 ft and ends in a blunt leading edge across the centreline: the planform
        before the forebody was added (the spanwise stations inboard of y = 3.4 ft differ
        from that revision's, see the module docstring).
    body : bool
        Attach the F-16 fuselage (:func:`~fightersim.aircraft.f16.parent.body_data.f16_body`,
        from the FlightGear-model station table): its slender-body, inlet and crossflow
        loads and the zero-lift drag build-up.  The body's nose then carries the forebody's
        lift, so the flat ogive is cut off: the lattice's fuselage strip starts with a flat
        front at the LEX apex (x = 13.70 ft).  False: the thin-surface lattice exactly as
        without the option.
    body_data : path-like, optional
        Directory of the station table; default ``$FIGHTERSIM_BODY_DATA``, else
        ``<repo>/../shared/data/f16_body``.  Without the table ``body=True`` raises
        :class:`~fightersim.errors.DataError` saying where it looked.

    Returns
    -------
    Mesh
        Units ft; reference S = 300 ft^2, b = 30 ft, c = 11.32 ft, moment reference
        at 0.35 c (origin).  Control surfaces: ``lef_left``, ``lef_right``,
        ``flaperon_left``, ``flaperon_right``, ``stab_left``, ``stab_right``, ``rudder``.
        ``separation_params`` is :data:`F16_SEPARATION`, fitted on ``f16_configuration(500)``
        with the LEX and the forebody (thin surfaces); the other sizes, planforms and the
        body carry the same set.  ``body`` is the fuselage or None.
    """
    if isinstance(n_panels, bool) or not isinstance(n_panels, (int, np.integer)) or n_panels < 120:
        raise MeshError(f"n_panels={n_panels!r} is invalid; an integer >= 120 is accepted")
    g = F16_GEOMETRY
    nc_w, ns_w, nc_h, ns_h = _split(int(n_panels))
    hs = 0.5 * g["b"]
    cr, ct = g["wing_root_chord"], g["wing_tip_chord"]
    tl = np.tan(np.radians(g["wing_sweep_le_deg"]))
    lam = ct / cr
    ymac = g["b"] / 6.0 * (1 + 2 * lam) / (1 + lam)
    x_apex = ymac * tl + g["xcg_ref"] * g["cbar"]  # wing apex so that 0.35 c is at x = 0
    yj, yi = g["lex_y_junction"], g["lex_y_inner"]
    tlex = np.tan(np.radians(g["lex_sweep_deg"]))
    y_spindle = g["stab_root_y"]
    a_fb = g["forebody_half_width"]
    x_nose = g["nose_x"]

    def x_le_wing(y):
        return x_apex - abs(y) * tl

    # the forebody ogive ends where the LEX edge meets the fuselage side (y = a_fb)
    x_fb_end = x_le_wing(yj) + (yj - a_fb) * tlex
    l_fb = x_nose - x_fb_end

    def x_le(y):
        a = abs(y)
        if forebody and a < a_fb:
            if body:  # the body's nose carries the forebody: the strip starts at the LEX apex
                return x_fb_end
            return max(_ogive_x(a, x_nose, l_fb, a_fb), x_le_wing(a))
        if not lex or a >= yj:
            return x_le_wing(a)
        return x_le_wing(yj) + (yj - max(a, a_fb if forebody else yi)) * tlex

    def x_te(y):
        return x_apex - cr + abs(y) * (tl - (cr - ct) / hs)

    f_lef, f_flp = g["lef_chord_fraction"], g["flaperon_hinge_fraction"]
    fy_in, fy_out = g["flaperon_y"]
    y_side = a_fb if forebody else yi
    eta_w = _wing_half_stations(ns_w // 2, hs, [y_side, y_spindle], yj, fy_out)
    ys = np.concatenate([-eta_w[::-1], eta_w[1:]])
    ns_w = ys.size - 1
    frac_w = piecewise_cosine_spacing(nc_w, [f_lef, f_flp])
    wing = planform_surface("wing", ys, x_le, lambda y: x_le(y) - x_te(y), lambda y: 0.0, frac_w)

    # stabilators (one surface across the centreline, split in two control surfaces)
    bh, sh, lh = g["stab_span"], g["stab_area"], g["stab_taper"]
    crh = 2.0 * sh / (bh * (1 + lh))
    hh = 0.5 * bh
    tlh = np.tan(np.radians(g["stab_sweep_le_deg"]))
    tan_an = np.tan(np.radians(g["stab_anhedral_deg"]))
    ysh = span_stations(ns_h, hh, [y_spindle])
    frac_h = piecewise_cosine_spacing(nc_h)
    stab = planform_surface("stabilator", ysh, lambda y: g["stab_apex_x"] - abs(y) * tlh,
                            lambda y: crh * (1 - (1 - lh) * abs(y) / hh),
                            lambda y: g["stab_z"] + abs(y) * tan_an, frac_h)
    ymac_h = bh / 6.0 * (1 + 2 * lh) / (1 + lh)
    mac_h = 2.0 / 3.0 * crh * (1 + lh + lh * lh) / (1 + lh)
    x_pivot = g["stab_apex_x"] - ymac_h * tlh - 0.25 * mac_h
    nc_v, ns_v = _fin_split(n_panels - nc_w * ns_w - nc_h * ns_h)

    # fin and rudder (span index runs upward from the root)
    hv, crv, ctv = g["fin_height"], g["fin_root_chord"], g["fin_tip_chord"]
    tlv = np.tan(np.radians(g["fin_sweep_le_deg"]))
    h_rud = g["rudder_height_fraction"] * hv
    hstations = span_stations(ns_v, hv, [h_rud], symmetric=False)
    frac_v = piecewise_cosine_spacing(nc_v, [g["rudder_hinge_fraction"]])
    fin = planform_surface("fin", hstations, lambda h: g["fin_root_le_x"] - h * tlv,
                           lambda h: crv - (crv - ctv) * h / hv, lambda h: g["fin_root_z"], frac_v, vertical=True)

    surfaces = [wing, stab, fin]
    nw, nh = nc_w * ns_w, nc_h * ns_h

    def select(off, nc, ns, fr, sp_mid, fmin, fmax, smin, smax):
        fmid = 0.5 * (fr[:-1] + fr[1:])
        ii = np.nonzero((fmid > fmin) & (fmid < fmax))[0]
        jj = np.nonzero((sp_mid > smin) & (sp_mid < smax))[0]
        return np.array([off + i * ns + j for i in ii for j in jj], dtype=np.int64)

    yw = 0.5 * (ys[:-1] + ys[1:])
    yh = 0.5 * (ysh[:-1] + ysh[1:])
    hvm = 0.5 * (hstations[:-1] + hstations[1:])

    def hinge_pts(frac, y0, y1):
        p = [np.array([x_le(y) - frac * (x_le(y) - x_te(y)), y, 0.0]) for y in (y0, y1)]
        return p[0], (p[1] - p[0]) / np.linalg.norm(p[1] - p[0])

    cs = {}
    for side, sgn in (("right", 1.0), ("left", -1.0)):
        lo, hi = (yj, hs) if sgn > 0 else (-hs, -yj)
        p0, ax = hinge_pts(f_lef, sgn * hs, sgn * yj)  # direction -y: LE down positive
        if sgn < 0:
            p0, ax = hinge_pts(f_lef, -yj, -hs)
        cs[f"lef_{side}"] = ControlSurface(f"lef_{side}", select(0, nc_w, ns_w, frac_w, yw, 0.0, f_lef, lo, hi),
                                           p0, ax, (-2.0, 25.0), 25.0)
        lo, hi = (fy_in, fy_out) if sgn > 0 else (-fy_out, -fy_in)
        p0, ax = hinge_pts(f_flp, lo, hi)  # direction +y: TE down positive
        cs[f"flaperon_{side}"] = ControlSurface(f"flaperon_{side}",
                                                select(0, nc_w, ns_w, frac_w, yw, f_flp, 1.0, lo, hi),
                                                p0, ax, (-21.5, 21.5), 80.0)
        lo, hi = (y_spindle, hh) if sgn > 0 else (-hh, -y_spindle)
        cs[f"stab_{side}"] = ControlSurface(f"stab_{side}", select(nw, nc_h, ns_h, frac_h, yh, 0.0, 1.0, lo, hi),
                                            np.array([x_pivot, 0.0, g["stab_z"]]), np.array([0.0, 1.0, 0.0]),
                                            (-25.0, 25.0), 60.0)
    fr_r = g["rudder_hinge_fraction"]

    def fin_hinge(h):
        return np.array([g["fin_root_le_x"] - h * tlv - fr_r * (crv - (crv - ctv) * h / hv), 0.0, g["fin_root_z"] - h])

    top, root = fin_hinge(h_rud), fin_hinge(0.0)
    cs["rudder"] = ControlSurface("rudder", select(nw + nh, nc_v, ns_v, frac_v, hvm, fr_r, 1.0, 0.0, h_rud),
                                  root, (root - top) / np.linalg.norm(root - top), (-30.0, 30.0), 120.0)
    cs = {k: cs[k] for k in ("lef_left", "lef_right", "flaperon_left", "flaperon_right", "stab_left",
                             "stab_right", "rudder")}
    mixer = {
        "elevator_deg": {"stab_left": 1.0, "stab_right": 1.0},
        "aileron_deg": {"flaperon_right": 1.0, "flaperon_left": -1.0},
        "rudder_deg": {"rudder": 1.0},
        "lef_deg": {"lef_left": 1.0, "lef_right": 1.0},
    }
    fuselage = f16_body(body_data, x_wing_apex=x_apex) if body else None
    kind = "configuration with the fuselage" if body else "thin-surface configuration"
    return Mesh(surfaces, ref_area=g["S"], ref_span=g["b"], ref_chord=g["cbar"], ref_point=np.zeros(3),
                control_surfaces=cs, mixer=mixer, name="f16",
                description=f"F-16-like {kind}, {nw + nh + nc_v * ns_v} panels",
                separation_params=F16_SEPARATION, body=fuselage)
