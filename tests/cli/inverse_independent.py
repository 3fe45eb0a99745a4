#!/usr/bin/env python3
"""An independent implementation of the paper's eqs (16)-(21), checked against `amrtwin inverse`
on random profiles it has never seen, with the parameters `amrtwin params` prints.

Derivatives follow numpy.gradient (second order inside a non-uniform grid, first order at the
ends), as amrtwin documents; written here from that definition, without numpy."""
import csv, json, math, os, random, subprocess, sys, tempfile

# Both sides compute in IEEE doubles from the same printed parameters; amrtwin writes 10
# significant digits, so agreement is limited to ~1e-9 relative: 1e-6 leaves room for the
# cancellation in tau_left = (F/2 - tau/L)·R near zero, handled with an absolute floor.
REL_TOL = 1e-6
ABS_FLOOR_NM = 1e-9

amrtwin = sys.argv[1]
params = json.loads(subprocess.run([amrtwin, "params"], check=True, capture_output=True, text=True).stdout)
P = {k: v["value"] for k, v in params["robot"].items()}
m, Iz, R, L, mu_r, mu_s, mu_v, g = (P[k] for k in ("m", "Iz", "R", "L", "mu_r", "mu_s", "mu_v", "g"))

def gradient(y, x):
    n = len(y)
    d = [0.0] * n
    d[0] = (y[1] - y[0]) / (x[1] - x[0])
    d[-1] = (y[-1] - y[-2]) / (x[-1] - x[-2])
    for i in range(1, n - 1):
        a, b = x[i] - x[i - 1], x[i + 1] - x[i]
        d[i] = -b / (a * (a + b)) * y[i - 1] + (b - a) / (a * b) * y[i] + a / (b * (a + b)) * y[i + 1]
    return d

def sgn(x):
    return (x > 0) - (x < 0)

def close(a, b):
    return abs(a - b) <= max(REL_TOL * max(abs(a), abs(b)), ABS_FLOOR_NM)

failures = 0
rng = random.Random(20261213)
with tempfile.TemporaryDirectory() as work:
    for case in range(12):
        n = rng.randint(5, 400)
        t, v, w = [0.0], [], []
        for _ in range(n - 1):
            t.append(t[-1] + rng.uniform(0.001, 0.05))
        for k in range(n):
            v.append(rng.uniform(-0.8, 0.8) if case % 3 else 0.3 * math.sin(t[k]))
            w.append(0.0 if case % 4 == 0 else rng.uniform(-5.6, 5.6))
        prof = os.path.join(work, f"p{case}.csv")
        with open(prof, "w") as f:
            f.write("t,v,w\n")
            for row in zip(t, v, w):
                f.write(",".join(repr(x) for x in row) + "\n")
        out = os.path.join(work, f"o{case}.csv")
        subprocess.run([amrtwin, "inverse", prof, "--out", out], check=True, capture_output=True)
        rows = list(csv.DictReader(open(out)))
        dv, dw = gradient(v, t), gradient(w, t)
        for k, r in enumerate(rows):
            F = m * dv[k] + mu_r * m * g + mu_v * v[k]                       # (16)
            T = Iz * dw[k] + (L / 2) * mu_s * m * g * sgn(w[k]) + mu_v * w[k]  # (17)
            Fr, Fl = F / 2 + T / L, F / 2 - T / L                           # (18), (19)
            for name, ours in (("tau_right", Fr * R), ("tau_left", Fl * R)):  # (20), (21)
                theirs = float(r[name])
                if not close(ours, theirs):
                    failures += 1
                    if failures < 10:
                        print(f"case {case} row {k} {name}: independent {ours!r} amrtwin {theirs!r}")
        print(f"case {case}: {n} samples checked")
print("inverse vs independent eqs (16)-(21):", "FAILED" if failures else "agree", f"({failures} mismatches)")
sys.exit(1 if failures else 0)
