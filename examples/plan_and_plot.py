#!/usr/bin/env python3
"""Plans a scenario from Python, checks it, writes the plan, and draws it (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 examples/plan_and_plot.py [SCENARIO] [-o OUT_DIR]
"""
import argparse
import pathlib

import numpy as np

import tensegrone

here = pathlib.Path(__file__).resolve().parent
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("scenario", nargs="?", default=str(here.parent / "scenarios" / "default.yaml"))
parser.add_argument("-o", "--out", default="out", help="folder for the plan and the pictures")
args = parser.parse_args()
out = pathlib.Path(args.out)
out.mkdir(parents=True, exist_ok=True)

scenario = tensegrone.read_scenario(args.scenario)  # raises tensegrone.InputError on bad input
try:
    plan = tensegrone.plan(scenario, seed=1)
except tensegrone.NoPlanError as e:
    raise SystemExit(f"no plan: {e.reason}")
assert tensegrone.verify(scenario, plan) == []
plan.write(str(out / "plan.json"))

c = plan.cost
print(f"{len(plan.segments)} segments, energy {c['energy']:.2f}, {c['rolls']} rolls, {c['flights']} flights")
for i, seg in enumerate(plan.segments):
    if seg.mode == "roll":
        print(f"  {i} roll: {len(seg.times) - 1} rolls, ends at {np.round(seg.centres[-1], 2)}")
    else:
        t, p, v, a = seg.sample(0.1)
        print(f"  {i} fly: {seg.duration:.1f} s, top speed {np.linalg.norm(v, axis=1).max():.2f} m/s")

# Clearance along the flights: the exact signed distance of every sampled centre, in one call.
world = tensegrone.World(scenario)
for seg in plan.segments:
    if seg.mode == "fly":
        d = world.signed_distance(seg.samples[1])
        print(f"  flight clearance of the centre: {d.min():.2f} m")

try:  # only the drawing needs matplotlib
    import matplotlib

    matplotlib.use("Agg")
    import tensegrone.plot as tplot
except ImportError:
    raise SystemExit(f"wrote {out / 'plan.json'}; no pictures: matplotlib is not installed")

ax = tplot.scenario(scenario)
tplot.roadmap(plan.roadmap, ax)
tplot.plan(plan, ax)
ax.figure.savefig(out / "plan-top.png", dpi=100)
ax3 = tplot.scenario(scenario, three_d=True)
tplot.plan(plan, ax3, three_d=True)
ax3.figure.savefig(out / "plan-3d.png", dpi=100)
print(f"wrote {out / 'plan.json'}, {out / 'plan-top.png'}, {out / 'plan-3d.png'}")
