#!/usr/bin/env python3
"""Writes the band-limited random forcing of the reproduction `beyond_timeseries` (issue 9):
per axis, a sum of 24 cosines with frequencies drawn uniformly in [0.1, 0.6], random phases and
amplitudes scaled so the axis has RMS 0.35 (peaks ~1, above mu_s = 0.4: stick-slip), sampled every
0.05 time units on [0, 400]. Fixed seed: the files are reproducible bit for bit. The harmonic terms
themselves go to beyond_timeseries_terms.json, so the reproduction can compare the interpolated
series with the exact sum it was sampled from.

    python3 scripts/make_timeseries.py reproductions/scenes
"""
import json, math, random, sys

out = sys.argv[1] if len(sys.argv) > 1 else "reproductions/scenes"
rng = random.Random(20261213)
dt, t_end, n_terms, rms = 0.05, 400.0, 24, 0.35
terms = {}
for axis in ("x", "y"):
    w = [rng.uniform(0.1, 0.6) for _ in range(n_terms)]
    phi = [rng.uniform(0.0, 2 * math.pi) for _ in range(n_terms)]
    raw = [rng.uniform(0.5, 1.0) for _ in range(n_terms)]
    scale = rms / math.sqrt(sum(a * a for a in raw) / 2)  # RMS of sum a cos = sqrt(sum a^2 / 2)
    beta = [a * scale for a in raw]
    terms[axis] = [{"beta": b, "Omega": o, "phi": p} for b, o, p in zip(beta, w, phi)]
    n = round(t_end / dt)
    with open(f"{out}/beyond_timeseries_{axis}.csv", "w") as f:
        f.write("t,F\n")
        for i in range(n + 1):
            t = i * dt
            F = sum(b * math.cos(o * t + p) for b, o, p in zip(beta, w, phi))
            f.write(f"{t:.2f},{F:.17g}\n")
with open(f"{out}/beyond_timeseries_terms.json", "w") as f:
    json.dump(terms, f, indent=1)
