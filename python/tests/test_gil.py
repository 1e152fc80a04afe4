"""The GIL is released while C++ runs trials.

Two checks that do not depend on timing:
1. While a worker thread is inside traction.run_trial, the main thread runs
   Python code and sees, through the binding's counter, that the call is
   inside C++ (active == 1). If the GIL were held for the whole call, the main
   thread could not run at all while the counter is 1.
2. Two threads each running a trial are inside C++ at the same time (the
   counter's peak is 2): the second entered while the first was still running.
The wall times of two trials in two threads and one after another are printed
(on a loaded 2-core machine they say little; nothing is asserted about them).
"""
import threading
import time

import traction
from traction import _core


def test_main_thread_runs_while_a_trial_is_in_cpp(quick):
    seen = []
    t = threading.Thread(target=lambda: traction.run_trial(protocol=quick, engine="ode"))
    t.start()
    while t.is_alive():
        active, _ = _core._gil_free_calls()
        seen.append(active)
        if active:
            break
        time.sleep(0.001)
    t.join()
    assert 1 in seen, "the main thread never ran while the trial was inside C++"


def test_two_threads_are_inside_cpp_at_once(quick):
    _core._reset_gil_free_peak()
    barrier = threading.Barrier(2)
    intervals = {}

    def work(i):
        barrier.wait()
        t0 = time.perf_counter()
        traction.run_trial(protocol=quick, engine="ode")
        intervals[i] = (t0, time.perf_counter())

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    parallel = time.perf_counter() - t0
    assert _core._gil_free_calls()[1] == 2
    (a0, a1), (b0, b1) = intervals[0], intervals[1]
    assert a0 < b1 and b0 < a1  # the two calls overlapped in time
    t0 = time.perf_counter()
    traction.run_trial(protocol=quick, engine="ode")
    traction.run_trial(protocol=quick, engine="ode")
    serial = time.perf_counter() - t0
    print(f"two trials: {parallel:.2f} s in two threads, {serial:.2f} s one after another")


def test_batch_releases_the_gil(quick):
    ticks = 0
    done = threading.Event()

    def batch():
        traction.run_trials([dict(protocol=quick, engine="ode")] * 2, jobs=2)
        done.set()

    t = threading.Thread(target=batch)
    t.start()
    seen_inside = False
    while not done.is_set():
        ticks += 1
        seen_inside = seen_inside or _core._gil_free_calls()[0] > 0
        time.sleep(0.001)
    t.join()
    assert seen_inside and ticks > 1
