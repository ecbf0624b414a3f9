#!/usr/bin/python3
"""Independent check of hilde's VTK XML output with Debian's python3-vtk9 (run with /usr/bin/python3).

usage: read_vts.py FILE...   (.vts, .vtm or .pvd)

Prints, per data set, one line per fact, all numbers with repr() precision:
  dataset <label> <class name>
  points <n>            cells <n>            dims <n0> <n1> <n2>
  bounds <xmin> <xmax> <ymin> <ymax> <zmin> <zmax>
  pointsum <s>          order-sensitive checksum sum_p (p+1) (x + 2 y + 3 z)
  array <cell|point|field> <components> <tuples> <min> <max> <sum> <name, may hold spaces>
        min/max over all components; sum = order-sensitive sum_t sum_c (t+1) (c+1) v
A .pvd is parsed as XML here (ParaView's PVD reader is not part of VTK); each listed file is
then read with VTK and printed as "timestep <t> <file>" followed by its data sets.
Exit status 0 on success, 2 if VTK reported any error or warning, 3 if python3-vtk9 is missing.
"""
import math
import os
import sys
import xml.etree.ElementTree as ET

try:
    from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
    from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataReader, vtkXMLStructuredGridReader
except ImportError as e:
    print(f"python3-vtk9 is not available ({e}); install it with: apt-get install python3-vtk9")
    sys.exit(3)

messages = vtkStringOutputWindow()
vtkOutputWindow.SetInstance(messages)


def array_line(kind, arr):
    ncomp, ntup = arr.GetNumberOfComponents(), arr.GetNumberOfTuples()
    lo, hi, s = math.inf, -math.inf, 0.0
    for t in range(ntup):
        for c in range(ncomp):
            v = arr.GetComponent(t, c)
            lo, hi = min(lo, v), max(hi, v)
            s += (t + 1) * (c + 1) * v
    print(f"array {kind} {ncomp} {ntup} {lo!r} {hi!r} {s!r} {arr.GetName()}")


def describe(label, ds):
    print(f"dataset {label} {ds.GetClassName()}")
    print(f"points {ds.GetNumberOfPoints()}")
    print(f"cells {ds.GetNumberOfCells()}")
    print("dims " + " ".join(str(d) for d in ds.GetDimensions()))
    print("bounds " + " ".join(repr(b) for b in ds.GetBounds()))
    s = 0.0
    for p in range(ds.GetNumberOfPoints()):
        x, y, z = ds.GetPoint(p)
        s += (p + 1) * (x + 2 * y + 3 * z)
    print(f"pointsum {s!r}")
    for kind, data in (("cell", ds.GetCellData()), ("point", ds.GetPointData()), ("field", ds.GetFieldData())):
        for k in range(data.GetNumberOfArrays()):
            array_line(kind, data.GetAbstractArray(k))


def read(path):
    if path.endswith(".vtm"):
        r = vtkXMLMultiBlockDataReader()
        r.SetFileName(path)
        r.Update()
        mb = r.GetOutput()
        print(f"blocks {mb.GetNumberOfBlocks()}")
        for b in range(mb.GetNumberOfBlocks()):
            blk = mb.GetBlock(b)
            if blk is None:
                print(f"missing block {b}")
                sys.exit(2)
            describe(f"{path}#{b}", blk)
    else:
        r = vtkXMLStructuredGridReader()
        r.SetFileName(path)
        r.Update()
        describe(path, r.GetOutput())


def main(paths):
    for path in paths:
        if not os.path.isfile(path):
            print(f"no such file: {path}")
            return 2
        if path.endswith(".pvd"):
            root = ET.parse(path).getroot()
            if root.get("type") != "Collection":
                print(f"{path}: not a VTK Collection")
                return 2
            folder = os.path.dirname(path)
            for ds in root.iter("DataSet"):
                f = os.path.join(folder, ds.get("file"))
                print(f"timestep {float(ds.get('timestep'))!r} {ds.get('file')}")
                read(f)
        else:
            read(path)
    text = messages.GetOutput()
    if text:
        print("VTK reported: " + " | ".join(text.split("\n")))
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
