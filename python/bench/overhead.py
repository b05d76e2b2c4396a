#!/usr/bin/env python3
"""What the Python layer costs (docs/benchmarks.md, Python): CPU time, medians.

1. A plan call: tensegrone.plan() (process CPU time around the call) against the C++ work inside
   it (the worker thread's CPU time), paired per call; and against JointPlanner(s).plan() called
   from C++ with no Python in between, paired per seed.
2. A signed-distance query over 10^6 points from numpy against a plain C++ loop over the same
   points.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/overhead.py [--seeds 1-20] [--repeats 3]
"""
import argparse
import statistics
import time

import numpy as np

import tensegrone
from tensegrone import _tensegrone as core


def seeds(text):
    lo, _, hi = text.partition("-")
    return range(int(lo), int(hi or lo) + 1)


def plan_overhead(family, seed_range, repeats):
    in_call, paired, plan_ms, arrays = [], [], [], []
    for seed in seed_range:
        s = tensegrone.generate(family, seed)
        tensegrone.plan(s, check=False)  # warm: the first call of a scenario pages in code
        for _ in range(repeats):
            c0 = time.process_time()
            p = tensegrone.plan(s, check=False)
            py_s = time.process_time() - c0
            cpp_s = core._cpp_plan_cpu_s(s)
            in_call.append(py_s - p._cpp_cpu_s)
            paired.append(py_s - cpp_s)
            plan_ms.append(1e3 * cpp_s)
            c0 = time.process_time()
            for seg in p.segments:
                if seg.mode == "roll":
                    seg.times, seg.centres, seg.quaternions, seg.faces
                else:
                    seg.control_points, seg.samples
            arrays.append(time.process_time() - c0)
            del p  # freed outside the timed calls (the C++-only call frees its plan untimed too)
    return in_call, paired, plan_ms, arrays


def distance_ratio(family, n, repeats):
    s = tensegrone.generate(family, 1)
    w = tensegrone.World(s)
    lo, hi = s.bounds
    pts = np.random.default_rng(1).uniform(lo, hi, size=(n, 3))
    py, cpp = [], []
    for _ in range(repeats):
        c0 = time.process_time()
        d = w.signed_distance(pts)
        py.append(time.process_time() - c0)
        cpp_s, total = core._cpp_signed_distance_loop(w, pts)
        cpp.append(cpp_s)
        assert abs(float(np.sum(d)) - total) <= 1e-6 * abs(total)  # the same distances
    return py, cpp


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--family", default="city")
    ap.add_argument("--seeds", type=seeds, default=seeds("1-20"))
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--points", type=int, default=1_000_000)
    a = ap.parse_args()
    med = statistics.median
    in_call, paired, plan_ms, arrays = plan_overhead(a.family, a.seeds, a.repeats)
    print(f"plan, {a.family} seeds {a.seeds.start}-{a.seeds.stop - 1} x {a.repeats}: "
          f"C++ plan {med(plan_ms):.1f} ms CPU (median)")
    print(f"  overhead inside the call (process CPU - the C++ work's CPU): median {1e3 * med(in_call):.3f} ms, "
          f"p90 {1e3 * sorted(in_call)[int(0.9 * len(in_call))]:.3f} ms")
    print(f"  paired vs the C++-only call: median {1e3 * med(paired):+.3f} ms")
    print(f"  reading every segment's arrays: median {1e3 * med(arrays):.3f} ms")
    py, cpp = distance_ratio(a.family, a.points, max(a.repeats, 5))
    print(f"signed distance, {a.points} points: numpy {1e3 * med(py):.1f} ms, C++ loop {1e3 * med(cpp):.1f} ms, "
          f"ratio {med(py) / med(cpp):.3f}")


if __name__ == "__main__":
    main()
