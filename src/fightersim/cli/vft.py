"""``fightersim vft [--panels 500] [--out DIR]``: the COMSAC paper's virtual-flight-test study.

Pre-trim on the HIFI tables, real trim on the parent, four coupled maneuvers at Mach 0.6
and 10,000 ft, Tables 1-6 beside the paper's numbers, figures (docs/vft.md).
"""

from __future__ import annotations

import json
import sys

from .messages import HelpFormatter, one_line_errors

__all__ = ["add_subcommand"]

HELP = "virtual flight tests: the parent vs the HIFI tables, Tables 1-6 of the COMSAC paper"


def add_subcommand(sub) -> None:
    """Register ``vft``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        From ``parser.add_subparsers()``.
    """
    p = sub.add_parser("vft", help=HELP, formatter_class=HelpFormatter,
                       description="Pre-trim the F-16 on the HIFI tables at Mach 0.6 and 10,000 ft, real-trim it on "
                                   "the parent vortex lattice (wake settled, restart saved), fly the pitch doublet, "
                                   "yaw doublet and the longitudinal and lateral multisines through the FLCS with "
                                   "the parent and with the tables, and write Tables 1-6 (text, Markdown, CSV) "
                                   "beside the paper's numbers, the figures, report.md and summary.json.  Needs the "
                                   "HIFI tables ($FIGHTERSIM_HIFI_DATA or --hifi-data).")
    one_line_errors(p, "vft")
    p.add_argument("--panels", type=int, default=500, metavar="N", help="panels of the parent mesh (>= 120)")
    p.add_argument("--out", default="vft_output", metavar="DIR",
                   help="output folder, created if needed, relative to the current directory")
    p.add_argument("--hifi-data", metavar="DIR", help="HIFI tables' folder (default: $FIGHTERSIM_HIFI_DATA)")
    p.add_argument("--published", metavar="FILE",
                   help="published_figures.json (default: ../shared/data/reference beside the repository)")
    p.add_argument("--cd0", default="0", metavar="CD0",
                   help="profile drag added to the parent's own (default 0: the parent as it is); 'pretrim' "
                        "takes what it lacks against the tables at the pre-trim")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG figures")
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    p.add_argument("--json", action="store_true", help="print summary.json's content instead of the tables")
    p.set_defaults(func=_main)


def _main(args) -> int:
    from ..errors import InputError
    from ..vft import StudySettings, run_study

    if args.panels < 120:
        raise InputError(f"--panels {args.panels}: the F-16 parent needs at least 120 panels")

    def log(msg):
        print(f"fightersim vft: {msg}", file=sys.stderr)

    if args.cd0 == "pretrim":
        cd0 = "pretrim"
    else:
        try:
            cd0 = float(args.cd0)
        except ValueError:
            raise InputError(f"--cd0={args.cd0!r} is not a number; accepted: a drag coefficient >= 0 or 'pretrim'") \
                from None
        if not (cd0 >= 0.0 and cd0 < 1.0):
            raise InputError(f"--cd0={args.cd0!r} is out of range; accepted: 0 <= cd0 < 1 or 'pretrim'")
    result = run_study(StudySettings(n_panels=args.panels, hifi_data=args.hifi_data, cd0=cd0), out=args.out,
                       progress=not args.no_progress and sys.stderr.isatty(), published=args.published,
                       log=None if args.json else log, plots=not args.no_plots)
    if args.json:
        print(json.dumps(result.summary(), indent=1))
        return 0
    print(result.restart.trim.table())
    print()
    for n in sorted(result.tables):
        print(result.table_text(n))
        print()
    print("run times (s): " + ", ".join(f"{k} {v:.1f}" for k, v in result.timings.items()))
    print(f"wrote {len(result.files)} files to {args.out}")
    return 0
