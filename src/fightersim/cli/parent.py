"""Command-line entry points of the parent: ``fightersim parent run|validate``.

The parent is the generic vortex-lattice solver (:mod:`fightersim.uvlm`) composed with
the F-16 configuration and validation (:mod:`fightersim.aircraft.f16.parent`); the command
line is where the two meet.  :mod:`fightersim.cli.main` wires :func:`add_subcommands` into
the main parser.  Scenario file (YAML)::

    mesh: {type: f16, n_panels: 500}          # or rectangular / elliptic / swept + builder args
    solver: {wake_rows: 30, free_wake: false, separation: true, mach: 0.0}
    motion:                                    # one of:
      steady: {speed: 500.0, alpha_deg: 5.0, elevator_deg: -2.0}
      # pitch_oscillation: {speed: 300, mean_deg: 30, amplitude_deg: 15, frequency_hz: 0.8}
      # file: motion.csv                       (columns t, speed, alpha_deg, ...)
      # ramps_and_holds: {seed: 0, speed: 500, variables: {alpha_deg: {range: [0, 15], rate: [5, 20], hold: [0.3, 1.5]}}}
    dt: 0.01
    t_final: 5.0
    output: run.h5                             # HDF5 snapshots (default: the scenario's name + .h5)
    vtu: run_vtu                               # optional ParaView series (a folder)
    plot: run.png                              # optional plot: the motion and the coefficients

Paths, as for ``fightersim run``: the outputs (``output``, ``vtu``, ``plot``) are relative
to the current directory, and ``-o DIR`` puts all of them in ``DIR`` by their names
(created if needed; ``output: runs/a.h5`` goes to ``DIR/a.h5``); inputs (``motion: {file:
...}``) are relative to the scenario file.  Every output target is checked before any work
starts, and so is the memory the mesh needs: a lattice beyond the machine's available
memory is refused with the estimate and the number of panels that fit, one beyond half
of it runs with a warning.
"""

from __future__ import annotations

import argparse
import inspect
import json
import math
import numbers
import sys
import tempfile
import time
from pathlib import Path

from ..errors import (
    FightersimError,
    InputError,
    MeshError,
    ScenarioError,
    SimulationError,
)

__all__ = ["add_subcommands", "run_scenario", "load_scenario", "KNOWN_GAPS", "known_gap"]


_TOP_KEYS = ("mesh", "solver", "motion", "dt", "t_final", "output", "vtu", "plot", "vtu_every")
_REQUIRED = ("motion", "dt", "t_final")
_MOTION_KINDS = ("steady", "pitch_oscillation", "file", "ramps_and_holds")
_MESH_TYPES = ("f16", "rectangular", "elliptic", "swept")
#: the estimate past which a run is warned about (a share of the available memory)
_WARN_SHARE = 0.5

#: checks of ``fightersim parent validate`` that fail for a documented reason: (case, start of
#: the quantity) -> the reason printed beside the row.  These alone failing exit 0.
KNOWN_GAPS = {
    ("f16 vs HIFI", "Cm_alpha"): "known gap: slender-body fuselage, about 20 % short (docs/parent.md, The fuselage)",
}


def known_gap(case: str, quantity: str) -> str:
    """The documented reason a validation check is known to fail, or "" for none.

    Parameters
    ----------
    case : str
        The check's case (``Check.case``).
    quantity : str
        The check's quantity (``Check.quantity``).

    Returns
    -------
    str
    """
    for (c, q), why in KNOWN_GAPS.items():
        if case == c and quantity.startswith(q):
            return why
    return ""


def _err(where: str, key: str, msg: str) -> ScenarioError:
    """The ``FILE: KEY: message`` error of every scenario problem."""
    return ScenarioError(f"{where}: {key}: {msg}")


def _is_number(v) -> bool:
    # the command module imports no numpy: ``fightersim parent --help`` stays light
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _number(sc: dict, key: str, value, accepted: str) -> float:
    """A finite number > 0 from the scenario, or the error naming file, key and value."""
    if not _is_number(value) or not math.isfinite(value) or value <= 0:
        raise _err(sc["_path"], key, f"{value!r} is invalid; accepted: {accepted}")
    return float(value)


def _check_path_value(sc: dict, key: str) -> str | None:
    v = sc.get(key)
    if v is None:
        return None
    if not isinstance(v, str) or not v.strip():
        raise _err(sc["_path"], key, f"{v!r} is invalid; accepted: a file path (string)")
    return v


def load_scenario(path: str | Path) -> dict:
    """Read and check a scenario file.

    The keys, their types and the simple values (``dt``, ``t_final``, ``vtu_every``, the
    output paths, the shape of ``mesh``, ``solver`` and ``motion``) are checked here; the
    mesh, solver and motion arguments are checked when :func:`run_scenario` builds them.

    Parameters
    ----------
    path : str or Path
        YAML file.

    Returns
    -------
    dict
    """
    import yaml

    path = Path(path)
    where = str(path)
    if path.is_dir():
        raise ScenarioError(f"{where}: cannot read the scenario file (it is a directory)")
    try:
        data = path.read_bytes()
    except OSError as e:
        raise ScenarioError(f"{where}: cannot read the scenario file ({e.strerror})") from None
    try:
        text = data.decode("utf-8-sig")
        if "\0" in text:
            raise UnicodeDecodeError("utf-8", data, text.index("\0"), text.index("\0") + 1, "NUL byte")
    except UnicodeDecodeError as e:
        raise ScenarioError(f"{where}: not a text (UTF-8) YAML file: byte {e.start} is "
                            f"{data[e.start:e.start + 1]!r}; accepted: a YAML scenario (see fightersim.cli.parent)"
                            ) from None
    try:
        sc = yaml.safe_load(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        at = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        what = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise ScenarioError(f"{where}: not valid YAML{at}: {what}") from None
    if not isinstance(sc, dict):
        raise ScenarioError(f"{where}: the file must hold a mapping of keys; accepted: {', '.join(_TOP_KEYS)}")
    for key in _REQUIRED:
        if key not in sc:
            raise _err(where, key, f"missing; required: {', '.join(_REQUIRED)}")
    extra = [str(k) for k in sc if str(k) not in _TOP_KEYS]
    if extra:
        raise _err(where, extra[0], f"unknown key; accepted: {', '.join(_TOP_KEYS)}")
    sc["_dir"] = path.resolve().parent
    sc["_path"] = where
    sc["dt"] = _number(sc, "dt", sc["dt"], "a positive time step [s]")
    sc["t_final"] = _number(sc, "t_final", sc["t_final"], "a positive duration [s]")
    for key in ("mesh", "solver"):
        if sc.get(key) is not None and not isinstance(sc[key], dict):
            raise _err(where, key, f"{sc[key]!r} is a {type(sc[key]).__name__}; accepted: a mapping "
                                   f"({key}: {{key: value, ...}})")
    m = sc["motion"]
    if not isinstance(m, dict) or len(m) != 1:
        raise _err(where, "motion", f"{m!r}: exactly one of {', '.join(_MOTION_KINDS)} is accepted")
    ve = sc.get("vtu_every", 10)
    if isinstance(ve, bool) or not isinstance(ve, int) or ve < 1:
        raise _err(where, "vtu_every", f"{ve!r} is invalid; accepted: an integer >= 1 (write every n-th step)")
    for key in ("output", "vtu", "plot"):
        _check_path_value(sc, key)
    return sc


# ---------------------------------------------------------------------------------- mesh
def _builders() -> dict:
    from ..aircraft.f16.parent.configuration import f16_configuration
    from ..uvlm.geometry import elliptic_wing, rectangular_wing, swept_wing

    return {"f16": f16_configuration, "rectangular": rectangular_wing, "elliptic": elliptic_wing,
            "swept": swept_wing}


def _mesh_spec(spec, where: str) -> tuple:
    """(builder, keywords, estimated panels or None): keys checked against the builder's signature."""
    if spec is not None and not isinstance(spec, dict):
        raise _err(where, "mesh", f"{spec!r} is a {type(spec).__name__}; accepted: a mapping such as "
                                  f"{{type: f16, n_panels: 500}}")
    spec = {str(k): v for k, v in (spec or {"type": "f16"}).items()}
    t = spec.pop("type", "f16")
    builders = _builders()
    if t not in builders:
        raise _err(where, "mesh.type", f"{t!r} is not known; accepted: {', '.join(_MESH_TYPES)}")
    params = inspect.signature(builders[t]).parameters
    unknown = [k for k in spec if k not in params]
    if unknown:
        raise _err(where, "mesh", f"{unknown[0]} is not known (type {t}); accepted: {', '.join(params)}, type")
    kw = {k: p.default for k, p in params.items() if p.default is not inspect.Parameter.empty}
    kw.update(spec)
    counts = [kw.get("n_panels")] if t == "f16" else [kw.get("n_chord"), kw.get("n_span")]
    est = None
    if all(isinstance(c, numbers.Integral) and not isinstance(c, bool) and c > 0 for c in counts):
        est = math.prod(int(c) for c in counts)
    return builders[t], spec, est, ("mesh.n_panels" if t == "f16" else "mesh.n_chord x mesh.n_span")


def _memory_check(where: str, n_panels: int, what: str, notes: list, notify) -> dict:
    """Refuse a lattice beyond the available memory; warn past :data:`_WARN_SHARE` of it."""
    from ..uvlm.memory import available_memory, check_lattice_memory, format_bytes

    avail = available_memory()
    try:
        need = check_lattice_memory(n_panels, avail, what)
    except SimulationError as e:
        raise _err(where, "mesh", str(e)) from None
    if avail is not None and need > _WARN_SHARE * avail:
        msg = (f"{where}: mesh: about {n_panels} panels need about {format_bytes(need)} of the "
               f"{format_bytes(avail)} available (influence matrix and LU factors); the set-up grows with the "
               f"cube of the panels and may take minutes, and the machine may swap; fewer panels ({what}) use "
               f"less")
        notes.append(msg)
        if notify is not None:
            notify(msg)
    return {"estimate_bytes": need, "available_bytes": avail}


# ---------------------------------------------------------------------------------- solver
def _solver_params() -> dict:
    from ..uvlm.solver import UVLM

    return {k: p for k, p in inspect.signature(UVLM.__init__).parameters.items()
            if k not in ("self", "mesh") and p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)}


def _check_solver_spec(spec, where: str) -> dict:
    """The ``solver`` section's keywords checked against ``UVLM.__init__`` (names and simple types)."""
    if spec is None:
        return {}
    params = _solver_params()
    unknown = [str(k) for k in spec if str(k) not in params]
    if unknown:
        raise _err(where, "solver", f"{unknown[0]} is not known; accepted: {', '.join(params)}")
    for k, v in spec.items():
        ann = str(params[k].annotation)
        if ann == "bool" and not isinstance(v, bool):
            raise _err(where, f"solver.{k}", f"{v!r} is invalid; accepted: true or false")
        if "float" in ann and not (_is_number(v) or (v is None and "None" in ann)):
            raise _err(where, f"solver.{k}", f"{v!r} is invalid; accepted: a number"
                                             f"{' or null' if 'None' in ann else ''}")
    return dict(spec)


# ---------------------------------------------------------------------------------- motion
def _motion_args(kind: str, args, where: str, required: tuple, optional, numeric) -> dict:
    """Check a motion section: a mapping with the required keys, no others, numbers where needed."""
    key = f"motion.{kind}"
    if not isinstance(args, dict):
        raise _err(where, key, f"{args!r} is a {type(args).__name__}; accepted: a mapping with "
                               f"{', '.join(required)}")
    if optional is not None:
        unknown = [str(k) for k in args if k not in required and k not in optional]
        if unknown:
            raise _err(where, key, f"{unknown[0]} is not known; accepted: {', '.join(required)} (required)"
                                   + (f", {', '.join(optional)} (optional)" if optional else ""))
    missing = [k for k in required if k not in args]
    if missing:
        more = "" if optional is None else f"; optional: {', '.join(optional)}"
        raise _err(where, key, f"{', '.join(missing)} missing; required: {', '.join(required)}{more}")
    for k, v in args.items():
        if (numeric is None or k in numeric) and not (_is_number(v) and math.isfinite(v)):
            raise _err(where, f"{key}.{k}", f"{v!r} is invalid; accepted: a finite number")
    return dict(args)


def _motion(spec, sc: dict):
    from ..uvlm.motion import Motion

    where = sc["_path"]
    (kind, args), = spec.items()
    try:
        if kind == "steady":
            # any other key is a control deflection [deg]; the solver checks the names against the mesh
            args = _motion_args(kind, args, where, ("speed",), None, None)
            return Motion.steady(**args)
        if kind == "pitch_oscillation":
            req = ("speed", "mean_deg", "amplitude_deg", "frequency_hz")
            args = _motion_args(kind, args, where, req, ("n_samples",), req)
            f, dt = args["frequency_hz"], sc["dt"]
            if f * dt >= 0.5:
                raise _err(where, "motion.pitch_oscillation.frequency_hz",
                           f"{f!r} Hz is aliased at dt={dt:g} s ({1 / (f * dt):.3g} steps per period); accepted: "
                           f"a frequency below 1/(2 dt) = {0.5 / dt:g} Hz")
            return Motion.pitch_oscillation(t_final=sc["t_final"] + dt, **args)
        if kind == "file":
            if not isinstance(args, str) or not args.strip():
                raise _err(where, "motion.file", f"{args!r} is invalid; accepted: a file path (string) relative "
                                                 f"to the scenario file")
            return Motion.from_file(Path(sc["_dir"], args))
        if kind == "ramps_and_holds":
            from ..signals.ramps_and_holds import ramps_and_holds

            args = _motion_args(kind, args, where, ("variables",), ("seed", "speed"), ("speed",))
            t, ch = ramps_and_holds(sc["t_final"], sc["dt"], args["variables"], seed=args.get("seed", 0))
            return Motion.from_ramps_and_holds(t, ch, speed=args.get("speed"))
    except InputError as e:
        raise _err(where, f"motion.{kind}", str(e)) from None
    raise _err(where, "motion", f"{kind!r} is not known; accepted: {', '.join(_MOTION_KINDS)}")


# ---------------------------------------------------------------------------------- outputs
def _same_file(a: Path, b: Path) -> bool:
    try:
        return a.resolve() == b.resolve() or (a.exists() and b.exists() and a.samefile(b))
    except OSError:
        return False


def _check_writable(where: str, key: str, target: Path, directory: bool = False) -> None:
    """Refuse an output target that cannot be written, before the run."""
    if directory:
        if target.exists() and not target.is_dir():
            raise _err(where, key, f"{str(target)!r} is an existing file; accepted: a directory (new or existing)")
        parent = target
        while not parent.exists():
            parent = parent.parent
    else:
        if target.is_dir():
            raise _err(where, key, f"{str(target)!r} is a directory; accepted: a file path")
        parent = target.parent
        if not parent.is_dir():
            raise _err(where, key, f"{str(target)!r}: directory {str(parent)!r} does not exist")
    if not parent.is_dir():
        raise _err(where, key, f"{str(target)!r}: {str(parent)!r} is not a directory")
    try:
        with tempfile.TemporaryFile(dir=parent):
            pass
    except OSError as e:
        raise _err(where, key, f"{str(target)!r}: directory {str(parent)!r} is not writable ({e.strerror})") from None


def _output_dir(where: str, output_dir) -> Path | None:
    """The ``-o`` folder, created; refused when it is a file or looks like the snapshot file's name."""
    if output_dir is None:
        return None
    d = Path(output_dir)
    if d.exists() and not d.is_dir():
        raise _err(where, "-o/--output", f"{str(d)!r} is a file; accepted: an output folder (the snapshot file's "
                                         f"name is the scenario's 'output')")
    if not d.exists() and d.suffix.lower() in (".h5", ".hdf5"):
        raise _err(where, "-o/--output", f"{str(d)!r} looks like a file name; -o is the output folder of all "
                                         f"outputs (as for fightersim run); name the snapshot file with the "
                                         f"scenario's 'output'")
    try:
        d.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise _err(where, "-o/--output", f"cannot create the output folder {str(d)!r} ({e.strerror})") from None
    return d


def _placed(value: str, output_dir: Path | None) -> Path:
    """An output path: as given (relative to the current directory), or in ``-o`` by its name."""
    p = Path(value)
    return p if output_dir is None else output_dir / p.name


def _output_targets(sc: dict, output_dir: Path | None) -> dict:
    """Every output target, checked: writable, not the scenario or motion file, a known plot format."""
    where = sc["_path"]
    targets = {"output": _placed(sc.get("output") or Path(sc["_path"]).stem + ".h5", output_dir)}
    for key in ("vtu", "plot"):
        if sc.get(key):
            targets[key] = _placed(sc[key], output_dir)
    mf = sc["motion"].get("file") if isinstance(sc["motion"], dict) else None
    inputs = [("scenario file", Path(sc["_path"]))]
    if isinstance(mf, str):
        inputs.append(("motion file", Path(sc["_dir"], mf)))
    for key in ("output", "plot"):
        if key not in targets:
            continue
        for what, src in inputs:
            if _same_file(targets[key], src):
                raise _err(where, key, f"{str(targets[key])!r} is the {what} itself; refusing to overwrite an "
                                       f"input, choose another path")
        _check_writable(where, key, targets[key])
    if "vtu" in targets:
        _check_writable(where, "vtu", targets["vtu"], directory=True)
    if "plot" in targets:
        from matplotlib.backend_bases import FigureCanvasBase

        formats = FigureCanvasBase.get_supported_filetypes()
        ext = targets["plot"].suffix[1:].lower()
        if ext and ext not in formats:
            raise _err(where, "plot", f"{sc['plot']!r}: format {ext!r} is not supported; accepted extensions: "
                                      f"{', '.join(sorted(formats))}")
    return targets


# ---------------------------------------------------------------------------------- run
def run_scenario(path: str | Path, output_dir: str | Path | None = None, progress: bool = False,
                 notify=None) -> dict:
    """Run a scenario file; write the snapshot file (and VTU/plot if asked).

    Everything that can be checked before the run is, in this order and before any work:
    the scenario's keys and values, the output targets (writable, a plot format matplotlib
    supports, no output onto the scenario or motion file), the solver's keywords, the
    motion, the mesh's keys and the memory its lattice needs (estimated from the mesh
    keys, before the mesh is built).  Outputs are relative to the current directory, or
    in ``output_dir``.

    Parameters
    ----------
    path : str or Path
        Scenario YAML.
    output_dir : str or Path, optional
        Folder of every output (created): the scenario's ``output``, ``vtu`` and ``plot``
        go there by their names.  Default: the paths as given, relative to the current
        directory.
    progress : bool
        Show the set-up and the run's progress on stderr.
    notify : callable, optional
        Called with each warning (one line, ``FILE: KEY: ...``) as soon as it is known,
        e.g. a memory estimate past half of the available memory; the summary's
        ``warnings`` lists them too.

    Returns
    -------
    dict
        Summary: steps, panels, times [s] (``mesh_s``, ``setup_s`` the mesh plus the
        influence matrix and its LU, ``run_s`` the run with its start (samples, the shed
        path's placement, the snapshot file), ``loop_s`` its time loop, ``outputs_s``,
        ``total_s``), ``ms_per_step`` (of the time loop),
        the memory estimate and what was available [bytes], files written, final
        coefficients, warnings.
    """
    t_start = time.perf_counter()
    sc = load_scenario(path)
    where = sc["_path"]
    targets = _output_targets(sc, _output_dir(where, output_dir))
    solver_kw = _check_solver_spec(sc.get("solver"), where)
    motion = _motion(sc["motion"], sc)
    builder, mesh_kw, n_est, what = _mesh_spec(sc.get("mesh"), where)
    notes: list[str] = []
    memory = {"estimate_bytes": None, "available_bytes": None}
    if n_est is not None:
        memory = _memory_check(where, n_est, what, notes, notify)
    stage = "mesh"
    try:
        t0 = time.perf_counter()
        if progress and n_est and n_est >= 2000:
            print(f"set-up: mesh and influence matrix of about {n_est} panels ...", file=sys.stderr, flush=True)
        try:
            mesh = builder(**mesh_kw)
        except (TypeError, InputError, MeshError) as e:
            raise _err(where, "mesh", str(e)) from None
        if n_est is None:  # sizes the builder fills in: checked on the built mesh
            memory = _memory_check(where, mesh.n_panels, what, notes, notify)
        t_mesh = time.perf_counter() - t0
        from ..uvlm.solver import UVLM

        try:
            solver = UVLM(mesh, **solver_kw)
        except SimulationError as e:  # the exact panel count beyond the memory
            raise _err(where, "mesh", str(e)) from None
        except (InputError, MeshError) as e:
            raise _err(where, "solver", str(e)) from None
        t_setup = time.perf_counter() - t0
        stage = "run"
        t0 = time.perf_counter()
        try:
            res = solver.run(motion, dt=sc["dt"], t_final=sc["t_final"], snapshot_path=str(targets["output"]),
                             progress=progress)
        except InputError as e:  # dt against the wake spacing, channels unknown to the mesh, surface limits
            raise _err(where, "dt" if str(e).startswith("dt=") else "motion", str(e)) from None
        except SimulationError as e:  # the run's histories beyond the memory, a non-finite flow
            raise _err(where, "t_final" if "memory" in str(e) else "run", str(e)) from None
        t_run = time.perf_counter() - t0
        stage = "outputs"
        t0 = time.perf_counter()
        files = [str(targets["output"])]
        if "vtu" in targets:
            files += res.write_vtu(str(targets["vtu"]), every=int(sc.get("vtu_every", 10)))[-1:]
        if "plot" in targets:
            import matplotlib.pyplot as plt

            plt.close(res.plot(str(targets["plot"])))
            files.append(str(targets["plot"]))
        t_out = time.perf_counter() - t0
    except MemoryError:
        # the estimates cover the lattice and the histories; anything else running out is
        # named by the stage it happened in, with the advice that fits it
        advice = {"mesh": ("mesh", "use fewer panels"),
                  "run": ("t_final", "ask for fewer steps (a larger dt or a shorter t_final) or fewer panels"),
                  "outputs": ("vtu_every", "write fewer VTU steps (a larger vtu_every) or leave out the plot")}[stage]
        raise _err(where, advice[0], f"out of memory during the {stage} stage; {advice[1]}") from None
    return {"steps": res.n_steps, "n_panels": mesh.n_panels, "t_end_s": float(res.t[res.n_steps - 1]),
            "mesh_s": round(t_mesh, 3), "setup_s": round(t_setup, 3), "run_s": round(t_run, 3),
            "loop_s": round(res.wall_time, 3),
            "ms_per_step": round(1e3 * res.time_per_step, 3), "outputs_s": round(t_out, 3),
            "total_s": round(time.perf_counter() - t_start, 3),
            "memory_estimate_bytes": memory["estimate_bytes"], "memory_available_bytes": memory["available_bytes"],
            "files": files, "final": {k: float(v[res.n_steps - 1]) for k, v in res.coefficients.items()},
            "warnings": notes}


#: the "final:" line: wind-axis forces, then body-axis moments (the body-axis forces Cx, Cy,
#: Cz are in the JSON summary and the snapshot file; printed beside CY they read as a typo)
_FINAL_GROUPS = ((("CL", "CD", "CY"), "wind axes"), (("Cl", "Cm", "Cn"), "body axes, about the reference point"))


def _coef(v: float) -> str:
    """A coefficient to 5 decimals; round-off (a symmetric case's 1e-16) prints as 0."""
    return "0" if abs(v) < 5e-6 else f"{v:.5f}"


def _seconds(s: float) -> str:
    return f"{s:.3g} s" if s < 100 else f"{s:.0f} s ({s / 60:.1f} min)"  # minutes where they matter


def _process_age() -> float | None:
    """Seconds since this process started (Linux ``/proc``), or None: the start-up (Python, imports)
    that a run's own clock cannot see."""
    import os

    try:
        with open("/proc/self/stat", encoding="ascii") as f:
            start_ticks = float(f.read().rsplit(")", 1)[1].split()[19])
        with open("/proc/uptime", encoding="ascii") as f:
            uptime = float(f.read().split()[0])
        return max(uptime - start_ticks / os.sysconf("SC_CLK_TCK"), 0.0)
    except (OSError, ValueError, IndexError):
        return None


def _print_summary(s: dict) -> None:
    print(f"{s['steps']} steps on {s['n_panels']} panels: set-up {_seconds(s['setup_s'])} (mesh "
          f"{_seconds(s['mesh_s'])}, influence matrix and LU {_seconds(s['setup_s'] - s['mesh_s'])}), run "
          f"{_seconds(s['run_s'])} (time loop {_seconds(s['loop_s'])}: {s['ms_per_step']:.3g} ms/step), outputs "
          f"{_seconds(s['outputs_s'])}; total {_seconds(s['total_s'])}"
          + (f" ({_seconds(s['process_s'])} since the process started)" if s.get("process_s") is not None else ""))
    print(f"wrote {', '.join(s['files'])}")
    f = s["final"]
    print(f"final (t = {s['t_end_s']:g} s): " + "; ".join(
        "  ".join(f"{k} {_coef(f[k])}" for k in keys) + f" ({label})" for keys, label in _FINAL_GROUPS))


def _cmd_run(args) -> int:
    def warn(msg: str) -> None:
        print(f"fightersim: warning: {msg}", file=sys.stderr, flush=True)

    try:
        # progress on an interactive terminal unless --no-progress (never into a pipe or a log)
        summary = run_scenario(args.scenario, args.output, progress=not args.no_progress and sys.stderr.isatty(),
                               notify=warn)
    except FightersimError as e:
        print(f"fightersim: error: {e}", file=sys.stderr)
        return 2
    age = _process_age()
    summary["process_s"] = None if age is None else round(age, 2)
    if args.json:
        print(json.dumps(summary))
    else:
        _print_summary(summary)
    return 0


# ---------------------------------------------------------------------------------- validate
def _cmd_validate(args) -> int:
    from ..aircraft.f16.parent.validation import validation_checks as f16_checks
    from ..uvlm import validation as V

    checks = V.run_all(quick=args.quick)
    try:
        checks += f16_checks(args.quick)
    except FightersimError as e:  # HIFI tables missing
        print(f"fightersim: note: F-16 cases skipped ({e})", file=sys.stderr)
    gaps = [known_gap(c.case, c.quantity) for c in checks]
    failed = [c for c, g in zip(checks, gaps) if not c.passed and not g]
    known = [c for c, g in zip(checks, gaps) if not c.passed and g]
    if args.json:
        print(json.dumps([{"case": c.case, "quantity": c.quantity, "measured": float(c.measured),
                           "reference": float(c.reference), "error": float(c.error), "tolerance": c.tolerance,
                           "passed": c.passed, "known_gap": g} for c, g in zip(checks, gaps)]))
    else:
        print(V.format_table(checks, notes=[g if not c.passed else "" for c, g in zip(checks, gaps)]))
        line = f"{sum(c.passed for c in checks)} of {len(checks)} checks pass"
        if known:
            line += (f"; {len(known)} fail{'s' if len(known) == 1 else ''} as documented (known gap"
                     f"{'s' if len(known) > 1 else ''}: {', '.join(c.quantity.split(' ')[0] for c in known)})")
        if failed:
            line += f"; {len(failed)} unexpected failure{'s' if len(failed) > 1 else ''}: exit 1"
        else:
            line += "; no unexpected failure: exit 0"
        print(line)
    return 1 if failed else 0


def add_subcommands(subparsers) -> argparse.ArgumentParser:
    """Add ``parent run`` and ``parent validate`` to an argparse sub-parser collection.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        From ``parser.add_subparsers()``.

    Returns
    -------
    argparse.ArgumentParser
        The ``parent`` parser; each leaf sets ``func(args) -> int`` (exit code), and
        ``parent`` alone prints its help.
    """
    p = subparsers.add_parser("parent", help="high-fidelity UVLM parent: run scenarios, validate",
                              description="The unsteady vortex-lattice parent (docs/parent.md).")
    sub = p.add_subparsers(dest="parent_command", metavar="COMMAND")

    def _help(args) -> int:
        p.print_help()
        return 0

    p.set_defaults(func=_help)
    r = sub.add_parser("run", help="run a scenario file and write the HDF5 snapshot file",
                       description="Run a scenario file (format: see fightersim.cli.parent or docs/parent.md) and "
                                   "write its snapshot file, ParaView series and plot.  Outputs are relative to the "
                                   "current directory, as for fightersim run.")
    r.add_argument("scenario", help="scenario YAML file")
    r.add_argument("-o", "--output", metavar="DIR",
                   help="output folder of every output (created if needed): the scenario's output, vtu and plot "
                        "go there by their names (default: their paths as given, relative to the current "
                        "directory)")
    r.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    r.add_argument("--no-progress", action="store_true",
                   help="no progress on stderr (default: shown on an interactive terminal)")
    r.set_defaults(func=_cmd_run)
    v = sub.add_parser("validate", help="run the validation cases and print measured vs reference",
                       description="Run the classical validation cases and the F-16 against HIFI "
                                   "($FIGHTERSIM_HIFI_DATA); exit 0 when every check passes or only the documented "
                                   "known gaps fail, 1 on any other failure.")
    v.add_argument("--quick", action="store_true",
                   help="coarser meshes, fewer frequencies (default: the full table)")
    v.add_argument("--json", action="store_true", help="print one JSON array")
    v.set_defaults(func=_cmd_validate)
    return p
