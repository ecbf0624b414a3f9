#!/usr/bin/python3
"""Test of examples/lco2d/amplitude_map.py with a stand-in for lco2d of known growth law.

  test_amplitude_map.py PATH/TO/amplitude_map.py

The stand-in (written to a temporary folder, run by the script as it runs lco2d: --case case.toml
--summary summary.json in the run's folder) reads structure.alpha0_deg, structure.initial_h and
stop.t_end from the case file and writes a cycles.csv whose plunge amplitudes grow per period by
sigma(A) = g (A - A1)(A2 - A) / A2^2, with A1 = 1 mm (an unstable limit cycle) and A2 = 3 + 2
(alpha_0 - 0.75) mm (a stable one), one cycle per 25 c/U_inf. Checks: both roots found, where they
are and their stability, on two alpha_0; a map resumes without running again; too short runs and
bad input are reported. Exit status 0 when every check passes, 1 otherwise.
"""
import csv
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_checks import check, verdict  # noqa: E402

SCRIPT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "lco2d", "amplitude_map.py")

STAND_IN = r'''#!{python}
import json, os, re, sys
text = open(sys.argv[sys.argv.index("--case") + 1]).read()
def key(section, name):
    body = re.search(r"^\[" + section + r"\]\s*$(.*?)(?=^\[|\Z)", text, re.S | re.M).group(1)
    return float(re.search(r"^" + name + r"\s*=\s*(\S+)", body, re.M).group(1))
a0, h0, t_end = key("structure", "alpha0_deg"), key("structure", "initial_h"), key("stop", "t_end")
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "calls.txt"), "a") as f:
    f.write(os.getcwd() + "\n")
a1, a2, g = 1.0, 3.0 + 2.0 * (a0 - 0.75), 0.2
amp = 300.0 * h0 * 0.8  # mm (chord 0.3 m), the first cycle a little below the start
with open("cycles.csv", "w") as f:
    f.write("cycle,t_start,period,frequency_hz,h_mm,alpha_deg,phase_deg,mean_alpha_deg,mean_h_mm,mean_cl,mean_cm\n")
    for k in range(int(t_end // 25)):
        f.write(f"{{k}},{{25 * k}},25,33.2,{{amp:.9g}},{{0.29 * amp:.9g}},170,0,0,0.25,-0.07\n")
        amp *= 1 + g * (amp - a1) * (a2 - amp) / a2 ** 2
json.dump({{"steps": 1}}, open(sys.argv[sys.argv.index("--summary") + 1], "w"))
'''



def run(*args):
    p = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main():
    with tempfile.TemporaryDirectory() as tmp:
        fake = os.path.join(tmp, "fake_lco2d")
        with open(fake, "w") as f:
            f.write(STAND_IN.format(python=sys.executable))
        os.chmod(fake, 0o755)
        base = os.path.join(tmp, "base.toml")
        with open(base, "w") as f:
            f.write("[structure]\nalpha0_deg = 0.75\ninitial_h = 0.02\n[stop]\nt_end = 10\n")
        out = os.path.join(tmp, "map")
        common = ["--lco2d", fake, "--base", base, "--alpha0", "0.75,1.25", "--initial-h", "0.002,0.006,0.012,0.03",
                  "--t-end", "200", "--skip", "1", "--refine", "4", "--jobs", "2", "--out", out]
        rc, so, se = run(*common)
        check(rc == 0, f"the map runs (status {rc}: {se.strip()[-300:]})")
        roots = read_csv(os.path.join(out, "roots.csv")) if rc == 0 else []
        for a0, a2 in ((0.75, 3.0), (1.25, 4.0)):
            mine = [r for r in roots if abs(float(r["alpha0"]) - a0) < 1e-12]
            check(len(mine) == 2, f"alpha_0 {a0}: two roots, got {len(mine)}")
            if len(mine) != 2:
                continue
            lo, hi = sorted(mine, key=lambda r: float(r["amp_mm"]))
            check(abs(float(lo["amp_mm"]) - 1.0) < 0.05, f"alpha_0 {a0}: the unstable root at 1 mm, got {lo['amp_mm']}")
            check(lo["stable"] == "False", f"alpha_0 {a0}: the root at 1 mm is unstable")
            check(abs(float(hi["amp_mm"]) - a2) < 0.05 * a2, f"alpha_0 {a0}: the stable root at {a2} mm, got {hi['amp_mm']}")
            check(hi["stable"] == "True", f"alpha_0 {a0}: the root at {a2} mm is stable")
            check(abs(float(hi["alpha_deg"]) - 0.29 * float(hi["amp_mm"])) < 1e-3 * a2,
                  f"alpha_0 {a0}: the pitch amplitude at the root follows the runs' ratio 0.29")
        rows = read_csv(os.path.join(out, "map.csv")) if rc == 0 else []
        check(len(rows) > 8, f"the refinement added runs to the 8 of the list ({len(rows)} rows)")
        ok = [r for r in rows if r["status"] == "ok"]
        check(len(ok) == len(rows), "every run analysed")
        check(all(int(r["cycles"]) == 7 for r in ok), "8 cycles of 25 c/U less the skipped one in every run")
        for name in ("map.md", "roots.md"):
            check(os.path.exists(os.path.join(out, name)), f"{name} written")
        calls = open(os.path.join(tmp, "calls.txt")).read().split()
        check(len(calls) == len(rows), f"one stand-in call per run ({len(calls)} calls, {len(rows)} runs)")

        # resumed: nothing runs again, the same roots
        rc2, so2, _ = run(*common)
        calls2 = open(os.path.join(tmp, "calls.txt")).read().split()
        check(rc2 == 0 and len(calls2) == len(calls), "a second map with the same runs calls nothing again")
        check(rc2 == 0 and read_csv(os.path.join(out, "roots.csv")) == roots, "and finds the same roots")

        # too short: fewer than 3 cycles after the skipped ones
        rc, so, se = run("--lco2d", fake, "--base", base, "--alpha0", "0.75", "--initial-h", "0.01", "--t-end", "80",
                         "--skip", "1", "--out", os.path.join(tmp, "short"))
        check(rc == 0 and "too short" in so, f"a run of 3 cycles with one skipped is too short ({so.strip()})")
        check("no sign change" in so, "and no root is claimed")

        # bad input
        rc, so, se = run("--lco2d", os.path.join(tmp, "nothing"), "--base", base, "--alpha0", "0.75",
                         "--initial-h", "0.01", "--t-end", "100")
        check(rc != 0 and "no lco2d executable" in se, "a missing lco2d is named")
        rc, so, se = run("--lco2d", fake, "--base", base, "--alpha0", "0.75", "--initial-h", "0,0.01", "--t-end", "100")
        check(rc != 0 and "--initial-h needs values > 0" in se, "an initial plunge of 0 is refused")
        rc, so, se = run("--lco2d", fake, "--base", base, "--alpha0", "0.75", "--initial-h", "0.01", "--t-end", "100",
                         "--set", "nonsense")
        check(rc != 0 and "section.key=value" in se, "a malformed --set is refused")

    return verdict()


if __name__ == "__main__":
    sys.exit(main())
