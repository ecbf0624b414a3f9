#!/usr/bin/python3
"""Plots of the isentropic-vortex grid study (examples/isentropic_vortex).

Reads the CSV files that `isentropic_vortex --csv-dir DIR` writes and produces
  docs/img/vortex_convergence.png  L1 and Linf density error vs h, reference slopes 2 and 5
  docs/img/vortex_density.png      density and its error after one period on one grid
Run with Debian's /usr/bin/python3 (it has matplotlib):
  /usr/bin/python3 docs/plots/plot_vortex.py --csv-dir /tmp/vortex --out-dir docs/img --n 80 \
      [--probe-summary /tmp/vortex_cfl/summary.json]
--probe-summary adds the runs of another study (its --summary JSON) as open markers, e.g. a
CFL-only run on a finer grid than the default study affords.
"""
import argparse
import csv
import json
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

LABELS = {"weno5_lde": "WENO5+LDE", "weno5_roe": "WENO5+Roe", "muscl_roe": "MUSCL(vanLeer)+Roe"}
STYLE = {"weno5_lde": ("tab:blue", "o", "-"), "weno5_roe": ("tab:green", "s", "--"),
         "muscl_roe": ("tab:red", "^", "-")}


def read_errors(path):
    runs = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            runs.setdefault(row["scheme"], []).append(
                (float(row["h"]), float(row["l1_rho"]), float(row["linf_rho"]), int(row["n"])))
    for k in runs:
        runs[k].sort(key=lambda r: -r[0])
    return runs


def read_summary(path, half_width=10.0):
    runs = {}
    with open(path) as f:
        d = json.load(f)
    for k, v in d.items():
        m = re.fullmatch(r"vortex_(\w+?)_n(\d+)_l1_rho", k)
        if m and v is not None:
            key, n = m.group(1), int(m.group(2))
            runs.setdefault(key, []).append((2 * half_width / n, v, d[f"vortex_{key}_n{n}_linf_rho"], n))
    for k in runs:
        runs[k].sort(key=lambda r: -r[0])
    return runs


def read_field(path):
    d = np.genfromtxt(path, delimiter=",", names=True)
    n = int(round(np.sqrt(d.size)))
    shape = (n, n)  # row-major, i along x
    return (d["x"].reshape(shape), d["y"].reshape(shape), d["rho"].reshape(shape),
            d["rho_exact"].reshape(shape), d["error"].reshape(shape))


def reference_slope(ax, h, e, p, label):
    # over the three finest grids only, anchored below the finest point
    hh = np.array([min(h), 4 * min(h)])
    ax.loglog(hh, e * (hh / min(h)) ** p, color="0.35", ls=":" if p == 2 else "-.", lw=1.4, label=label)


def plot_convergence(runs, out, probe=None):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    for ax, col, name in zip(axes, (1, 2), ("L1", "Linf")):
        for key, rows in runs.items():
            c, m, ls = STYLE.get(key, ("k", "x", "-"))
            h = [r[0] for r in rows]
            e = [r[col] for r in rows]
            ax.loglog(h, e, color=c, marker=m, ls=ls, label=LABELS.get(key, key))
        for key, rows in (probe or {}).items():
            c, m, _ = STYLE.get(key, ("k", "x", "-"))
            ax.loglog([r[0] for r in rows], [r[col] for r in rows], color=c, marker=m, mfc="none", ms=9, ls=":",
                      label=f"{LABELS.get(key, key)}, CFL-only probe")
        # reference slopes through the finest point of the first WENO scheme
        key = "weno5_lde" if "weno5_lde" in runs else next(iter(runs))
        rows = sorted(runs[key] + (probe or {}).get(key, []), key=lambda r: -r[0])
        h = [r[0] for r in rows]
        e_fine = rows[-1][col]
        reference_slope(ax, h, e_fine * 0.5, 2, "slope 2")
        reference_slope(ax, h, e_fine * 0.5, 5, "slope 5")
        ax.set_xlabel("h (box [-10, 10]$^2$)")
        ax.set_ylabel(f"{name} error of density")
        ax.set_title(f"isentropic vortex, one period: {name}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def plot_density(csv_dir, n, schemes, out, zoom=4.0):
    fields = {}
    for key in schemes:
        path = os.path.join(csv_dir, f"vortex_{key}_n{n}.csv")
        if os.path.exists(path):
            fields[key] = read_field(path)
    if not fields:
        raise SystemExit(f"no field files for n = {n} in {csv_dir}")
    first = next(iter(fields.values()))
    x, y, _, exact, _ = first
    h = x[1, 0] - x[0, 0]
    ext = [x[0, 0] - h / 2, x[-1, 0] + h / 2, y[0, 0] - h / 2, y[0, -1] + h / 2]
    ncol = len(fields) + 1
    fig, axes = plt.subplots(2, ncol, figsize=(3.6 * ncol, 7.2))
    vmin, vmax = exact.min(), exact.max()

    def show(ax, data, title, cmap, lo, hi):
        im = ax.imshow(data.T, origin="lower", extent=ext, cmap=cmap, vmin=lo, vmax=hi, interpolation="nearest")
        ax.set_xlim(-zoom, zoom)
        ax.set_ylim(-zoom, zoom)
        ax.set_title(title, fontsize=9)
        ax.set_aspect("equal")
        return im

    im = show(axes[0, 0], exact, f"exact cell averages, n = {n}", "viridis", vmin, vmax)
    fig.colorbar(im, ax=axes[0, 0], fraction=0.046)
    # centre-line cut through the vortex (y closest to 0)
    j = int(np.argmin(np.abs(y[0, :])))
    axes[1, 0].plot(x[:, j], exact[:, j], "k-", lw=1.5, label="exact")
    for c, (key, f) in enumerate(fields.items(), start=1):
        im = show(axes[0, c], f[2], f"{LABELS.get(key, key)}: density", "viridis", vmin, vmax)
        fig.colorbar(im, ax=axes[0, c], fraction=0.046)
        emax = np.abs(f[4]).max()  # own scale per scheme: the WENO5 errors vanish on MUSCL's
        im = show(axes[1, c], f[4], f"{LABELS.get(key, key)}: error, max {emax:.2g}", "RdBu_r", -emax, emax)
        fig.colorbar(im, ax=axes[1, c], fraction=0.046)
        col, m, ls = STYLE.get(key, ("k", "x", "-"))
        axes[1, 0].plot(x[:, j], f[2][:, j], color=col, marker=m, ms=3, ls=ls, lw=1, label=LABELS.get(key, key))
    axes[1, 0].set_xlim(-zoom, zoom)
    axes[1, 0].set_ylim(exact.min() - 0.65 * (exact.max() - exact.min()), exact.max() + 0.05)  # room for the legend
    axes[1, 0].set_title(f"density on y = {y[0, j]:.3g}", fontsize=9)
    axes[1, 0].set_xlabel("x")
    axes[1, 0].legend(fontsize=7, loc="lower right")
    axes[1, 0].grid(alpha=0.3)
    fig.suptitle(f"isentropic vortex after one period (t = 20), {n} x {n} cells on [-10, 10]$^2$ (zoom)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csv-dir", required=True, help="directory given to isentropic_vortex --csv-dir")
    ap.add_argument("--out-dir", default=os.path.join(os.path.dirname(__file__), "..", "img"))
    ap.add_argument("--n", type=int, default=80, help="grid of the density figure")
    ap.add_argument("--probe-summary", help="summary JSON of an extra study, drawn with open markers")
    args = ap.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    runs = read_errors(os.path.join(args.csv_dir, "vortex_errors.csv"))
    probe = read_summary(args.probe_summary) if args.probe_summary else None
    plot_convergence(runs, os.path.join(args.out_dir, "vortex_convergence.png"), probe)
    plot_density(args.csv_dir, args.n, [k for k in LABELS if k in runs], os.path.join(args.out_dir, "vortex_density.png"))


if __name__ == "__main__":
    main()
