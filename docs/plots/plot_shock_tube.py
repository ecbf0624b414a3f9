#!/usr/bin/python3
"""Plots of the shock_tube example: docs/img/sod.png and docs/img/shu_osher.png.

Reads the CSV profiles that `shock_tube --csv-dir DIR` writes:
  DIR/sod_exact.csv                        x, rho, u, p of the exact solution (2001 points)
  DIR/sod_<scheme>_n<N>.csv                x, rho, u, p, rho_exact, u_exact, p_exact
  DIR/shu_osher_<scheme>_n<N>.csv          x, rho, u, p[, rho_reference]
Run with Debian's /usr/bin/python3 (it has matplotlib):
  /usr/bin/python3 docs/plots/plot_shock_tube.py --csv-dir build/shock_tube_csv --out-dir docs/img
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SCHEMES = [
    ("weno5_lde", "WENO5 + LDE", "tab:red", "o"),
    ("weno5_roe", "WENO5 + Roe", "tab:blue", "s"),
    ("muscl_roe", "MUSCL (van Leer) + Roe", "tab:green", "^"),
]


def read_csv(path):
    if not os.path.exists(path):
        sys.exit(f"plot_shock_tube.py: missing {path} (run shock_tube --csv-dir first)")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def plot_sod(csv_dir, n, out):
    exact = read_csv(os.path.join(csv_dir, "sod_exact.csv"))
    runs = {key: read_csv(os.path.join(csv_dir, f"sod_{key}_n{n}.csv")) for key, *_ in SCHEMES}
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    panels = [
        (axes[0, 0], "rho", "density", None),
        (axes[0, 1], "u", "velocity", None),
        (axes[1, 0], "p", "pressure", None),
        (axes[1, 1], "rho", "density: contact and shock (zoom)", (0.6, 0.9)),
    ]
    for ax, var, title, xlim in panels:
        ax.plot(exact["x"], exact[var], "k-", lw=1.2, label="exact")
        for key, label, color, marker in SCHEMES:
            d = runs[key]
            ax.plot(d["x"], d[var], marker, color=color, ms=3.5, mfc="none", mew=0.8, ls="none", label=label)
        ax.set_title(title)
        ax.set_xlabel("x")
        ax.grid(alpha=0.3)
        if xlim:
            ax.set_xlim(*xlim)
            ax.set_ylim(0.1, 0.46)
    axes[0, 0].legend(loc="lower left", fontsize=9)
    fig.suptitle(f"Sod shock tube, t = 0.2, {n} cells, CFL 0.5 (cell averages vs exact solution)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_shu_osher(csv_dir, n, n_ref, out):
    ref = read_csv(os.path.join(csv_dir, f"shu_osher_weno5_lde_n{n_ref}.csv"))
    runs = {key: read_csv(os.path.join(csv_dir, f"shu_osher_{key}_n{n}.csv")) for key, *_ in SCHEMES}
    fig, axes = plt.subplots(2, 1, figsize=(11, 8))
    for ax, xlim in ((axes[0], None), (axes[1], (0.3, 2.7))):
        ax.plot(ref["x"], ref["rho"], "k-", lw=0.9, label=f"WENO5 + LDE, {n_ref} cells (reference)")
        for key, label, color, marker in SCHEMES:
            if key == "weno5_roe":
                continue  # indistinguishable from WENO5 + LDE at this scale
            d = runs[key]
            ax.plot(d["x"], d["rho"], marker, color=color, ms=3.5, mfc="none", mew=0.8, ls="none",
                    label=f"{label}, {n} cells")
        ax.set_xlabel("x")
        ax.set_ylabel("density")
        ax.grid(alpha=0.3)
        if xlim:
            ax.set_xlim(*xlim)
            ax.set_title("entropy waves behind the shock (zoom)")
    axes[0].legend(loc="lower left", fontsize=9)
    axes[0].set_title(f"Shu-Osher problem, t = 1.8, CFL 0.5")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csv-dir", required=True, help="directory given to shock_tube --csv-dir")
    ap.add_argument("--out-dir", default=os.path.join(os.path.dirname(__file__), "..", "img"))
    ap.add_argument("--sod-cells", type=int, default=100, help="grid of the Sod plot (default 100)")
    ap.add_argument("--shu-osher-cells", type=int, default=200)
    ap.add_argument("--shu-osher-reference", type=int, default=3200)
    a = ap.parse_args()
    os.makedirs(a.out_dir, exist_ok=True)
    sod = os.path.join(a.out_dir, "sod.png")
    so = os.path.join(a.out_dir, "shu_osher.png")
    plot_sod(a.csv_dir, a.sod_cells, sod)
    plot_shu_osher(a.csv_dir, a.shu_osher_cells, a.shu_osher_reference, so)
    print(f"wrote {sod} and {so}")


if __name__ == "__main__":
    main()
