"""The COMSAC paper's study end to end: trims, four coupled flights, Tables 1-6, figures.

:func:`run_study` at Mach 0.6 and 10,000 ft:

1. pre-trim on the HIFI tables, the parent started there and its wake settled, the
   profile drag the lattice lacks taken from the tables there (:func:`~.coupling.profile_drag`),
   real trim on the parent (:func:`~.trim.real_trim`), the restart saved and flown hands
   off for 1 s (:func:`~.restart.verify_restart`);
2. the four maneuvers (:data:`~.maneuvers.STUDY_MANEUVERS`) flown through the FLCS with the
   parent from the restart and with the tables from their trim;
3. Tables 1-4: the parent's measured coefficients against the tables' along the same
   maneuver (:func:`fightersim.metrics.compare`);
4. Tables 5-6: models identified from the parent's flights (and, beside them, from the
   tables' flights, as the paper's Figures 16-17 show both), validated on new maneuvers
   flown on the tables.

Every figure is measured when the study runs; nothing is stored.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..progress import Progress
from .coefficients import LATERAL_COEFFICIENTS, LONGITUDINAL_COEFFICIENTS, coefficient_history
from .coupling import parent_aero, profile_drag
from .figures import plot_inputs, plot_response, save_comparison_plot
from .flights import DEFAULT_DT, fly_restart, fly_tables
from .identification import LATERAL_MODELS, LONGITUDINAL_MODELS, identify, validate
from .maneuvers import STUDY_MANEUVERS, study_maneuver
from .restart import Restart, verify_restart
from .trim import pre_trim, real_trim, settle

__all__ = ["StudySettings", "StudyResult", "run_study", "prepare_restart", "load_published", "TABLES"]

#: table number -> (what it compares, coefficients, the maneuver, the published table's key)
TABLES = {
    1: ("pitch doublet, parent vs HIFI tables", LONGITUDINAL_COEFFICIENTS, "pitch_doublet",
        "table_1_pitch_doublet_cobalt_vs_atlas"),
    2: ("yaw doublet, parent vs HIFI tables", LATERAL_COEFFICIENTS, "yaw_doublet",
        "table_2_yaw_doublet_cobalt_vs_atlas"),
    3: ("longitudinal multisine, parent vs HIFI tables", LONGITUDINAL_COEFFICIENTS, "long_multisine",
        "table_3_longitudinal_multisine_cobalt_vs_atlas"),
    4: ("lateral multisine, parent vs HIFI tables", LATERAL_COEFFICIENTS, "lat_multisine",
        "table_4_lateral_multisine_cobalt_vs_atlas"),
    5: ("model identified from the parent's longitudinal flights, on a new maneuver flown on the tables",
        LONGITUDINAL_COEFFICIENTS, "long_validation", "table_5_identified_longitudinal_model_on_new_maneuver"),
    6: ("model identified from the parent's lateral flights, on a new maneuver flown on the tables",
        LATERAL_COEFFICIENTS, "lat_validation", "table_6_identified_lateral_model_on_new_maneuver"),
}


@dataclass
class StudySettings:
    """What the study flies.

    Attributes
    ----------
    n_panels : int
        Panels of the parent (``f16_configuration``).
    mach, alt, xcg : float
        Condition (Mach, ft) and centre of gravity (fraction of the mean chord).
    dt : float
        Plant step = flow-solver step (s).
    wake_rows : int
        Wake rows of the parent.
    separation : bool
        The parent's strip separation.
    cd0 : float or "pretrim"
        Profile drag added to the parent's own (its fuselage's zero-lift drag build-up);
        0 by default, so the parent is compared with the tables as it is.  ``"pretrim"``
        takes the drag the parent lacks against the tables at the pre-trim (a calibration
        on the database: the CD tables then compare a calibrated parent).
    hifi_data : str, optional
        The HIFI tables' folder (else ``$FIGHTERSIM_HIFI_DATA``).
    mesh : Mesh, optional
        A parent mesh in place of ``f16_configuration(n_panels)``.
    maneuvers : dict of str -> Maneuver, optional
        Replacements for some of the study's maneuvers, by the study's names (shorter
        flights for a quick check).
    """

    n_panels: int = 500
    mach: float = 0.6
    alt: float = 10000.0
    xcg: float = 0.35
    dt: float = DEFAULT_DT
    wake_rows: int = 30
    separation: bool = True
    cd0: object = 0.0
    hifi_data: str | None = None
    mesh: object = None
    maneuvers: dict | None = None


@dataclass
class StudyResult:
    """Everything the study measured.

    Attributes
    ----------
    settings : StudySettings
    pretrim : TrimPoint
        The tables' trim.
    restart : Restart
        The parent's real trim and settled flow.
    cd0 : float
        The profile drag added to the parent.
    verify : dict
        The hands-off check of the restart (``max_rate`` rad/s, ...).
    flights : dict of str -> (TimeHistory, TimeHistory)
        Per maneuver, the parent's and the tables' flights.
    validation_flights : dict of str -> TimeHistory
        The new maneuvers flown on the tables.
    tables : dict of int -> Comparison
        Tables 1-6 (5-6: the parent's models).
    tables_models : dict of int -> Comparison
        Tables 5-6 for the models identified from the tables' own flights.
    fits : dict of str -> dict of str -> LeastSquaresFit
        ``"parent"`` and ``"tables"`` models per coefficient.
    timings : dict of str -> float
        Wall times (s): ``setup``, ``real_trim``, ``verify``, one per coupled flight,
        ``coupled_total`` (the four flights), ``tables_flights``, ``total``; and
        ``coupled_total_cpu``, the process's CPU time over the four flights.
    published : dict
        The paper's Tables 1-6 by number, when found.
    files : list of Path
        What was written.
    """

    settings: StudySettings
    pretrim: object
    restart: Restart
    cd0: float
    verify: dict
    flights: dict = field(default_factory=dict)
    validation_flights: dict = field(default_factory=dict)
    tables: dict = field(default_factory=dict)
    tables_models: dict = field(default_factory=dict)
    fits: dict = field(default_factory=dict)
    timings: dict = field(default_factory=dict)
    published: dict = field(default_factory=dict)
    files: list = field(default_factory=list)

    def table_text(self, number: int, fmt: str = "text") -> str:
        """Table ``number`` (1-6) with the paper's numbers beside ours.

        Parameters
        ----------
        number : int
            1 to 6.
        fmt : {"text", "markdown"}
            Aligned text or Markdown.

        Returns
        -------
        str
        """
        if number not in self.tables:
            raise InputError(f"table {number!r} was not computed; accepted: {sorted(self.tables)}")
        cmp = self.tables[number]
        pub = self.published.get(number)
        title = f"Table {number}: {TABLES[number][0]}"
        body = cmp.to_markdown(published=pub) if fmt == "markdown" else cmp.to_text(published=pub)
        return f"{'### ' if fmt == 'markdown' else ''}{title}\n\n{body}" if fmt == "markdown" else f"{title}\n{body}"

    def summary(self) -> dict:
        """The headline figures as plain numbers (``summary.json``)."""
        rt = self.restart.trim
        out = {"settings": {k: v for k, v in vars(self.settings).items() if k not in ("mesh", "maneuvers")},
               "cd0": self.cd0, "real_trim": {k: list(v) for k, v in rt.changes().items()},
               "real_trim_residual": {"linear_g": rt.residual.linear_g.tolist(),
                                      "angular_rad_s2": rt.residual.angular.tolist()},
               "real_trim_cost": {"iterations": rt.iterations, "evaluations": rt.evaluations,
                                  "flow_steps": rt.steps},
               "verify": {k: v for k, v in self.verify.items() if k != "th"}, "timings": self.timings,
               "tables": {str(n): {c.channel: c.gof() for c in cmp} for n, cmp in self.tables.items()},
               "tables_models": {str(n): {c.channel: c.gof() for c in cmp} for n, cmp in self.tables_models.items()},
               "fits": {who: {name: {"estimates": {k: float(v) for k, v in f.estimates.items()},
                                     "std_errors": {k: float(v) for k, v in f.std_errors.items()}}
                              for name, f in fits.items()} for who, fits in self.fits.items()}}
        return json.loads(json.dumps(out, default=float))

    def report(self) -> str:
        """The study as Markdown: trim, timings, Tables 1-6 beside the paper's."""
        rt = self.restart.trim
        settings, check = self.settings, self.verify
        condition = (f"Mach {settings.mach:g}, {settings.alt:g} ft, xcg {settings.xcg:g}, plant step "
                     f"{settings.dt:g} s; parent profile drag cd0 = {self.cd0:.5f}")
        hands_off = (f"Hands off from the restart for {check['th'].t[-1]:.2f} s: largest rate {check['max_rate']:.3g} "
                     f"rad/s, alpha change {check['max_dalpha_deg']:.3g} deg, nz change {check['max_dnz']:.3g} g.")
        lines = [f"# Virtual flight test: parent ({self.restart.description}) vs HIFI tables", "", condition, "",
                 "## Pre-trim -> real trim", "", "```", rt.table(), "```", "", hands_off, "", "## Run times (s)", ""]
        lines += [f"- {k}: {v:.1f}" for k, v in self.timings.items()]
        lines.append("")
        for n in sorted(self.tables):
            lines += [self.table_text(n, "markdown"), ""]
            if n in self.tables_models:
                note = (f"Table {n} with the model identified from the tables' own flights (the paper's "
                        "ATLAS-based model):")
                lines += [note, "", self.tables_models[n].to_markdown(published=self.published.get(n)), ""]
        return "\n".join(lines)


def load_published(path=None) -> dict:
    """The paper's Tables 1-6 by number (from ``published_figures.json``), or {} if absent.

    Parameters
    ----------
    path : str or Path, optional
        The JSON file; by default ``$FIGHTERSIM_REFERENCE``, else
        ``../shared/data/reference/published_figures.json`` beside the repository, else
        ``reference/published_figures.json`` beside ``$FIGHTERSIM_HIFI_DATA``.

    Returns
    -------
    dict of int -> dict
    """
    candidates = [Path(path)] if path is not None else []
    if path is None:
        if os.environ.get("FIGHTERSIM_REFERENCE"):
            candidates.append(Path(os.environ["FIGHTERSIM_REFERENCE"]))
        candidates.append(Path(__file__).resolve().parents[4] / "shared" / "data" / "reference"
                          / "published_figures.json")
        if os.environ.get("FIGHTERSIM_HIFI_DATA"):
            candidates.append(Path(os.environ["FIGHTERSIM_HIFI_DATA"]).parent / "reference" / "published_figures.json")
    for c in candidates:
        if c.is_file():
            try:
                d = json.loads(c.read_text()).get("comsac_gof_tables", {})
            except (OSError, json.JSONDecodeError):
                continue
            return {n: d[key] for n, (_, _, _, key) in TABLES.items() if key in d}
    if path is not None:
        raise InputError(f"published={str(path)!r}: no such file (the published figures JSON is accepted)")
    return {}


def prepare_restart(f16, settings: StudySettings, progress=None, log=None):
    """Pre-trim, wake settling, profile drag, real trim and the restart.

    Parameters
    ----------
    f16 : F16
        The aircraft on the HIFI tables.
    settings : StudySettings
        The condition and the parent.
    progress : Progress, optional
        Advanced by one per flow-solver step.
    log : callable, optional
        Called with one-line messages.

    Returns
    -------
    (TrimPoint, FlowSolverAero, Restart, float, dict)
        Pre-trim, the coupled aerodynamics, the restart, the profile drag and timings.
    """
    t0 = time.perf_counter()
    tp = pre_trim(f16, settings.mach, settings.alt)
    rho = f16.air_data(tp.x[0], tp.x[11])[2]
    aero = parent_aero(f16, tp.outputs["mach"], settings.n_panels, settings.wake_rows, settings.separation,
                       mesh=settings.mesh, attitude=(tp.x[3], tp.x[4], tp.x[5]), rho=rho)
    if progress is not None:
        aero.step_hook = lambda: progress.update(1)
    timings = {"setup": time.perf_counter() - t0}
    t0 = time.perf_counter()
    u = np.concatenate([tp.u[:4], [tp.outputs["lef_deg"]]])
    c, n, _ = settle(aero, tp.x, u, settings.dt, max_steps=600)
    if settings.cd0 == "pretrim":
        tables_c = [tp.outputs[k] for k in ("Cx", "Cy", "Cz", "Cl", "Cm", "Cn")]
        aero.cd0 = profile_drag(tables_c, c, tp.x[1], tp.x[2])
    else:
        aero.cd0 = float(settings.cd0)
    if log is not None:
        log(f"pre-trim: wake settled in {n} steps; parent profile drag cd0 = {aero.cd0:.5f}")
    rt = real_trim(f16, aero, tp, settings.dt, start_state=aero.save_state())
    timings["real_trim"] = time.perf_counter() - t0
    aero.step_hook = None
    mesh = aero.flow.solver.mesh
    restart = Restart(rt, aero.save_state(), f"{mesh.n_panels} panels, {settings.wake_rows} wake rows, Mach "
                                             f"{tp.outputs['mach']:.3g}, {settings.alt:g} ft")
    return tp, aero, restart, aero.cd0, timings


def run_study(settings: StudySettings | None = None, out=None, progress: bool = False, published=None,
              log=None, plots: bool = True) -> StudyResult:
    """Run the study (see the module docstring).

    Parameters
    ----------
    settings : StudySettings, optional
        Defaults: 500 panels, Mach 0.6, 10,000 ft, xcg 0.35, dt 1/128 s.
    out : str or Path, optional
        Folder for the restart, tables (text, Markdown, CSV), figures, ``report.md`` and
        ``summary.json``; nothing is written without it.
    progress : bool
        A progress bar on stderr over the flow-solver steps.
    published : str or Path, optional
        The published figures JSON (see :func:`load_published`).
    log : callable, optional
        Called with one-line messages.
    plots : bool
        Write the PNG figures (with ``out``).

    Returns
    -------
    StudyResult
    """
    from ..aircraft.f16 import F16

    settings = settings or StudySettings()
    pub = load_published(published)
    out_dir = None
    if out is not None:
        out_dir = Path(out)
        try:
            out_dir.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise InputError(f"out={str(out)!r}: cannot create the folder ({exc.strerror})") from None
    t_start = time.perf_counter()
    f16 = F16(aero="hifi", xcg=settings.xcg, hifi_data=settings.hifi_data)
    replaced = dict(settings.maneuvers or {})
    unknown = sorted(set(replaced) - set(STUDY_MANEUVERS))
    if unknown:
        raise InputError(f"StudySettings.maneuvers: {', '.join(map(repr, unknown))} is not a maneuver of the study; "
                         f"accepted: {', '.join(STUDY_MANEUVERS)}")
    maneuvers = {name: replaced.get(name) or study_maneuver(name) for name in STUDY_MANEUVERS}
    n_flight = sum(round(m.t_final / settings.dt) for m in maneuvers.values())
    bar = Progress(n_flight + 700 + round(1.0 / settings.dt), progress, "vft", "step")  # trim: about 450 steps
    tp, aero, restart, cd0, timings = prepare_restart(f16, settings, bar, log)
    if log is not None:
        log(f"real trim: {restart.trim.iterations} iterations, residual {restart.trim.residual}")
    t0 = time.perf_counter()
    check = verify_restart(f16, restart, aero)
    timings["verify"] = time.perf_counter() - t0
    result = StudyResult(settings, tp, restart, cd0, check, published=pub, timings=timings)
    coupled = coupled_cpu = 0.0
    for name, m in maneuvers.items():
        t0, c0 = time.perf_counter(), time.process_time()
        th_p = fly_restart(f16, restart, aero, inputs=m.inputs, t_final=m.t_final, dt=settings.dt, progress=bar,
                           pilot=m.pilot)
        dt_flight = time.perf_counter() - t0
        coupled_cpu += time.process_time() - c0
        timings[f"parent {name} ({m.t_final:g} s)"] = dt_flight
        coupled += dt_flight
        th_t = fly_tables(f16, tp, inputs=m.inputs, t_final=m.t_final, dt=settings.dt, pilot=m.pilot)
        result.flights[name] = (th_p, th_t)
        if log is not None:
            log(f"{name}: {m.t_final:g} s flown with the parent in {dt_flight:.1f} s ({th_p.status})")
    bar.close()
    timings["coupled_total"] = coupled
    # the process's CPU time over the four flights (all its threads): what a machine with cores to
    # spare would take, which the wall time on a shared machine does not show
    timings["coupled_total_cpu"] = coupled_cpu
    t0 = time.perf_counter()
    for name in ("long_validation", "lat_validation"):
        m = study_maneuver(name)
        result.validation_flights[name] = fly_tables(f16, tp, inputs=m.inputs, t_final=m.t_final, dt=settings.dt)
    timings["tables_flights"] = time.perf_counter() - t0
    from ..metrics import compare

    for n in (1, 2, 3, 4):
        _, coeffs, name, _ = TABLES[n]
        th_p, th_t = result.flights[name]
        ref = coefficient_history(th_t, f16, coeffs)
        test = coefficient_history(th_p, f16, coeffs)
        result.tables[n] = compare(ref, test, channels=list(coeffs), labels=("HIFI tables", "parent"))
    long_p = [result.flights[n][0] for n in ("pitch_doublet", "long_multisine")]
    lat_p = [result.flights[n][0] for n in ("yaw_doublet", "lat_multisine")]
    long_t = [result.flights[n][1] for n in ("pitch_doublet", "long_multisine")]
    lat_t = [result.flights[n][1] for n in ("yaw_doublet", "lat_multisine")]
    result.fits["parent"] = {**identify(long_p, f16, LONGITUDINAL_MODELS), **identify(lat_p, f16, LATERAL_MODELS)}
    result.fits["tables"] = {**identify(long_t, f16, LONGITUDINAL_MODELS), **identify(lat_t, f16, LATERAL_MODELS)}
    for n, models in ((5, LONGITUDINAL_MODELS), (6, LATERAL_MODELS)):
        flight = result.validation_flights[TABLES[n][2]]
        for who, target in (("parent", result.tables), ("tables", result.tables_models)):
            fits = {k: result.fits[who][k] for k in models}
            target[n] = validate(fits, flight, f16, labels=("HIFI tables (new maneuver)", f"model from the {who}"))
    timings["total"] = time.perf_counter() - t_start
    if out_dir is not None:
        result.files = write_outputs(result, out_dir, plots)
    return result


def write_outputs(result: StudyResult, out_dir: Path, plots: bool = True) -> list:
    """Write the restart, tables, figures, report and summary of a study.

    Parameters
    ----------
    result : StudyResult
        The study.
    out_dir : Path
        The folder (exists).
    plots : bool
        Write the PNG figures.

    Returns
    -------
    list of Path
    """
    files = [result.restart.save(out_dir / "restart.pkl")]
    for n, cmp in result.tables.items():
        base = out_dir / f"table_{n}"
        base.with_suffix(".txt").write_text(result.table_text(n, "text") + "\n")
        base.with_suffix(".md").write_text(result.table_text(n, "markdown") + "\n")
        files += [base.with_suffix(".txt"), base.with_suffix(".md"), cmp.to_csv(base.with_suffix(".csv"))]
        if n in result.tables_models:
            files.append(result.tables_models[n].to_csv(out_dir / f"table_{n}_tables_model.csv"))
        if plots:
            files.append(save_comparison_plot(cmp, out_dir / f"table_{n}_coefficients.png",
                                              f"Table {n}: {TABLES[n][0]}"))
    for name, (th_p, th_t) in result.flights.items():  # the flights themselves, for other tools
        files += [th_p.to_csv(out_dir / f"{name}_parent.csv"), th_t.to_csv(out_dir / f"{name}_tables.csv")]
    for name, th in result.validation_flights.items():
        files.append(th.to_csv(out_dir / f"{name}_tables.csv"))
    if plots:
        for name, (th_p, th_t) in result.flights.items():
            files.append(plot_inputs(th_p, th_t, out_dir / f"{name}_inputs.png", title=name))
            files.append(plot_response(th_p, th_t, out_dir / f"{name}_response.png", title=name))
    (out_dir / "report.md").write_text(result.report() + "\n")
    (out_dir / "summary.json").write_text(json.dumps(result.summary(), indent=1))
    files += [out_dir / "report.md", out_dir / "summary.json"]
    return [Path(f) for f in files if f is not None]
