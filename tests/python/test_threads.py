"""ntrailer.run releases the GIL: runs in Python threads give the sequential results, and Python
code keeps running while a simulation is under way. (The speed-up with 2 threads is measured by
tests/bench/python_threads.py, not asserted here.)"""

import threading

import numpy as np

import ntrailer
from conftest import config

SETS = [{"horizon": 20, "controller.gains.0": g} for g in (30, 50, 70, 90)]


def test_runs_in_threads_equal_the_sequential_runs():
    sequential = [ntrailer.run(config("paper/sim1"), set=s) for s in SETS]
    results = [None] * len(SETS)

    def work(i):
        results[i] = ntrailer.run(config("paper/sim1"), set=SETS[i])

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(SETS))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(sequential, results):
        assert a.summary["e_norm_final"] == b.summary["e_norm_final"]
        assert all(np.array_equal(a.timeseries[k], b.timeseries[k]) for k in a.timeseries)


def test_python_runs_while_a_simulation_runs():
    worker = threading.Thread(target=ntrailer.run, args=(config("paper/sim1"),))
    ticks = 0
    worker.start()
    while worker.is_alive():  # with the GIL held by the run this loop would stall until it ends
        ticks += 1
    worker.join()
    assert ticks > 1000
