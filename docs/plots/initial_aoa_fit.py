#!/usr/bin/env python3
"""Which reading of the paper's "initial AoA" do its own tables support? (docs/cases.md, "Initial AoA")

For each case of Table 3 (M = 0.768) and Table 5 (DES) the mean incidence is formed two ways:
  pitch reading:       alpha_0 + q_2              (the initial AoA is a pitch at t = 0 that decays)
  free-stream reading: initial AoA + alpha_0 + q_2 (the initial AoA is a flow angle that stays)
with q_2 = K c_m the static twist of eq. 42 (K = 9.75 deg per unit c_m with Table 1's M = 0.768 row:
alpha - alpha_0 = 2 c_m / (pi mu r_alpha^2 omega_alpha^2), docs/structure.md). A straight line
c_l(incidence) is fitted by least squares to Table 3's Cases A, C, D, E (B, at 4.25 mm, is off
under both readings), and the cases are ordered by incidence to see whether the plunge amplitude
falls monotonically. Prints a table; no arguments. Plain Python (no numpy).
"""
import math

# name, initial AoA [deg], alpha_0 [deg], mean c_l, mean c_m, h [mm], alpha [deg]: the paper's Table 3
TABLE3 = [("A", 0.0, 0.68, 0.2610, -0.0796, 1.6509, 0.4632),
          ("B", 0.0, 0.70, 0.2758, -0.0807, 4.2453, 1.2349),
          ("C", 0.0, 0.75, 0.2729, -0.0805, 1.2617, 0.3524),
          ("D", -0.033, 0.75, 0.2673, -0.0799, 1.4351, 0.4015),
          ("E", 0.05, 0.75, 0.2803, -0.0816, 0.8192, 0.2287)]
# Table 5 (3D DES, M = 0.768): initial AoA and alpha_0 from the text of section 6.3
TABLE5 = [("A", 0.05, 0.75, 0.2934, -0.0831, 2.8424, 0.8066),
          ("B", 0.0, 0.75, 0.2780, -0.0788, 3.4313, 0.9871),
          ("C", 0.0, 0.85, 0.3044, -0.0850, 1.0776, 0.2920)]


def static_twist_per_cm(mu=942.0, r_alpha=0.197, omega_alpha=0.31988):
    """alpha - alpha_0 per unit c_m in deg: the static balance of eq. 42, K2 q = f (c_l, c_m) with
    f = 2 / (pi mu), so alpha - alpha_0 = f c_m / (r_alpha^2 omega_alpha^2) (docs/structure.md)."""
    return math.degrees(2.0 / (math.pi * mu) / (r_alpha ** 2 * omega_alpha ** 2))


def fit(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    icpt = my - slope * mx
    rms = math.sqrt(sum((icpt + slope * x - y) ** 2 for x, y in zip(xs, ys)) / n)
    return slope, icpt, rms


def main():
    k = static_twist_per_cm()
    print(f"static twist K = {k:.3f} deg per unit c_m (Table 1, M = 0.768)")
    for label, use_aoa in (("pitch reading (alpha_0 + q_2)", 0.0), ("free-stream reading (AoA + alpha_0 + q_2)", 1.0)):
        print(f"\n{label}")
        for table, rows, fitted in (("Table 3", TABLE3, "ACDE"), ("Table 5", TABLE5, None)):
            inc = {r[0]: use_aoa * r[1] + r[2] + k * r[4] for r in rows}
            order = sorted(rows, key=lambda r: inc[r[0]])
            print(f"  {table}: by incidence " + ", ".join(f"{r[0]} {inc[r[0]]:+.4f} deg: h {r[5]:.3f} mm, c_l {r[3]:.4f}"
                                                           for r in order))
            hs = [r[5] for r in order if fitted is None or r[0] in fitted]
            falling = all(a > b for a, b in zip(hs, hs[1:]))
            print(f"    plunge amplitude falls monotonically with incidence ({'cases ' + fitted if fitted else 'all'}): {falling}")
            if fitted:
                sel = [r for r in rows if r[0] in fitted]
                s, c, rms = fit([inc[r[0]] for r in sel], [r[3] for r in sel])
                print(f"    c_l = {c:.4f} + {s:.4f} incidence over cases {fitted}: rms residual {rms:.2e}")


if __name__ == "__main__":
    main()
