"""The COMSAC paper's virtual-flight-test study with the parent and the HIFI tables.

    FIGHTERSIM_HIFI_DATA=../shared/data/f16_hifi python examples/comsac/vft_study.py --panels 500 --out vft_out

is ``fightersim vft``: pre-trim on the HIFI tables at Mach 0.6 and 10,000 ft, real trim on the
parent (wake settled, restart saved), the pitch doublet, yaw doublet and the longitudinal and
lateral multisines flown through the FLCS with the parent and with the tables, Tables 1-6
beside the paper's numbers and the figures in ``--out`` (docs/vft.md).
"""

from __future__ import annotations

import argparse
import sys

from fightersim import vft


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--panels", type=int, default=500, help="panels of the parent mesh")
    ap.add_argument("--out", default="vft_output", help="output folder")
    ap.add_argument("--no-plots", action="store_true", help="skip the PNG figures")
    args = ap.parse_args(argv)
    result = vft.run_study(vft.StudySettings(n_panels=args.panels), out=args.out, progress=sys.stderr.isatty(),
                           log=lambda m: print(m, file=sys.stderr), plots=not args.no_plots)
    print(result.report())
    return 0


if __name__ == "__main__":
    sys.exit(main())
