#!/usr/bin/env python3
"""Step-by-step comparison of two lco2d history CSVs (e.g. two continuations of one checkpoint that
differ in one setting: time.drop_orders, time.max_inner, ...).

Both files must have the driver's header
  step,t,h,h_mm,alpha_deg,cl,cd,cm,inner,l2_first,l2_last,max_last,structure_residual,converged
Over the steps present in both (after --after), prints the largest differences in h (mm), alpha (deg),
c_l and c_m, the mean inner iterations per step and the steps whose inner iterations hit the cap
(converged = 0) of each file. Exit status 1 when no step is common.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lco_history  # noqa: E402  (the one reader of history.csv)

PROG = "compare_histories.py"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("reference")
    ap.add_argument("other")
    ap.add_argument("--after", type=int, default=0, help="compare only steps after this one (e.g. the restart step)")
    a = ap.parse_args()
    ref = lco_history.read(a.reference, PROG, min_rows=1)
    oth = lco_history.read(a.other, PROG, min_rows=1)
    common, i_ref, i_oth = np.intersect1d(ref["step"], oth["step"], return_indices=True)
    keep = common > a.after
    i_ref, i_oth = i_ref[keep], i_oth[keep]
    if i_ref.size == 0:
        print(f"{PROG}: no common step after {a.after}", file=sys.stderr)
        return 1
    steps = common[keep].astype(int)

    def maxdiff(key):
        return float(np.max(np.abs(ref[key][i_ref] - oth[key][i_oth])))

    def inner(d, i):
        return float(np.mean(d["inner"][i]))

    def capped(d, i):
        return int(np.sum(d["converged"][i] == 0))

    n = len(steps)
    print(f"steps {steps[0]}-{steps[-1]} ({n} in both)")
    print(f"max |difference|: h {maxdiff('h_mm'):.3e} mm, alpha {maxdiff('alpha_deg'):.3e} deg, "
          f"c_l {maxdiff('cl'):.3e}, c_m {maxdiff('cm'):.3e}")
    for name, d, i in (("reference", ref, i_ref), ("other", oth, i_oth)):
        c = capped(d, i)
        print(f"{name}: {inner(d, i):.1f} inner iterations per step, {c} steps at the cap ({100 * c / n:.1f} %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
