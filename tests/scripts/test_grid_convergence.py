#!/usr/bin/python3
"""Test of examples/steady_airfoil/grid_convergence.py on synthetic grid families of known behaviour.

  test_grid_convergence.py PATH/TO/grid_convergence.py

Each family is written as a CSV table or as steady_airfoil-like summary JSON files in a temporary
folder, the script is run as a program (as a user would run it), and its --json output and its text
are checked: the observed order and the extrapolated value of power laws f = f_ext + C h^p with
h = (A / N)^(1/2), the detection of oscillatory and divergent sets, the least-squares fit over four
grids, and the errors (exit status 2 and a message naming the file and what was expected) for bad
input. Exit status 0 when every check passes, 1 otherwise.
"""
import importlib.util
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_checks import check, verdict  # noqa: E402

SCRIPT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "steady_airfoil", "grid_convergence.py")



def close(a, b, tol):
    return a is not None and b is not None and abs(a - b) <= tol


def run(*args):
    p = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True, timeout=60)
    return p.returncode, p.stdout, p.stderr


def h_of(cells, area):
    return (area / cells) ** 0.5


def write_csv(path, cells, area, laws, header="cells,cl,cd,cm"):
    """laws: one function of h per coefficient column."""
    with open(path, "w") as f:
        f.write("# synthetic family\n" + header + "\n")
        for n in cells:
            h = h_of(n, area)
            f.write(",".join([str(n)] + [repr(law(h)) for law in laws]) + "\n")


def write_summary(path, cells, values, **extra):
    d = {"case": "synthetic", "model": "euler", "scheme": "WENO5+LDE", "mach": 0.768, "alpha_deg": -0.2,
         "cells": cells, "stop_reason": "converged", "iterations": 100}
    d.update(values)
    d.update(extra)
    with open(path, "w") as f:
        json.dump(d, f)


def analyse(tmp, name, args):
    out = os.path.join(tmp, name + ".json")
    rc, so, se = run(*args, "--json", out)
    check(rc == 0, f"{name}: exit status 0 (got {rc}; stderr: {se.strip()})")
    if rc != 0:
        return None, so
    with open(out) as f:
        return json.load(f), so


def main():
    with tempfile.TemporaryDirectory() as tmp:
        # 1. Three grids, unequal ratios r21 = 48/36, r32 = 36/24 (h = 1/2, 2/3, 1 with A = 576):
        #    cl second order, cd first order, cm oscillatory.
        area = 576.0
        cells = [576, 1296, 2304]
        path = os.path.join(tmp, "three.csv")
        sign = {h_of(n, area): (-1) ** i for i, n in enumerate(cells)}
        write_csv(path, cells, area, [lambda h: 0.3 + 0.02 * h ** 2, lambda h: 0.02 + 0.01 * h,
                                      lambda h: -0.1 + 0.003 * sign[h] * h ** 2])
        res, text = analyse(tmp, "three", ["--csv", path, "--area", str(area)])
        if res:
            check(close(res["r21"], 4.0 / 3.0, 1e-12) and close(res["r32"], 1.5, 1e-12),
                  f"three: r21 = 4/3, r32 = 3/2 (got {res['r21']}, {res['r32']})")
            cl, cd, cm = (res["coefficients"][k] for k in ("cl", "cd", "cm"))
            check(close(cl["p"], 2.0, 1e-6), f"three: cl p = 2 (got {cl['p']})")
            check(close(cl["phi_ext21"], 0.3, 1e-6), f"three: cl f_ext = 0.3 (got {cl['phi_ext21']})")
            check(close(cl["phi_ext32"], 0.3, 1e-6), f"three: cl f_ext32 = 0.3 (got {cl['phi_ext32']})")
            check(cl["convergence"] == "monotone", f"three: cl monotone (got {cl['convergence']})")
            check(cl["p_iterations"] > 1, "three: unequal ratios need the fixed-point iteration")
            # GCI_fine21 = 1.25 |f2 - f1| / (f1 (r21^p - 1)): here the exact error is 0.02 h1^2, so
            # GCI_fine21 * f1 = 1.25 * 0.02 * 0.25
            check(close(cl["gci_fine21_abs"], 1.25 * 0.02 * 0.25, 1e-9),
                  f"three: cl GCI21 band = 1.25 * exact error (got {cl['gci_fine21_abs']})")
            check(close(cl["gci_fine21"], 1.25 * 0.02 * 0.25 / (0.3 + 0.02 * 0.25), 1e-9),
                  f"three: cl relative GCI21 (got {cl['gci_fine21']})")
            check(close(cd["p"], 1.0, 1e-6), f"three: cd p = 1 (got {cd['p']})")
            check(close(cd["phi_ext21"], 0.02, 1e-6), f"three: cd f_ext = 0.02 (got {cd['phi_ext21']})")
            check(cd["convergence"] == "monotone", f"three: cd monotone (got {cd['convergence']})")
            check(cm["convergence"] == "oscillatory", f"three: cm oscillatory (got {cm['convergence']})")
            check(close(cm["half_range"], 0.5 * (max(cm[k] for k in ("phi1", "phi2", "phi3"))
                                                  - min(cm[k] for k in ("phi1", "phi2", "phi3"))), 1e-15),
                  "three: cm half range")
            check(res["least_squares"] is None, "three: no least-squares fit with 3 grids")
            check("oscillatory" in text and "cm:" in text, "three: the text reports cm as oscillatory")
            check([g["cells"] for g in res["grids"]] == [2304, 1296, 576], "three: grids sorted finest first")

        # 2. Ratios for which the plain fixed-point iteration diverges (r21 = 1.1, r32 = 2): the
        #    fallback must still find p = 2; and the same family given coarse to fine and fine to coarse.
        cells = [10000, 40000, 48400]
        path = os.path.join(tmp, "ratios.csv")
        write_csv(path, cells, 1.0, [lambda h: 0.3 + 0.02 * (100 * h) ** 2, lambda h: 0.05 - 0.4 * h,
                                     lambda h: 0.1], header="cells,cl,cd,cm")
        res, _ = analyse(tmp, "ratios", ["--csv", path])
        if res:
            cl, cd, cm = (res["coefficients"][k] for k in ("cl", "cd", "cm"))
            check(close(res["r21"], 1.1, 1e-12) and close(res["r32"], 2.0, 1e-12), "ratios: r21 = 1.1, r32 = 2")
            check(close(cl["p"], 2.0, 1e-6), f"ratios: cl p = 2 (got {cl['p']}, {cl['p_method']})")
            check(close(cl["phi_ext21"], 0.3, 1e-6), f"ratios: cl f_ext = 0.3 (got {cl['phi_ext21']})")
            check(close(cd["p"], 1.0, 1e-6), f"ratios: cd p = 1 (got {cd['p']})")
            check(close(cd["phi_ext21"], 0.05, 1e-6), f"ratios: cd f_ext = 0.05 (got {cd['phi_ext21']})")
            check(cm["convergence"] == "unchanged" and cm["p"] is None, "ratios: constant cm is 'unchanged'")
        rev = os.path.join(tmp, "ratios_rev.csv")
        write_csv(rev, cells[::-1], 1.0, [lambda h: 0.3 + 0.02 * (100 * h) ** 2, lambda h: 0.05 - 0.4 * h,
                                          lambda h: 0.1])
        res2, _ = analyse(tmp, "ratios_rev", ["--csv", rev])
        if res and res2:
            check(res2["coefficients"]["cl"]["p"] == res["coefficients"]["cl"]["p"],
                  "ratios: fine-to-coarse input gives the same result as coarse-to-fine")

        # 3. Equal ratios (r = 2): p in closed form.
        path = os.path.join(tmp, "equal.csv")
        write_csv(path, [100, 400, 1600], 1.0, [lambda h: 1.0 + 5.0 * h ** 3, lambda h: 0.02 + h, lambda h: h])
        res, _ = analyse(tmp, "equal", ["--csv", path])
        if res:
            cl = res["coefficients"]["cl"]
            check(close(cl["p"], 3.0, 1e-9) and cl["p_iterations"] == 0, f"equal: p = 3 in closed form (got {cl['p']})")
            check(close(cl["phi_ext21"], 1.0, 1e-9), "equal: f_ext = 1")
            cm = res["coefficients"]["cm"]
            check(close(cm["phi_ext21"], 0.0, 1e-12) and cm["gci_fine21"] is not None,
                  "equal: f_ext = 0 for f = h")

        # 4. Monotone divergence: f = 0.3 + 0.002 / h.
        path = os.path.join(tmp, "divergent.csv")
        write_csv(path, [576, 1296, 2304], 576.0, [lambda h: 0.3 + 0.002 / h, lambda h: 0.3 + 0.002 * h,
                                                   lambda h: 0.3 + 0.002 * h])
        res, text = analyse(tmp, "divergent", ["--csv", path, "--area", "576"])
        if res:
            c = res["coefficients"]["cl"]
            check(c["convergence"] == "divergent", f"divergent: cl reported divergent (got {c['convergence']})")
            check("divergence" in text, "divergent: the text says so")
            check(res["coefficients"]["cd"]["convergence"] == "monotone", "divergent: cd is monotone")

        # 5. Four summary files (r = 1.5, 4/3, 1.25): the three finest give the estimate, the
        #    least-squares fit over all four recovers f_ext and p; the summaries are given coarse first.
        cells = [1024, 2304, 4096, 6400]
        files = []
        for n in cells:
            h = h_of(n, 1.0)
            f = os.path.join(tmp, f"summary_{n}.json")
            write_summary(f, n, {"cl": 0.3 + 0.02 * (32 * h) ** 2, "cd": 0.03 + 0.004 * (32 * h) ** 1.5,
                                 "cm": -0.17 - 0.01 * (32 * h)})
            files.append(f)
        res, text = analyse(tmp, "four", files)
        if res:
            check(res["estimate_grids"] == [1, 2, 3] and res["grids"][0]["cells"] == 6400,
                  "four: estimate from the three finest grids")
            check("three finest grids 1, 2, 3 of 4" in text, "four: the text says which grids are used")
            check("over all 4 grids" in text, "four: the text says the fit is over all grids")
            ls = res["least_squares"]
            check(ls is not None, "four: least-squares fit present")
            if ls:
                for k, fe, p in (("cl", 0.3, 2.0), ("cd", 0.03, 1.5), ("cm", -0.17, 1.0)):
                    check(close(ls[k]["f_ext"], fe, 1e-7) and close(ls[k]["p"], p, 1e-4),
                          f"four: fit of {k}: f_ext {fe}, p {p} (got {ls[k]['f_ext']}, {ls[k]['p']})")
                    check(close(res["coefficients"][k]["p"], p, 1e-6), f"four: three-grid p of {k} = {p}")
            check(len(res["triplets"]) == 2 and close(res["triplets"][1]["cd"]["p"], 1.5, 1e-6),
                  "four: the coarser triplet is estimated too")

        # 6. Bad input: exit status 2 and a message that names the problem.
        rc, so, se = run("--csv", os.path.join(tmp, "none.csv"))
        check(rc == 2 and "none.csv" in se, f"missing file: status 2, named (got {rc}: {se.strip()})")
        rc, so, se = run(*files[:2])
        check(rc == 2 and "2 grids" in se and "at least 3" in se, f"two grids: status 2 (got {rc}: {se.strip()})")
        rc, so, se = run(files[0], files[2], files[1])
        check(rc == 2 and "not monotone" in se, f"non-monotone cells: status 2 (got {rc}: {se.strip()})")
        rc, so, se = run(files[0], files[1], files[1])
        check(rc == 2 and "same cell count" in se, f"repeated grid: status 2 (got {rc}: {se.strip()})")
        bad = os.path.join(tmp, "no_cd.json")
        write_summary(bad, 9000, {"cl": 0.3, "cm": -0.1})
        rc, so, se = run(*files[:3], bad)
        check(rc == 2 and "no_cd.json" in se and "'cd' is missing" in se and "cells, cl, cd, cm" in se,
              f"missing key: status 2, file and key named (got {rc}: {se.strip()})")
        bad = os.path.join(tmp, "no_cells.json")
        write_summary(bad, 9000, {"cl": 0.3, "cd": 0.02, "cm": -0.1})
        with open(bad) as f:
            d = json.load(f)
        del d["cells"]
        with open(bad, "w") as f:
            json.dump(d, f)
        rc, so, se = run(*files[:3], bad)
        check(rc == 2 and "no_cells.json" in se and "'cells' is missing" in se,
              f"missing cells: status 2 ({se.strip()})")
        other = os.path.join(tmp, "other_mach.json")
        write_summary(other, 9000, {"cl": 0.3, "cd": 0.02, "cm": -0.1}, mach=0.7)
        rc, so, se = run(*files, other)
        check(rc == 2 and "other_mach.json" in se and "mach" in se, f"mixed cases: status 2 ({se.strip()})")
        txt = os.path.join(tmp, "text.json")
        with open(txt, "w") as f:
            f.write("cells,cl\n")
        rc, so, se = run(*files[:2], txt)
        check(rc == 2 and "text.json" in se and "JSON" in se, f"not JSON: status 2 ({se.strip()})")
        path = os.path.join(tmp, "no_cm.csv")
        with open(path, "w") as f:
            f.write("cells,cl,cd\n100,1,2\n400,1,2\n1600,1,2\n")
        rc, so, se = run("--csv", path)
        check(rc == 2 and "no_cm.csv:1" in se and "'cm'" in se, f"csv without cm: status 2 ({se.strip()})")
        path = os.path.join(tmp, "bad_number.csv")
        with open(path, "w") as f:
            f.write("cells,cl,cd,cm\n100,1,2,3\n400,1,x,3\n1600,1,2,3\n")
        rc, so, se = run("--csv", path)
        check(rc == 2 and "bad_number.csv:3" in se and "'cd'" in se, f"csv bad number: status 2 ({se.strip()})")
        rc, so, se = run()
        check(rc == 2 and "no input" in se, "no input: status 2")

        # 7. The plot (where matplotlib is available).
        if importlib.util.find_spec("matplotlib") is not None:
            png = os.path.join(tmp, "gc.png")
            rc, so, se = run(*files, "--plot", png)
            ok = rc == 0 and os.path.exists(png)
            if ok:
                with open(png, "rb") as f:
                    ok = f.read(8) == b"\x89PNG\r\n\x1a\n"
            check(ok, f"plot: a PNG is written ({se.strip()})")
        else:
            print("note: matplotlib not importable by this interpreter; the --plot check is skipped")

    return verdict()


if __name__ == "__main__":
    sys.exit(main())
