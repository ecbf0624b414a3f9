#!/usr/bin/python3
"""The amplitude map of a limit cycle: the growth rate per period sigma(A) of the oscillation at
amplitude A, measured from short lco2d runs that start from a steady state at a plunge initial_h
(startup.field = "steady"), and its roots A*, sigma(A*) = 0: the limit cycles, stable where sigma
falls through zero as A grows, unstable where it rises. Per alpha_0 (and any --set key, e.g. the
Mach number) the roots give the bifurcation diagram, A* against alpha_0.

  /usr/bin/python3 examples/lco2d/amplitude_map.py --lco2d build/examples/lco2d \\
      --base examples/lco2d/cases/case_e_193_fast.toml --alpha0 0.75 --initial-h 0.005,0.01,0.02,0.03 \\
      --t-end 160 --skip 1 --refine 2 --jobs 2 --out map_out [--set flow.mach=0.753]

Every run: the base case with [structure] alpha0_deg and initial_h replaced, stop.t_end = --t-end,
the --set overrides, in OUT/<run>/ (its case.toml, run.log, cycles.csv, summary.json); a run with a
summary is not run again (an interrupted map resumes). From its cycles.csv (the driver's cycle
analysis, cycles delimited by stop.lco_reference), after the first --skip cycles: A = the geometric
mean of the plunge amplitudes h (mm), sigma = exp(slope) - 1 of the least-squares line through
ln h against the cycle number (relative growth per period), with its standard error. At least 3
cycles must remain, else the run is reported as too short. Between two neighbouring initial_h whose
sigma change sign, --refine bisections in ln(initial_h) add runs; the root A* is the linear
interpolation of sigma against ln A between the two runs that bracket it. Writes map.csv, map.md,
roots.csv, roots.md and map.png (sigma against A per alpha_0; A* against alpha_0, filled stable,
open unstable). Threads per run: OMP_NUM_THREADS = 1 unless set.
"""
import argparse
import concurrent.futures as cf
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweep import absolutise_paths, check_common, parse_list, pyplot, run_case, set_key  # noqa: E402


def growth(cycles_csv, skip):
    """(A in mm, sigma per period, its standard error, cycles used, pitch amplitude in deg) from a
    cycles.csv, or None when fewer than 3 cycles remain after `skip`."""
    with open(cycles_csv) as f:
        rows = list(csv.DictReader(f))
    for need in ("cycle", "h_mm", "alpha_deg"):
        if rows and need not in rows[0]:
            raise ValueError(f"{cycles_csv}: no column '{need}' (not an lco2d cycles.csv?)")
    rows = rows[skip:]
    if len(rows) < 3:
        return None
    k = [float(r["cycle"]) for r in rows]
    h = [float(r["h_mm"]) for r in rows]
    if min(h) <= 0:
        raise ValueError(f"{cycles_csv}: a plunge amplitude <= 0")
    y = [math.log(v) for v in h]
    n = len(k)
    km, ym = sum(k) / n, sum(y) / n
    sxx = sum((a - km) ** 2 for a in k)
    slope = sum((a - km) * (b - ym) for a, b in zip(k, y)) / sxx
    res = [b - ym - slope * (a - km) for a, b in zip(k, y)]
    se = math.sqrt(sum(r * r for r in res) / (n - 2) / sxx) if n > 2 else float("nan")
    amp = math.exp(ym)
    alpha = math.exp(sum(math.log(max(float(r["alpha_deg"]), 1e-300)) for r in rows) / n)
    return amp, math.exp(slope) - 1, math.exp(slope) * se, n, alpha


def run_one(args, alpha0, h0):
    name = f"a0_{alpha0:+.4f}_h_{h0:.6f}".replace("+", "p").replace("-", "m")
    folder = os.path.join(args.out, name)
    summary = os.path.join(folder, "summary.json")
    if not os.path.exists(summary):
        os.makedirs(folder, exist_ok=True)
        with open(args.base) as f:
            lines = absolutise_paths(f.read().splitlines(), os.path.dirname(os.path.abspath(args.base)))
        set_key(lines, "structure.alpha0_deg", repr(alpha0))
        set_key(lines, "structure.initial_h", repr(h0))
        set_key(lines, "startup.field", '"steady"')
        set_key(lines, "stop.t_end", repr(args.t_end))
        set_key(lines, "output.directory", '"."')
        set_key(lines, "output.label", f'"amplitude map alpha_0 = {alpha0} deg, initial_h = {h0} c"')
        rc = run_case(args, folder, lines)
        if rc != 0 or not os.path.exists(summary):
            return dict(alpha0=alpha0, h0=h0, run=name, status=f"failed (exit {rc}, see {folder}/run.log)")
    cyc = os.path.join(folder, "cycles.csv")
    if not os.path.exists(cyc):
        return dict(alpha0=alpha0, h0=h0, run=name, status=f"no cycles.csv in {folder}")
    g = growth(cyc, args.skip)
    if g is None:
        return dict(alpha0=alpha0, h0=h0, run=name, status=f"too short (fewer than {args.skip + 3} cycles: raise --t-end)")
    amp, sigma, se, n, alpha = g
    return dict(alpha0=alpha0, h0=h0, run=name, status="ok", amp_mm=amp, sigma=sigma, sigma_se=se, cycles=n,
                alpha_deg=alpha)


def roots_of(rows):
    """Sign changes of sigma between neighbouring amplitudes (rows sorted by h0): (lower, upper)."""
    ok = [r for r in rows if r["status"] == "ok"]
    return [(a, b) for a, b in zip(ok, ok[1:]) if (a["sigma"] > 0) != (b["sigma"] > 0)]


def root(a, b):
    """A* and the pitch amplitude there, by linear interpolation of sigma against ln A; stable when
    sigma falls with A."""
    la, lb = math.log(a["amp_mm"]), math.log(b["amp_mm"])
    w = a["sigma"] / (a["sigma"] - b["sigma"])
    amp = math.exp(la + w * (lb - la))
    alpha = math.exp(math.log(a["alpha_deg"]) + w * (math.log(b["alpha_deg"]) - math.log(a["alpha_deg"])))
    slope = (b["sigma"] - a["sigma"]) / (lb - la) if lb != la else float("nan")
    return dict(alpha0=a["alpha0"], amp_mm=amp, alpha_deg=alpha, stable=slope < 0, dsigma_dlnA=slope,
                from_run=a["run"], to_run=b["run"])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lco2d", required=True, help="the lco2d executable")
    ap.add_argument("--base", required=True, help="base case file (TOML)")
    ap.add_argument("--alpha0", required=True, help="comma-separated alpha_0 values [deg]")
    ap.add_argument("--initial-h", required=True, help="comma-separated initial plunges of the steady starts [c], > 0")
    ap.add_argument("--t-end", type=float, required=True, help="end time of every run [c/U_inf]")
    ap.add_argument("--skip", type=int, default=1, help="cycles left out at the start of every run")
    ap.add_argument("--refine", type=int, default=0, help="bisections of every bracket of a root")
    ap.add_argument("--jobs", type=int, default=2, help="runs at the same time (processes)")
    ap.add_argument("--out", default="map_out", help="output folder")
    ap.add_argument("--set", action="append", default=[], help="override section.key=value (repeatable)")
    args = ap.parse_args()
    check_common(args, "amplitude_map.py")
    alpha0s = parse_list(args.alpha0)
    hs = sorted(set(parse_list(args.initial_h)))
    if not hs or min(hs) <= 0:
        sys.exit(f"amplitude_map.py: --initial-h needs values > 0, got '{args.initial_h}'")
    if args.t_end <= 0 or args.skip < 0 or args.refine < 0:
        sys.exit("amplitude_map.py: --t-end must be > 0, --skip and --refine >= 0")
    os.makedirs(args.out, exist_ok=True)

    rows = {a0: [] for a0 in alpha0s}

    def run_all(pairs):
        with cf.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as ex:
            for r in ex.map(lambda p: run_one(args, *p), pairs):
                extra = f", A {r['amp_mm']:.4f} mm, sigma {r['sigma']:+.4%} per period" if r["status"] == "ok" else ""
                print(f"{r['run']}: {r['status']}{extra}", flush=True)
                rows[r["alpha0"]].append(r)
        for a0 in rows:
            rows[a0].sort(key=lambda r: r["h0"])

    run_all([(a0, h) for a0 in alpha0s for h in hs])
    for _ in range(args.refine):
        pairs = [(a0, math.sqrt(a["h0"] * b["h0"])) for a0 in alpha0s for a, b in roots_of(rows[a0])]
        if not pairs:
            break
        run_all(pairs)

    cols = ["alpha0", "h0", "status", "amp_mm", "sigma", "sigma_se", "cycles", "alpha_deg", "run"]
    with open(os.path.join(args.out, "map.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for a0 in alpha0s:
            for r in rows[a0]:
                w.writerow([r.get(c, "") for c in cols])
    with open(os.path.join(args.out, "map.md"), "w") as f:
        f.write("| alpha_0 (deg) | initial h (c) | A (mm) | sigma per period | std. error | alpha (deg) | cycles |\n"
                "|---:|---:|---:|---:|---:|---:|---:|\n")
        for a0 in alpha0s:
            for r in rows[a0]:
                if r["status"] != "ok":
                    f.write(f"| {a0} | {r['h0']} | {r['status']} | | | | |\n")
                else:
                    f.write(f"| {a0} | {r['h0']} | {r['amp_mm']:.4f} | {r['sigma']:+.4%} | {r['sigma_se']:.4%} | "
                            f"{r['alpha_deg']:.4f} | {r['cycles']} |\n")
    found = [root(a, b) for a0 in alpha0s for a, b in roots_of(rows[a0])]
    with open(os.path.join(args.out, "roots.csv"), "w", newline="") as f:
        w = csv.writer(f)
        keys = ["alpha0", "amp_mm", "alpha_deg", "stable", "dsigma_dlnA", "from_run", "to_run"]
        w.writerow(keys)
        for r in found:
            w.writerow([r[k] for k in keys])
    with open(os.path.join(args.out, "roots.md"), "w") as f:
        f.write("| alpha_0 (deg) | A* (mm) | alpha at A* (deg) | stability | d sigma / d ln A |\n|---:|---:|---:|---|---:|\n")
        for r in found:
            f.write(f"| {r['alpha0']} | {r['amp_mm']:.4f} | {r['alpha_deg']:.4f} | "
                    f"{'stable' if r['stable'] else 'unstable'} | {r['dsigma_dlnA']:+.4f} |\n")
    for r in found:
        print(f"alpha_0 = {r['alpha0']} deg: limit cycle at A = {r['amp_mm']:.4f} mm, alpha {r['alpha_deg']:.4f} deg, "
              f"{'stable' if r['stable'] else 'unstable'}", flush=True)
    if not found:
        print("amplitude_map.py: no sign change of sigma between the amplitudes run: no limit cycle bracketed")
    plt = pyplot("amplitude_map.py", "map.csv, roots.csv")
    if plt is None:
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for a0 in alpha0s:
        ok = sorted((r for r in rows[a0] if r["status"] == "ok"), key=lambda r: r["amp_mm"])
        if ok:
            axes[0].errorbar([r["amp_mm"] for r in ok], [100 * r["sigma"] for r in ok],
                             yerr=[100 * r["sigma_se"] for r in ok], fmt="o-", label=f"alpha_0 {a0} deg")
    axes[0].axhline(0, color="k", lw=0.8)
    axes[0].set_xlabel("plunge amplitude A (mm)")
    axes[0].set_ylabel("growth per period sigma (%)")
    axes[0].grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    for stable, style in ((True, "o"), (False, "o")):
        pts = [r for r in found if r["stable"] == stable]
        if pts:
            axes[1].plot([r["alpha0"] for r in pts], [r["amp_mm"] for r in pts], style,
                         mfc=None if stable else "none", color="C0", label="stable" if stable else "unstable")
    axes[1].set_xlabel("alpha_0 (deg)")
    axes[1].set_ylabel("limit-cycle plunge amplitude A* (mm)")
    axes[1].grid(True, alpha=0.3)
    if found:
        axes[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "map.png"), dpi=120)
    print(f"wrote {args.out}/map.csv, map.md, roots.csv, roots.md, map.png")


if __name__ == "__main__":
    main()
