#!/usr/bin/env python3
"""Contours of one field at the 10 phases of an LCO cycle (the paper's Fig. 9) from the field snapshots
that lco2d writes after a converged LCO: DIR/snapshots.pvd, a collection of multi-block .vtm files of
structured blocks (.vts) with cell data density, velocity, pressure, Mach, cp, nu_tilde and the moved
grid's points.

  plot_snapshots.py DIR --out PNG [--field Mach] [--history DIR/history.csv] [--window x0 x1 y0 y1]

With --history (the driver's history CSV) each panel's title gives alpha and h at that instant. The
sonic line (Mach = 1) is drawn over every field. Needs the python3-vtk and python3-matplotlib packages.
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lco_history  # noqa: E402  (the one reader of history.csv)

try:
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError:
    sys.exit("plot_snapshots.py needs VTK's Python module (Debian: apt install python3-vtk9)")
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def collection(pvd):
    """(time, path) of each data set of a .pvd collection, in time order."""
    try:
        root = ET.parse(pvd).getroot()
    except (OSError, ET.ParseError) as e:
        sys.exit(f"{pvd}: not a readable .pvd collection ({e})")
    out = []
    for ds in root.iter("DataSet"):
        if "timestep" not in ds.attrib or "file" not in ds.attrib:
            sys.exit(f"{pvd}: a DataSet without timestep or file attribute")
        out.append((float(ds.attrib["timestep"]), os.path.join(os.path.dirname(pvd), ds.attrib["file"])))
    if not out:
        sys.exit(f"{pvd}: no DataSet in the collection")
    return sorted(out)


def blocks(vtm, field):
    """(X, Y, C) per structured block: node coordinates (nj, ni) and the cell field (nj-1, ni-1)."""
    if not os.path.isfile(vtm):
        sys.exit(f"{vtm}: no such file (listed in the .pvd)")
    r = vtk.vtkXMLMultiBlockDataReader()
    r.SetFileName(vtm)
    r.Update()
    mb = r.GetOutput()
    out = []
    it = mb.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        g = it.GetCurrentDataObject()
        ni, nj, _ = g.GetDimensions()
        arr = g.GetCellData().GetArray(field)
        if arr is None:
            names = [g.GetCellData().GetArrayName(k) for k in range(g.GetCellData().GetNumberOfArrays())]
            sys.exit(f"{vtm}: no cell array '{field}' (has {', '.join(names)})")
        p = vtk_to_numpy(g.GetPoints().GetData()).reshape(nj, ni, 3)
        c = vtk_to_numpy(arr).reshape(nj - 1, ni - 1)
        m = vtk_to_numpy(g.GetCellData().GetArray("Mach")).reshape(nj - 1, ni - 1)
        out.append((p[:, :, 0], p[:, :, 1], c, m))
        it.GoToNextItem()
    if not out:
        sys.exit(f"{vtm}: no block")
    return out


def history(path):
    d = lco_history.read(path, "plot_snapshots.py", min_rows=1)
    return d["t"], d["alpha_deg"], d["h_mm"]


def centres(x):
    """Cell-centre values of node coordinates (for the sonic-line contour of cell data)."""
    return 0.25 * (x[:-1, :-1] + x[1:, :-1] + x[:-1, 1:] + x[1:, 1:])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="the run's output directory (holds snapshots.pvd)")
    ap.add_argument("--out", required=True, help="PNG to write")
    ap.add_argument("--field", default="Mach")
    ap.add_argument("--history", help="the run's history.csv (default: RUN/history.csv if present)")
    ap.add_argument("--window", type=float, nargs=4, default=[-0.15, 1.25, -0.45, 0.45], metavar=("X0", "X1", "Y0", "Y1"))
    ap.add_argument("--levels", type=float, nargs=2, metavar=("LO", "HI"), help="colour range (default: the data's)")
    ap.add_argument("--title", default="")
    a = ap.parse_args()

    pvd = os.path.join(a.run, "snapshots.pvd")
    if not os.path.isfile(pvd):
        sys.exit(f"{pvd}: no such file (lco2d writes it after a converged LCO, with output.snapshots on)")
    sets = collection(pvd)
    hist_path = a.history or os.path.join(a.run, "history.csv")
    hist = history(hist_path) if os.path.isfile(hist_path) else None

    data = [(t, blocks(f, a.field)) for t, f in sets]
    x0, x1, y0, y1 = a.window
    lo, hi = a.levels if a.levels else (
        min(float(c.min()) for _, bs in data for _, _, c, _ in bs),
        max(float(c.max()) for _, bs in data for _, _, c, _ in bs))
    n = len(data)
    cols = 5 if n > 4 else n
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(2.9 * cols + 1.0, 2.1 * rows + 0.5), squeeze=False,
                             constrained_layout=True)
    mesh = None
    for k, (t, bs) in enumerate(data):
        ax = axes[k // cols][k % cols]
        for X, Y, C, M in bs:
            # skip blocks wholly outside the window (the far field)
            if X.max() < x0 or X.min() > x1 or Y.max() < y0 or Y.min() > y1:
                continue
            mesh = ax.pcolormesh(X, Y, C, vmin=lo, vmax=hi, cmap="jet", shading="flat", rasterized=True)
            if M.min() < 1.0 < M.max():
                ax.contour(centres(X), centres(Y), M, levels=[1.0], colors="k", linewidths=0.6)
        label = f"({chr(ord('a') + k)}) t = {t:.2f}"
        if hist is not None:
            ht, ha, hh = hist
            label += f"\nalpha {np.interp(t, ht, ha):+.2f} deg, h {np.interp(t, ht, hh):+.2f} mm"
        ax.set_title(label, fontsize=8)
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
        ax.tick_params(labelsize=6)
    for k in range(n, rows * cols):
        axes[k // cols][k % cols].axis("off")
    if mesh is not None:
        fig.colorbar(mesh, ax=axes.ravel().tolist(), shrink=0.9, label=a.field)
    fig.suptitle(a.title or f"{a.field} at {n} phases of a cycle (black: sonic line)", fontsize=10)
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
