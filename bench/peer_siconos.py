#!/usr/bin/env python3
"""The external peer (issue 6): Siconos' Moreau-Jean time-stepping on the circle scene.

    bench/peer_siconos.py [--json BUILD/bench/benchmark.json] [--dt 1e-2 5e-3] [--periods 10]

A point mass (m = 1) on the plane z = 0 with a 3-D frictional contact (Siconos'
NewtonImpactFrictionNSL, e = 0, Coulomb mu = 0.4, FrictionContact(3)): the isotropic friction disk
with normal force 1 (gravity 1 on a unit mass). Tangential springs and dampers k = 1, c = xi = 1;
the rotating force beta (cos Omega t, cos(Omega t + pi/2)), beta 0.5, Omega 0.2, from rest, as
work_precision's scene:circle. MoreauJeanOSI(theta = 0.5); the external force is held at
F(t_k + h/2) on each step (Siconos' Python API takes a constant F_ext per step without a C plugin).
Error: the max-norm of (x, y, x', y') at t_end against the closed-form circle (the same truth as
work_precision). Printed beside our exact/moreau at the same dt from work_precision's JSON when
given (the 'min' aggregate). Exit 77 (ctest SKIP_RETURN_CODE) when Siconos is not importable.
"""
import argparse
import json
import math
import sys
import time

try:
    import numpy as np
    import siconos.kernel as sk
except ImportError as e:  # pragma: no cover - depends on the machine
    print(f"peer_siconos: SKIP: Siconos is not available ({e}); install python3-siconos "
          "(Debian) and run with /usr/bin/python3", file=sys.stderr)
    sys.exit(77)

BETA, OMEGA, XI, MU = 0.5, 0.2, 1.0, 0.4


def circle_truth(t):
    """The clockwise circle z = A exp(-i (Omega t - delta)) (reference::rotating_circle)."""
    a = (1 - OMEGA ** 2) ** 2 + (XI * OMEGA) ** 2
    b = 2 * XI * OMEGA * MU
    c = MU ** 2 - BETA ** 2
    A = (-b + math.sqrt(b * b - 4 * a * c)) / (2 * a)
    delta = math.atan2(XI * OMEGA * A + MU, (1 - OMEGA ** 2) * A)
    ph = OMEGA * t - delta
    return A, [A * math.cos(ph), -A * math.sin(ph), -A * OMEGA * math.sin(ph), -A * OMEGA * math.cos(ph)]


def forcing(t):
    return [BETA * math.cos(OMEGA * t), BETA * math.cos(OMEGA * t + math.pi / 2)]


def run(dt, periods):
    T = 2 * math.pi / OMEGA
    t_end = periods * T
    q0, v0 = [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
    ds = sk.LagrangianLinearTIDS(q0, v0, np.eye(3))
    ds.setKPtr(np.diag([1.0, 1.0, 0.0]))
    ds.setCPtr(np.diag([XI, XI, 0.0]))
    fext = np.array([BETA, 0.0, -1.0])
    ds.setFExtPtr(fext)
    nslaw = sk.NewtonImpactFrictionNSL(0.0, 0.0, MU, 3)
    H = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])  # normal, then the two tangents
    inter = sk.Interaction(nslaw, sk.LagrangianLinearTIR(H))
    nsds = sk.NonSmoothDynamicalSystem(0.0, t_end)
    nsds.insertDynamicalSystem(ds)
    nsds.link(inter, ds)
    osi = sk.MoreauJeanOSI(0.5)
    td = sk.TimeDiscretisation(0.0, dt)
    osnspb = sk.FrictionContact(3)
    so = osnspb.numericsSolverOptions()  # NSGS; its default tolerance 1e-4 would dominate
    so.dparam[0] = 1e-12
    so.iparam[0] = 1000
    sim = sk.TimeStepping(nsds, td, osi, osnspb)
    t0 = time.process_time()
    k = 0
    while sim.hasNextEvent():
        f = forcing(sim.nextTime() - 0.5 * dt)
        fext[0], fext[1] = f
        ds.setFExtPtr(fext)
        sim.computeOneStep()
        sim.nextStep()
        k += 1
    cpu = time.process_time() - t0
    q, v = ds.q(), ds.velocity()
    state = [q[0], q[1], v[0], v[1]]
    n = k
    _, truth = circle_truth(sim.startingTime())
    err = max(abs(a - b) for a, b in zip(state, truth))
    return {"dt": dt, "steps": n, "cpu_per_period": cpu / periods, "error": err, "z": q[2]}


def ours(path, dt):
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError):
        return None
    for b in data.get("benchmarks", []):
        name = b.get("run_name", b.get("name", ""))
        if b.get("aggregate_name", "min") != "min" or not name.startswith("exact/moreau/dt:"):
            continue
        if not name.endswith("/scene:circle"):
            continue
        try:
            d = float(name.split("/")[2].split(":")[1])
        except (IndexError, ValueError):
            continue
        if math.isclose(d, dt, rel_tol=1e-9):
            return b
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", default="build/bench/benchmark.json", help="work_precision JSON (ours)")
    ap.add_argument("--dt", type=float, nargs="+", default=[1e-2, 5e-3])
    ap.add_argument("--periods", type=float, default=10.0)
    a = ap.parse_args()
    print(f"peer: Siconos {getattr(sk, '__version__', '')} MoreauJeanOSI(0.5) + FrictionContact(3), "
          f"scene circle, {a.periods:g} periods")
    print(f"{'dt':>8} {'Siconos error':>14} {'Siconos cpu/period':>19} {'ours error':>11} "
          f"{'ours cpu/period':>16} {'Siconos/ours time':>18}")
    for dt in a.dt:
        r = run(dt, a.periods)
        b = ours(a.json, dt)
        oe = b.get("error") if b else None
        ot = b.get("cpu_per_period") if b else None
        ratio = r["cpu_per_period"] / ot if ot else None
        oes = "-" if oe is None else f"{oe:.3e}"
        ots = "-" if ot is None else f"{ot:.4g} s"
        rs = "-" if ratio is None else f"{ratio:.3g}"
        print(f"{dt:8.0e} {r['error']:14.3e} {r['cpu_per_period']:17.4g} s {oes:>11} {ots:>16} {rs:>18}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
