"""Drawings of scenarios, roadmaps, plans and simulation traces with matplotlib (docs/python.md), top-down and 3D.

Only this module needs matplotlib; `import tensegrone` does not.
"""
import numpy as np

try:
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Polygon
except ImportError as e:  # pragma: no cover - the message says what to install
    raise ImportError("tensegrone.plot needs matplotlib (Debian: python3-matplotlib)") from e

__all__ = ["scenario", "roadmap", "plan", "trace", "figure"]

_OBSTACLE = dict(facecolor="0.6", edgecolor="0.3", alpha=0.8)
_ROLLABLE = dict(facecolor="#9bc59d", edgecolor="#3d7a41", alpha=0.8)


def _outline(o, n=32):
    """An obstacle's footprint as an (M, 2) polygon, and its z range."""
    if o.type == "box":
        hx, hy = o.size[0] / 2, o.size[1] / 2
        c, s = np.cos(np.radians(o.yaw_deg)), np.sin(np.radians(o.yaw_deg))
        corners = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
        xy = corners @ np.array([[c, s], [-s, c]]) + o.center[:2]
        return xy, (o.center[2] - o.size[2] / 2, o.center[2] + o.size[2] / 2)
    if o.type == "prism":
        return np.asarray(o.polygon), (o.z_min, o.z_max)
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    xy = o.center[:2] + o.radius * np.stack([np.cos(a), np.sin(a)], axis=1)
    if o.type == "sphere":
        return xy, (o.center[2] - o.radius, o.center[2] + o.radius)
    return xy, (o.z_min, o.z_max)


def _axes(ax, three_d):
    if ax is not None:
        return ax
    fig = plt.figure(figsize=(7, 6))
    return fig.add_subplot(projection="3d") if three_d else fig.add_subplot()


def figure(three_d=False):
    """A new figure's axes, top-down (default) or 3D."""
    return _axes(None, three_d)


def _prism(ax, xy, z0, z1, style):
    """A vertical prism on 3D axes: sides and top as polygons."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    faces = [np.column_stack([xy, np.full(len(xy), z1)])]
    for i in range(len(xy)):
        a, b = xy[i], xy[(i + 1) % len(xy)]
        faces.append(np.array([[*a, z0], [*b, z0], [*b, z1], [*a, z1]]))
    ax.add_collection3d(Poly3DCollection(faces, facecolor=style["facecolor"],
                                         edgecolor=style["edgecolor"], alpha=0.35, linewidth=0.3))


def scenario(sc, ax=None, three_d=False):
    """Draws the bounds, the obstacles (rollable tops green), the start and the goal."""
    ax = _axes(ax, three_d)
    lo, hi = sc.bounds
    for o in sc.obstacles:
        xy, (z0, z1) = _outline(o)
        style = _ROLLABLE if o.top_rollable else _OBSTACLE
        if three_d and o.type == "sphere":
            u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 24), np.linspace(0, np.pi, 12))
            ax.plot_surface(*(o.center[:, None, None] + o.radius * np.array(
                [np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v)])), color=style["facecolor"], alpha=0.35)
        elif three_d:
            _prism(ax, xy, z0, z1, style)
        elif o.type in ("cylinder", "sphere"):
            ax.add_patch(Circle(o.center[:2], o.radius, **style))
        else:
            ax.add_patch(Polygon(xy, closed=True, **style))
    start, goal = sc.start["position"], sc.goal["position"]
    if three_d:
        ax.scatter(*start, lo[2], c="tab:blue", s=40, label="start")
        ax.scatter(*goal, c="tab:red", s=40, marker="*", label="goal")
        ax.set_xlim(lo[0], hi[0]), ax.set_ylim(lo[1], hi[1]), ax.set_zlim(lo[2], hi[2])
        ax.set_box_aspect(hi - lo)
        ax.set_zlabel("z (m)")
    else:
        ax.plot(*start, "o", c="tab:blue", label="start")
        ax.plot(*goal[:2], "*", c="tab:red", ms=12, label="goal")
        ax.add_patch(Circle(goal[:2], sc.goal["tolerance"], fill=False, ec="tab:red", ls="--"))
        ax.set_xlim(lo[0], hi[0]), ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
    ax.set_xlabel("x (m)"), ax.set_ylabel("y (m)")
    ax.set_title(sc.name)
    return ax


def _line(ax, pts, three_d, **kw):
    pts = np.asarray(pts)
    if len(pts) == 0:
        return
    if three_d:
        ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], **kw)
    else:
        ax.plot(pts[:, 0], pts[:, 1], **kw)


def roadmap(rm, ax=None, three_d=False, guide_paths=1):
    """Draws the roadmap: edges (flights dashed), guards, bridges and the cheapest guide paths."""
    ax = _axes(ax, three_d)
    for poly, fly in zip(rm.edge_polylines, rm.edge_is_fly):
        _line(ax, poly, three_d, c="0.75", lw=0.5, ls="--" if fly else "-")
    for pts, style in ((rm.guards, dict(c="tab:purple", s=6, label="guards")),
                       (rm.bridges, dict(c="tab:orange", s=6, label="bridges"))):
        if len(pts):
            ax.scatter(*(pts.T if three_d else pts[:, :2].T), **style)
    for g in rm.guide_paths[:guide_paths]:
        for leg in g.legs:
            _line(ax, leg.polyline, three_d, c="tab:green", lw=2, ls=":" if leg.mode == "fly" else "-")
    return ax


def plan(p, ax=None, three_d=False, dt=0.05):
    """Draws the plan: roll steps' centres (blue) and each flight's curve (red) sampled dt apart."""
    ax = _axes(ax, three_d)
    for seg in p.segments:
        if seg.mode == "roll":
            _line(ax, seg.centres, three_d, c="tab:blue", marker=".", lw=1.5)
        else:
            _, pos, _, _ = seg.sample(dt)
            _line(ax, pos, three_d, c="tab:red", lw=1.5)
    return ax


_draw_plan = plan  # trace()'s argument `plan` hides the function


def trace(tr, plan=None, ax=None, three_d=False, runs=None):
    """Draws what each run measured beside what was planned.

    Per run (all, or the run numbers in `runs`): the measured centre path (its own colour, labelled
    with the run and its verdict) and the measured centre after each roll (dots). The plan: `plan`
    drawn by plot.plan when given, else the planned centres after each roll (grey, dashed, crosses
    at each planned pose).
    """
    ax = _axes(ax, three_d)
    chosen = [r for r in tr.runs if runs is None or r.run in runs]
    if plan is not None:
        _draw_plan(plan, ax, three_d)
    elif chosen:
        _line(ax, chosen[0].planned_centres, three_d, c="0.4", ls="--", marker="x", lw=1, label="planned")
    # tab10 without blue and red, plot.plan's rolls and flights
    colours = [plt.get_cmap("tab10")(k) for k in (1, 2, 4, 5, 6, 8, 9, 7)]
    for i, r in enumerate(chosen):
        c = colours[i % len(colours)]
        _line(ax, r.path_centres, three_d, c=c, lw=1.2, label=f"run {r.run}: {r.verdict}")
        _line(ax, r.measured_centres, three_d, c=c, ls="none", marker="o", ms=4)
    ax.set_xlabel("x (m)"), ax.set_ylabel("y (m)")
    if three_d:
        ax.set_zlabel("z (m)")
    return ax
