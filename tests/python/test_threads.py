"""solve/run/orbit/sweep release the GIL: Python threads run while a scene is solved or a sweep
computed, and threads solving at once give the numbers of a serial run."""
import sys
import threading
import time
import tomllib
from concurrent.futures import ThreadPoolExecutor

import coulomb2d

FIG6 = "reproductions/scenes/fig6.toml"
LONG = dict(model="exact", periods=1200)  # about 1.2 s of CPU


def test_threads_give_the_serial_numbers():
    scenes = ["fig6", "fig7_left", "fig7_right", "fig8"]
    paths = [f"reproductions/scenes/{s}.toml" for s in scenes]
    serial = [coulomb2d.run(p, model="exact") for p in paths]
    with ThreadPoolExecutor(4) as pool:
        threaded = list(pool.map(lambda p: coulomb2d.run(p, model="exact"), paths))
    assert threaded == serial


def test_orbits_in_threads_give_the_serial_numbers():
    paths = [f"reproductions/scenes/{s}.toml" for s in ["fig6", "fig7_left", "fig7_right", "fig8"]]
    key = lambda o: (o["multipliers"].tolist(), o["fixed_point"].tolist(), o["stats"])
    serial = [key(coulomb2d.orbit(p, model="exact")) for p in paths]
    with ThreadPoolExecutor(4) as pool:
        threaded = list(pool.map(lambda p: key(coulomb2d.orbit(p, model="exact")), paths))
    assert threaded == serial


def counts_during(work, at_least=0.3):
    """(counts of a Python thread while work() runs, counts per second alone, seconds).

    work() is called again until it has run for at_least seconds in all: the bound of the tests
    below asks for ten switch intervals (50 ms) of counting, and the work must last well beyond
    that on any machine. A fixed workload does not: on a fast machine the branch of
    test_continue.py took 0.26 s where this one takes 0.5 s. Each work() must itself last well
    beyond ten switch intervals: at every return to Python the counter may run for about one, so
    a GIL-holding work() of a few ms repeated would pass the bound."""
    count = 0
    stop = threading.Event()

    def counter():
        nonlocal count
        while not stop.is_set():
            count += 1

    t = threading.Thread(target=counter)
    t.start()
    time.sleep(0.05)
    before = count
    t0 = time.perf_counter()
    elapsed = 0.0
    while elapsed < at_least:
        work()
        elapsed = time.perf_counter() - t0
    during = count - before
    stop.set()
    t.join()
    return during, before / 0.05, elapsed


def test_the_gil_is_released_during_a_sweep():
    """As below, for a sweep of two long points (Fig. 6, exact law, 600 periods) on one
    thread, ~1.2 s."""
    with open(FIG6, "rb") as f:
        scene = tomllib.load(f)
    scene["run"] = {"model": "exact", "periods": 600}
    sweep = {"scene": scene, "axis": [{"keys": ["system.mu_k", "system.mu_s"],
                                       "values": [0.4, 0.41]}]}
    rows = []
    during, rate, elapsed = counts_during(lambda: rows.extend(coulomb2d.sweep(sweep, threads=1)))
    assert rows and {r["status"] for r in rows} == {"finished"}
    assert during > 10 * sys.getswitchinterval() * rate, (during, rate, elapsed)


def test_the_gil_is_released():
    """A Python thread counts while the main thread solves: with the GIL held it would get at
    most a few switch intervals (sys.getswitchinterval(), 5 ms; a GIL-holding C loop of 2.6 s in
    the solve's place let it count for 3) of a run that lasts ~1.2 s. The bound asks for ten
    switch intervals' worth of counting, not a share of the run: on a loaded machine the
    operating system, not the GIL, decides how much the thread runs."""
    during, rate, elapsed = counts_during(lambda: coulomb2d.run(FIG6, **LONG))
    assert during > 10 * sys.getswitchinterval() * rate, (during, rate, elapsed)
