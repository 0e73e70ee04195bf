#!/usr/bin/env python3
"""Fig. 6 of F. Xia, "Modelling of a two-dimensional Coulomb friction oscillator": the exact
Coulomb law beside Xia's regularised model at three alphas. Draws the orbits (y against x) and
the friction loci (F_mu,y against F_mu,x) of the last period into a PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/fig6_orbits.py --out fig6_orbits.png
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np

import coulomb2d

HERE = pathlib.Path(__file__).resolve().parent
SCENE = HERE.parents[1] / "reproductions" / "scenes" / "fig6.toml"


def last_period(run, points=2000):
    """The last statistics period on a uniform grid of the dense output."""
    T = run.scene.period
    return run.trajectory(sample_dt=T / points, begin=run.t_end - T, end=run.t_end)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="fig6_orbits.png", help="the PNG to write")
    ap.add_argument("--scene", default=str(SCENE))
    args = ap.parse_args()

    scene = coulomb2d.load(args.scene)
    runs = [("exact law", coulomb2d.solve(scene, model="exact"))]
    for alpha in (1e2, 1e3, 1e4):
        runs.append((f"Xia, alpha = {alpha:g}", coulomb2d.solve(scene, model="xia", alpha=alpha)))

    fig, (orbit, locus) = plt.subplots(1, 2, figsize=(11, 5.2))
    for (label, run), style in zip(runs, ["k-", "C0--", "C1-.", "C2:"]):
        tr = last_period(run)
        s = run.summary()
        orbit.plot(tr["x"], tr["y"], style, lw=1.4,
                   label=f"{label}: max|y| {s['max_abs_y']:.4f}, {s['stops_per_period']:g} stops")
        locus.plot(tr["friction"][:, 0], tr["friction"][:, 1], style, lw=1.4, label=label)
    mu_s = scene.system["mu_s"]
    phi = np.linspace(0.0, 2.0 * np.pi, 400)
    locus.plot(mu_s * np.cos(phi), mu_s * np.sin(phi), color="0.6", lw=0.8,
               label=f"|F_mu| = mu_s = {mu_s:g}")
    orbit.set(xlabel="x", ylabel="y", title="orbit, last period")
    locus.set(xlabel="F_mu,x", ylabel="F_mu,y", title="friction locus, last period")
    for ax in (orbit, locus):
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7.5, loc="upper left")
    fig.suptitle(scene.title, fontsize=10)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
