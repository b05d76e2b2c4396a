#!/usr/bin/env python3
"""Plans a short roll, executes it in simulation in perturbed worlds, and draws what the runs
measured beside the plan (docs/python.md, Simulation).

    PYTHONPATH=build/python /usr/bin/python3 examples/simulate_and_plot.py [-o OUT_DIR] [--runs N]
"""
import argparse
import pathlib

import numpy as np

import tensegrone

# Two rolls on flat ground: a plan small enough for a gait table of its own rolls (the whole
# table's search takes some 10 s of CPU; `tensegrone gait` saves one to reuse).
SHORT_ROLL = {
    "format": "tensegrone-scenario/1",
    "name": "short-roll",
    "world": {"bounds": {"min": [-5, -5, 0], "max": [5, 5, 5]}},
    "robot": {"tensegrity": {"rod_length": 0.8}, "modes": ["roll"]},
    "start": {"position": [0.0, 0.0], "face": [0, 4, 10]},
    "goal": {"position": [0.334, 0.256], "tolerance": 0.1},
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--out", default="out", help="folder for the files and the pictures")
    parser.add_argument("--runs", type=int, default=3, help="perturbed runs (default 3)")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    scenario = tensegrone.scenario_from_dict(SHORT_ROLL)
    plan = tensegrone.plan(scenario, seed=1)
    gait = tensegrone.gait(scenario, rolls=plan)  # the plan's rolls only
    print(f"plan: {plan.cost['rolls']} rolls; gait: {sum(r['verified'] for r in gait.rolls)} of "
          f"{len(gait.rolls)} commands verified")

    trace = tensegrone.simulate(scenario, plan, runs=args.runs, seed=1, perturb="default", gait=gait)
    trace.write(str(out / "trace.json"))  # tensegrone-trace/1, as `tensegrone simulate` writes it
    s = trace.summary
    print(f"{s['runs']} runs, success {100 * s['success_rate']:.0f} %, end error median "
          f"{s['end_error_m']['median']:.3f} m (p95 {s['end_error_m']['p95']:.3f} m)")
    for run in trace.runs:
        err = np.linalg.norm(run.measured_centres[:, :2] - run.planned_centres[:, :2], axis=1)
        friction = run.parameters.get("friction", 1.0)
        print(f"  run {run.run}: {run.verdict}, friction x{friction:.2f}, "
              f"largest roll centre error {err.max():.3f} m")

    try:  # only the drawing needs matplotlib
        import matplotlib

        matplotlib.use("Agg")
        import tensegrone.plot as tplot
    except ImportError:
        raise SystemExit(f"wrote {out / 'trace.json'}; no pictures: matplotlib is not installed")

    ax = tplot.trace(trace)
    ax.set_aspect("equal")
    ax.legend(fontsize=8)
    ax.set_title("measured centre paths beside the planned rolls")
    ax.figure.savefig(out / "trace-top.png", dpi=100)
    ax3 = tplot.trace(trace, plan=plan, three_d=True)
    ax3.figure.savefig(out / "trace-3d.png", dpi=100)
    print(f"wrote {out / 'trace.json'}, {out / 'trace-top.png'}, {out / 'trace-3d.png'}")


if __name__ == "__main__":
    main()
