#!/usr/bin/env python3
"""Fig. 6's oscillator of F. Xia, "Modelling of a two-dimensional Coulomb friction oscillator",
with the exact Coulomb law: the periodic orbit and its Floquet multipliers, then a frequency sweep
(both axes' Omega moved together) with the orbit's stability at each Omega. Prints a table; with
--out (and matplotlib) also draws the response and the multipliers into a PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/orbit_sweep.py
    PYTHONPATH=build/python /usr/bin/python3 examples/python/orbit_sweep.py --out orbit_sweep.png
"""
import argparse
import pathlib
import tomllib

import numpy as np

import coulomb2d

HERE = pathlib.Path(__file__).resolve().parent
SCENE = HERE.parents[1] / "reproductions" / "scenes" / "fig6.toml"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default=str(SCENE))
    ap.add_argument("--count", type=int, default=25, help="Omega values of the sweep")
    ap.add_argument("--threads", type=int, default=None, help="default: all cores")
    ap.add_argument("--out", help="a PNG of the response and the multipliers (needs matplotlib)")
    args = ap.parse_args()

    # 1. The orbit of the scene and its stability (the fields of `coulomb2d orbit --json`).
    orbit = coulomb2d.orbit(args.scene, model="exact")
    mu = orbit["multipliers"]  # complex numpy array, by decreasing modulus
    print(f"orbit of {args.scene}: period {orbit['period']:.6f}, "
          f"{orbit['stops_per_period']:g} stops per period, residual {orbit['residual']:.2e}")
    print("  fixed point (x, y, x', y') at t0:", np.array2string(orbit["fixed_point"],
                                                              precision=6))
    for m in mu:
        print(f"  multiplier {m.real:+.6e} {m.imag:+.6e}i  |mu| {abs(m):.6e}")
    print(f"  spectral radius {orbit['spectral_radius']:.6e}: "
          f"{'stable' if orbit['stable'] else 'not stable'}")

    # 2. A frequency sweep of the same oscillator: one run per Omega (the rows of `coulomb2d
    #    sweep`, on all cores), then the orbit at each Omega for its stability.
    with open(args.scene, "rb") as f:
        base = tomllib.load(f)
    base["run"] = {"model": "exact", "periods": 12}
    sweep = {"title": "Omega sweep", "scene": base,
             "axis": [{"keys": ["forcing.x.Omega", "forcing.y.Omega"], "from": 0.1, "to": 2.0,
                       "count": args.count, "scale": "log"}]}
    cols = coulomb2d.columns(coulomb2d.sweep(sweep, threads=args.threads))
    Omega = cols["forcing.x.Omega"]
    radius = []
    for w in Omega:
        scene = dict(base, forcing={a: dict(base["forcing"][a], Omega=float(w)) for a in "xy"})
        o = coulomb2d.orbit(scene, check=False)
        radius.append(o["spectral_radius"] if o["converged"] else np.nan)
    radius = np.array(radius)
    print("\n   Omega     max|x|     max|y|  stops/T  steady  spectral radius")
    for i in range(len(Omega)):
        print(f"{Omega[i]:8.4f} {cols['max_abs_x'][i]:10.6f} {cols['max_abs_y'][i]:10.6f} "
              f"{cols['stops_per_period'][i]:8g} {str(bool(cols['steady'][i])):>7} "
              f"{radius[i]:16.6e}")

    if args.out:
        import matplotlib  # only for the figure

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, (resp, circle) = plt.subplots(1, 2, figsize=(11, 4.6))
        resp.loglog(Omega, cols["max_abs_x"], "o-", ms=3, label="max |x| (run)")
        resp.loglog(Omega, cols["max_abs_y"], "s-", ms=3, label="max |y| (run)")
        resp.loglog(Omega, radius, "k.--", label="spectral radius (orbit)")
        resp.set(xlabel="Omega", title="frequency sweep, exact law")
        resp.grid(alpha=0.3, which="both")
        resp.legend(fontsize=8)
        phi = np.linspace(0.0, 2.0 * np.pi, 400)
        circle.plot(np.cos(phi), np.sin(phi), color="0.6", lw=0.8, label="|mu| = 1")
        circle.plot(mu.real, mu.imag, "C3x", ms=8, label=f"Fig. 6 orbit, rho {abs(mu[0]):.3g}")
        circle.set(xlabel="Re mu", ylabel="Im mu", title="Floquet multipliers")
        circle.set_aspect("equal")
        circle.grid(alpha=0.3)
        circle.legend(fontsize=8, loc="lower left")
        fig.tight_layout()
        fig.savefig(args.out, dpi=110)
        print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
