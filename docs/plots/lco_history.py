"""The one reader of the LCO driver's history CSV (examples/lco2d, `output.directory`/history.csv) for the
plot scripts of this folder (plot_lco.py, plot_compare.py, plot_modes.py, plot_forced.py, plot_snapshots.py,
compare_histories.py), so that they agree on what a valid history is. The header must be exactly HEADER (lco_history_header in
examples/lco2d/lco2d.hpp); every row must have as many numbers; t must increase strictly (a restart
appended twice would not). Errors name the file and line and stop the script.
"""
import csv
import sys

import numpy as np

HEADER = ["step", "t", "h", "h_mm", "alpha_deg", "cl", "cd", "cm", "inner", "l2_first", "l2_last", "max_last",
          "structure_residual", "converged"]


def fail(prog, message):
    sys.exit(f"{prog}: {message}")


def read(path, prog, min_rows=3):
    """Columns of the history at `path` as numpy arrays keyed by HEADER's names."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail(prog, f"{path}: cannot read ({e.strerror})")
    if not rows or [c.strip() for c in rows[0]] != HEADER:
        got = ",".join(rows[0]) if rows else "an empty file"
        fail(prog, f"{path}:1: expected the lco2d history header '{','.join(HEADER)}', found '{got}'")
    data = []
    for line, r in enumerate(rows[1:], start=2):
        if not r:
            continue
        if len(r) != len(HEADER):
            fail(prog, f"{path}:{line}: expected {len(HEADER)} values, found {len(r)}")
        try:
            data.append([float(v) for v in r])
        except ValueError as e:
            fail(prog, f"{path}:{line}: {e}")
    if len(data) < min_rows:
        fail(prog, f"{path}: {len(data)} rows, at least {min_rows} needed")
    a = np.array(data, dtype=float)
    d = {name: a[:, k] for k, name in enumerate(HEADER)}
    bad = np.nonzero(np.diff(d["t"]) <= 0)[0]
    if bad.size:
        line = int(bad[0]) + 3  # row index k + 1 of the diff -> file line k + 3 (header is line 1)
        fail(prog, f"{path}:{line}: t = {d['t'][bad[0] + 1]:.6g} does not increase (restarted run appended twice?)")
    return d
