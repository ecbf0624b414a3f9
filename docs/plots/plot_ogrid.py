#!/usr/bin/python3
"""Plot of an O-grid written by `ogrid --out FILE.xyz`: docs/img/ogrid_nlr7301.png.

Reads a 2D single-block ASCII Plot3D file (first line: number of blocks = 1; then ni nj; then all x,
then all y, i fastest) and draws six panels: the whole domain, the near field, zooms on the leading
and trailing edges, the lower trailing-edge corner, and the aft part with the wake.
Run with Debian's /usr/bin/python3 (it has matplotlib):
  build-grid/examples/ogrid --out build-grid/nlr7301.xyz
  /usr/bin/python3 docs/plots/plot_ogrid.py --grid build-grid/nlr7301.xyz --out docs/img/ogrid_nlr7301.png
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_plot3d_2d(path):
    with open(path) as f:
        tokens = f.read().split()
    if len(tokens) < 3 or int(tokens[0]) != 1:
        sys.exit(f"plot_ogrid.py: {path}: expected a single-block 2D Plot3D file")
    ni, nj = int(tokens[1]), int(tokens[2])
    values = np.array(tokens[3:], dtype=float)
    if values.size != 2 * ni * nj:
        sys.exit(f"plot_ogrid.py: {path}: expected {2 * ni * nj} coordinates, found {values.size}")
    x = values[: ni * nj].reshape(nj, ni)  # i fastest: row j, column i
    y = values[ni * nj :].reshape(nj, ni)
    return x, y


def draw(ax, x, y, box, title):
    nj, ni = x.shape
    kw = dict(color="k", lw=0.35)
    for j in range(nj):
        ax.plot(x[j, :], y[j, :], **kw)
    for i in range(ni):
        ax.plot(x[:, i], y[:, i], **kw)
    ax.fill(x[0, :], y[0, :], color="0.75", zorder=3)
    ax.plot(x[0, :], y[0, :], color="tab:red", lw=0.8, zorder=4)
    ax.set_xlim(box[0], box[1])
    ax.set_ylim(box[2], box[3])
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=9)
    ax.tick_params(labelsize=7)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--grid", required=True, help="ASCII Plot3D file written by ogrid --out")
    ap.add_argument("--out", default="docs/img/ogrid_nlr7301.png")
    ap.add_argument("--title", default="NLR 7301 O-grid")
    args = ap.parse_args()
    x, y = read_plot3d_2d(args.grid)
    nj, ni = x.shape
    r = np.hypot(x[-1, :] - 0.5, y[-1, :]).max() * 1.05
    fig, axes = plt.subplots(2, 3, figsize=(16, 10))
    draw(axes[0, 0], x, y, (0.5 - r, 0.5 + r, -r, r), f"whole domain ({ni} x {nj} nodes)")
    draw(axes[0, 1], x, y, (-0.3, 1.3, -0.55, 0.55), "near field")
    draw(axes[0, 2], x, y, (-0.004, 0.006, -0.005, 0.005), "leading edge")
    draw(axes[1, 0], x, y, (0.9975, 1.0035, -0.0025, 0.0025), "trailing edge")
    draw(axes[1, 1], x, y, (0.99985, 1.00015, -0.00067, -0.00043), "lower trailing-edge corner")
    draw(axes[1, 2], x, y, (0.9, 1.15, -0.07, 0.07), "aft part and wake")
    fig.suptitle(args.title)
    fig.tight_layout()
    fig.savefig(args.out, dpi=90)
    # black lines on white with one red and one grey: a 96-colour palette keeps the file small
    from PIL import Image

    Image.open(args.out).convert("RGB").quantize(colors=96).save(args.out, optimize=True)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
