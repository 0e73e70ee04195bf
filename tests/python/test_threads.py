"""solve/run release the GIL: Python threads run while a scene is solved, and threads solving
at once give the numbers of a serial run."""
import sys
import threading
import time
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


def test_the_gil_is_released():
    """A Python thread counts while the main thread solves: with the GIL held it would get at
    most a few switch intervals (sys.getswitchinterval(), 5 ms; a GIL-holding C loop of 2.6 s in
    the solve's place let it count for 3) of a run that lasts ~1.2 s. The bound asks for ten
    switch intervals' worth of counting, not a share of the run: on a loaded machine the
    operating system, not the GIL, decides how much the thread runs."""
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
    coulomb2d.run(FIG6, **LONG)
    elapsed = time.perf_counter() - t0
    during = count - before
    stop.set()
    t.join()
    rate = before / 0.05  # counts per second with the thread alone
    assert elapsed > 0.3, elapsed  # the scene is long enough for the test to mean something
    assert during > 10 * sys.getswitchinterval() * rate, (during, rate, elapsed)
