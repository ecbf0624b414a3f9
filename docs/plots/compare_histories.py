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
import csv
import sys

HEADER = ["step", "t", "h", "h_mm", "alpha_deg", "cl", "cd", "cm", "inner", "l2_first", "l2_last",
          "max_last", "structure_residual", "converged"]


def read(path):
    try:
        f = open(path, newline="")
    except OSError as e:
        sys.exit(f"{path}: cannot open ({e.strerror})")
    with f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header != HEADER:
            sys.exit(f"{path}:1: expected the lco2d history header {','.join(HEADER)}, found {header}")
        rows = {}
        for line, fields in enumerate(reader, start=2):
            if len(fields) != len(HEADER):
                sys.exit(f"{path}:{line}: expected {len(HEADER)} fields, found {len(fields)}")
            try:
                r = {k: float(v) for k, v in zip(HEADER, fields)}
            except ValueError as e:
                sys.exit(f"{path}:{line}: not a number ({e})")
            rows[int(r["step"])] = r
        return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("reference")
    ap.add_argument("other")
    ap.add_argument("--after", type=int, default=0, help="compare only steps after this one (e.g. the restart step)")
    a = ap.parse_args()
    ref, oth = read(a.reference), read(a.other)
    steps = sorted(s for s in set(ref) & set(oth) if s > a.after)
    if not steps:
        print(f"no common step after {a.after}", file=sys.stderr)
        return 1

    def maxdiff(key):
        return max(abs(ref[s][key] - oth[s][key]) for s in steps)

    def inner(rows):
        return sum(rows[s]["inner"] for s in steps) / len(steps)

    def capped(rows):
        return sum(rows[s]["converged"] == 0 for s in steps)

    n = len(steps)
    print(f"steps {steps[0]}-{steps[-1]} ({n} in both)")
    print(f"max |difference|: h {maxdiff('h_mm'):.3e} mm, alpha {maxdiff('alpha_deg'):.3e} deg, "
          f"c_l {maxdiff('cl'):.3e}, c_m {maxdiff('cm'):.3e}")
    for name, rows in (("reference", ref), ("other", oth)):
        c = capped(rows)
        print(f"{name}: {inner(rows):.1f} inner iterations per step, {c} steps at the cap ({100 * c / n:.1f} %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
