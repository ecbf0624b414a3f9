#!/usr/bin/python3
"""The paper's "procedure 2" as a sweep: lco2d runs over a grid of (alpha_0, initial AoA), as parallel
processes, results tabulated (sweep.csv, sweep.md) and plotted (amplitude vs alpha_0, one line per
initial AoA), so the bifurcation behaviour (the LCO amplitude's dependence on the start) can be
studied.

  /usr/bin/python3 examples/lco2d/sweep.py --lco2d build/examples/lco2d \\
      --base examples/lco2d/cases/case_e.toml --alpha0 0.68,0.70,0.75 --aoa 0,0.05 \\
      --jobs 2 --out sweep_out [--set stop.t_end=600] [--set grid.ni=97 --set grid.nj=49]

Every run gets its own case file (the base file with [structure] alpha0_deg and initial_pitch_deg
replaced, --set overrides applied; written to OUT/<run>/case.toml) and output folder, and its summary
JSON; a run that exists already with a summary is not run again (so an interrupted sweep resumes:
the lco2d checkpoint of an unfinished run is continued with --restart). Threads per run:
OMP_NUM_THREADS = 1 unless set. The table lists per run: the LCO status, amplitudes h (mm) and alpha
(deg), frequency (Hz), phase, mean c_l and c_m, and the number of cycles analysed.
"""
import argparse
import concurrent.futures as cf
import csv
import json
import os
import re
import subprocess
import sys


def parse_list(text):
    return [float(x) for x in text.split(",") if x.strip()]


def toml_value(text):
    """A --set value as TOML: numbers and booleans as they are, anything else quoted."""
    if re.fullmatch(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?", text) or text in ("true", "false"):
        return text
    if text.startswith("[") or text.startswith('"'):
        return text
    return '"' + text.replace('"', '\\"') + '"'


def set_key(lines, dotted, value):
    """Sets section.key = value in the TOML lines (adds the section or the key if missing)."""
    section, key = dotted.rsplit(".", 1)
    header = "[" + section + "]"
    start = None
    for i, line in enumerate(lines):
        if line.strip() == header:
            start = i
            break
    if start is None:
        lines += ["", header, f"{key} = {value}"]
        return
    end = len(lines)
    for i in range(start + 1, len(lines)):
        if lines[i].strip().startswith("["):
            end = i
            break
    for i in range(start + 1, end):
        if re.match(rf"\s*{re.escape(key)}\s*=", lines[i]):
            lines[i] = f"{key} = {value}"
            return
    lines.insert(start + 1, f"{key} = {value}")


def absolutise_paths(lines, base_dir):
    """Relative file paths of the base case are relative to its folder: make them absolute."""
    out = []
    for line in lines:
        m = re.match(r'(\s*(coordinates|grid_file)\s*=\s*")([^"]+)(".*)', line)
        if m and not os.path.isabs(m.group(3)):
            line = m.group(1) + os.path.normpath(os.path.join(base_dir, m.group(3))) + m.group(4)
        out.append(line)
    return out


def check_common(args, who):
    """Exits with a message when the lco2d executable or the base case is missing or a --set is malformed."""
    if not os.path.exists(args.lco2d):
        sys.exit(f"{who}: no lco2d executable at {args.lco2d}")
    if not os.path.exists(args.base):
        sys.exit(f"{who}: no base case {args.base}")
    for item in args.set:
        if "=" not in item or "." not in item.split("=", 1)[0]:
            sys.exit(f"{who}: --set expects section.key=value, got '{item}'")


def pyplot(who, written):
    """matplotlib.pyplot on the Agg back-end, or None (saying so) when matplotlib is missing."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print(f"{who}: matplotlib missing: no plot ({written} written)")
        return None
    return plt


def run_case(args, folder, lines):
    """Writes folder/case.toml (the base lines, --set overrides applied) and runs lco2d on it there
    (continuing its checkpoint when one is left), the log in folder/run.log; returns the exit code."""
    for item in args.set:
        k, v = item.split("=", 1)
        set_key(lines, k.strip(), toml_value(v.strip()))
    with open(os.path.join(folder, "case.toml"), "w") as f:
        f.write("\n".join(lines) + "\n")
    cmd = [os.path.abspath(args.lco2d), "--case", "case.toml", "--summary", "summary.json"]
    if os.path.exists(os.path.join(folder, "checkpoint.bin")):
        cmd += ["--restart", "checkpoint.bin"]
    env = dict(os.environ)
    env.setdefault("OMP_NUM_THREADS", "1")
    with open(os.path.join(folder, "run.log"), "a") as log:
        return subprocess.call(cmd, cwd=folder, stdout=log, stderr=subprocess.STDOUT, env=env)


def run_one(args, alpha0, aoa):
    name = f"a0_{alpha0:+.4f}_aoa_{aoa:+.4f}".replace("+", "p").replace("-", "m")
    folder = os.path.join(args.out, name)
    summary = os.path.join(folder, "summary.json")
    if os.path.exists(summary):
        with open(summary) as f:
            return name, alpha0, aoa, json.load(f), "cached"
    os.makedirs(folder, exist_ok=True)
    with open(args.base) as f:
        lines = absolutise_paths(f.read().splitlines(), os.path.dirname(os.path.abspath(args.base)))
    set_key(lines, "structure.alpha0_deg", repr(alpha0))
    set_key(lines, "structure.initial_pitch_deg", repr(aoa))
    set_key(lines, "output.directory", '"."')
    set_key(lines, "output.label", f'"sweep alpha_0 = {alpha0} deg, initial AoA = {aoa} deg"')
    rc = run_case(args, folder, lines)
    if rc != 0 or not os.path.exists(summary):
        return name, alpha0, aoa, None, f"failed (exit {rc}, see {folder}/run.log)"
    with open(summary) as f:
        return name, alpha0, aoa, json.load(f), "ran"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lco2d", required=True, help="the lco2d executable")
    ap.add_argument("--base", required=True, help="base case file (TOML)")
    ap.add_argument("--alpha0", required=True, help="comma-separated alpha_0 values [deg]")
    ap.add_argument("--aoa", default="0", help="comma-separated initial AoA values [deg]")
    ap.add_argument("--jobs", type=int, default=2, help="runs at the same time (processes)")
    ap.add_argument("--out", default="sweep_out", help="output folder")
    ap.add_argument("--set", action="append", default=[], help="override section.key=value (repeatable)")
    args = ap.parse_args()
    check_common(args, "sweep.py")
    os.makedirs(args.out, exist_ok=True)
    grid = [(a0, aoa) for a0 in parse_list(args.alpha0) for aoa in parse_list(args.aoa)]
    results = []
    with cf.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as ex:
        futures = [ex.submit(run_one, args, a0, aoa) for a0, aoa in grid]
        for fut in cf.as_completed(futures):
            name, a0, aoa, s, how = fut.result()
            print(f"{name}: {how}" + (f", {s.get('lco_status')}, h {s.get('h_mm'):.4f} mm, alpha "
                                     f"{s.get('alpha_deg'):.4f} deg" if s else ""), flush=True)
            results.append((a0, aoa, name, s, how))
    results.sort()
    cols = ["alpha0_deg", "initial_pitch_deg", "lco_status", "lco_converged", "h_mm", "alpha_deg", "frequency_hz",
            "phase_deg", "mean_cl", "mean_cm", "mean_alpha_deg", "cycles", "t", "stop_reason"]
    with open(os.path.join(args.out, "sweep.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run"] + cols)
        for a0, aoa, name, s, how in results:
            w.writerow([name] + ([s.get(c, "") for c in cols] if s else [a0, aoa, how] + [""] * (len(cols) - 3)))
    with open(os.path.join(args.out, "sweep.md"), "w") as f:
        f.write("| alpha_0 (deg) | initial AoA (deg) | status | h (mm) | alpha (deg) | f (Hz) | phase (deg) | "
                "mean c_l | mean c_m | cycles | t |\n|---|---|---|---|---|---|---|---|---|---|---|\n")
        for a0, aoa, name, s, how in results:
            if not s:
                f.write(f"| {a0} | {aoa} | {how} | | | | | | | | |\n")
                continue
            f.write(f"| {a0} | {aoa} | {s['lco_status']} | {s['h_mm']:.4f} | {s['alpha_deg']:.4f} | "
                    f"{s['frequency_hz']:.2f} | {s['phase_deg']:.1f} | {s['mean_cl']:.4f} | {s['mean_cm']:.4f} | "
                    f"{s['cycles']} | {s['t']:.1f} |\n")
    plt = pyplot("sweep.py", "sweep.csv and sweep.md")
    if plt is None:
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for aoa in sorted({r[1] for r in results}):
        rows = [r for r in results if r[1] == aoa and r[3]]
        if not rows:
            continue
        a0 = [r[0] for r in rows]
        for ax, key, label in ((axes[0], "h_mm", "plunge amplitude h (mm)"), (axes[1], "alpha_deg", "pitch amplitude (deg)")):
            ax.plot(a0, [r[3][key] for r in rows], "o-", label=f"initial AoA {aoa} deg")
            for r in rows:
                if not r[3].get("lco_converged"):
                    ax.plot([r[0]], [r[3][key]], "x", color="k")
            ax.set_xlabel("alpha_0 (deg)")
            ax.set_ylabel(label)
            ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("LCO amplitude vs alpha_0 (x: not converged)")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "sweep.png"), dpi=120)
    print(f"wrote {args.out}/sweep.csv, sweep.md, sweep.png")


if __name__ == "__main__":
    main()
