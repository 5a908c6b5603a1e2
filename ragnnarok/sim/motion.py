"""Robot and pedestrian motion in a floor plan.

A clearance roadmap (lattice nodes far enough from walls, edges with clearance along
them) gives collision-free routes. The robot is a differential drive with Create3
limits following a route with pure pursuit, random cruise speeds, stops and in-place
turns. People walk between random roadmap nodes with pauses and wait when the robot
is close. All states are sampled on the simulator's internal clock (``dt`` seconds).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components, shortest_path

from ragnnarok import stable_math as sm
from ragnnarok.geometry import wrap_angle
from ragnnarok.sim.environment import Layout


@dataclass(frozen=True)
class RobotLimits:
    """Create3-like limits (reference.md s.3)."""

    v_max: float = 0.46  # m/s (0.306 with safety on, 0.46 off)
    v_min_cruise: float = 0.38
    omega_max: float = 1.9  # rad/s
    accel: float = 0.6  # m/s^2
    alpha: float = 4.0  # rad/s^2
    wheel_separation: float = 0.233
    wheel_radius: float = 0.0358
    radius: float = 0.17


@dataclass
class Roadmap:
    nodes: NDArray[np.float64]  # (N, 2) world
    clearance: NDArray[np.float64]  # (N,)
    graph: csr_matrix
    dist: NDArray[np.float64]
    pred: NDArray[np.int64]
    clear_map: NDArray[np.float64]  # distance to the nearest wall on a raster (m)
    map_origin: NDArray[np.float64]
    map_res: float

    def clearance_at(self, p: NDArray[np.float64]) -> NDArray[np.float64]:
        return clearance_lookup(self.clear_map, self.map_origin, self.map_res, p)

    def line_clear(self, a: NDArray[np.float64], b: NDArray[np.float64], clearance: float) -> bool:
        n = int(np.ceil(np.linalg.norm(b - a) / (0.5 * self.map_res))) + 2
        s = np.linspace(0, 1, n)[:, None]
        return bool(self.clearance_at(a + s * (b - a)).min() >= clearance)

    def path(self, a: int, b: int) -> list[int]:
        out = [b]
        while out[-1] != a:
            p = int(self.pred[a, out[-1]])
            if p < 0:
                return [a]
            out.append(p)
        return out[::-1]


def clearance_lookup(dist: NDArray[np.float64], origin: NDArray[np.float64], res: float,
                     p: NDArray[np.float64]) -> NDArray[np.float64]:
    """Clearance (m) at world points ``p (..., 2)`` from a :func:`clearance_map` raster."""
    h, w = dist.shape
    ix = np.clip(np.round((p[..., 0] - origin[0]) / res).astype(int), 0, w - 1)
    iy = np.clip(np.round((p[..., 1] - origin[1]) / res).astype(int), 0, h - 1)
    return dist[iy, ix]


def clearance_map(layout: Layout, res: float = 0.05, margin: float = 0.5) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Distance (m) to the nearest wall on a raster; returns ``(dist, origin_xy)``."""
    x0, y0, x1, y1 = layout.bounds()
    x0, y0, x1, y1 = x0 - margin, y0 - margin, x1 + margin, y1 + margin
    w, h = int(np.ceil((x1 - x0) / res)) + 1, int(np.ceil((y1 - y0) / res)) + 1
    occ = np.zeros((h, w), bool)
    for (ax, ay), (bx, by) in layout.seg:
        n = int(np.ceil(np.hypot(bx - ax, by - ay) / (0.5 * res))) + 1
        s = np.linspace(0, 1, n)
        cx = np.round((ax + s * (bx - ax) - x0) / res).astype(int)
        cy = np.round((ay + s * (by - ay) - y0) / res).astype(int)
        occ[cy, cx] = True
    for px, py in layout.points:
        occ[int(round((py - y0) / res)), int(round((px - x0) / res))] = True
    # outside of the outer boundary counts as occupied: flood fill from the raster border
    free = ~occ
    lab, _ = ndimage.label(free)
    border = np.unique(np.concatenate([lab[0], lab[-1], lab[:, 0], lab[:, -1]]))
    outside = np.isin(lab, border[border > 0])
    dist = ndimage.distance_transform_edt(~(occ | outside)) * res
    return dist, np.array([x0, y0])


def build_roadmap(layout: Layout, spacing: float = 0.4, node_clearance: float = 0.45,
                  edge_clearance: float = 0.32, res: float = 0.05) -> Roadmap:
    dist, origin = clearance_map(layout, res)
    h, w = dist.shape
    xs = np.arange(origin[0] + spacing, origin[0] + w * res - spacing, spacing)
    ys = np.arange(origin[1] + spacing, origin[1] + h * res - spacing, spacing)
    gx, gy = np.meshgrid(xs, ys)
    pts = np.column_stack([gx.ravel(), gy.ravel()])

    c = clearance_lookup(dist, origin, res, pts)
    keep = c >= node_clearance
    nodes, clr = pts[keep], c[keep]
    # 8-neighbour edges with clearance along them
    from scipy.spatial import cKDTree

    tree = cKDTree(nodes)
    pairs = tree.query_pairs(spacing * 1.5, output_type="ndarray")
    s = np.linspace(0, 1, 7)
    mid = nodes[pairs[:, 0], None] + s[None, :, None] * (nodes[pairs[:, 1]] - nodes[pairs[:, 0]])[:, None]
    ok = clearance_lookup(dist, origin, res, mid).min(1) >= edge_clearance
    pairs = pairs[ok]
    lengths = np.linalg.norm(nodes[pairs[:, 0]] - nodes[pairs[:, 1]], axis=1)
    n = len(nodes)
    g = csr_matrix((np.r_[lengths, lengths], (np.r_[pairs[:, 0], pairs[:, 1]], np.r_[pairs[:, 1], pairs[:, 0]])),
                   shape=(n, n))
    _, labels = connected_components(g, directed=False)
    big = labels == np.bincount(labels).argmax()
    idx = np.flatnonzero(big)
    g = g[idx][:, idx]
    nodes, clr = nodes[idx], clr[idx]
    dmat, pred = shortest_path(g, directed=False, return_predecessors=True)
    return Roadmap(nodes, clr, g, dmat, pred, dist, origin, res)


def string_pull(points: NDArray[np.float64], rm: Roadmap, clearance: float = 0.35) -> NDArray[np.float64]:
    """Shortcut a waypoint polyline: from each kept point, jump to the farthest later point
    reachable in a straight line with ``clearance`` (m) to every wall."""
    out = [points[0]]
    i = 0
    while i < len(points) - 1:
        j = len(points) - 1
        while j > i + 1 and not rm.line_clear(points[i], points[j], clearance):
            j -= 1
        out.append(points[j])
        i = j
    return np.array(out)


def random_route(rm: Roadmap, rng: np.random.Generator, length_m: float, start: int | None = None,
                 min_leg_m: float = 3.0) -> NDArray[np.float64]:
    """A polyline through random goals, at least ``length_m`` long, waypoints jittered."""
    cur = int(rng.integers(len(rm.nodes))) if start is None else start
    pts = [rm.nodes[cur]]
    total = 0.0
    while total < length_m:
        far = np.flatnonzero(np.isfinite(rm.dist[cur]) & (rm.dist[cur] >= min_leg_m))
        if len(far) == 0:
            far = np.flatnonzero(np.isfinite(rm.dist[cur]) & (rm.dist[cur] > 0))
        goal = int(rng.choice(far))
        leg = [pts[-1]]
        for k in rm.path(cur, goal)[1:]:
            jitter = rng.uniform(-1, 1, 2) * max(0.0, min(0.15, rm.clearance[k] - 0.45))
            leg.append(rm.nodes[k] + jitter)
        pulled = string_pull(np.array(leg), rm)
        pts.extend(pulled[1:])
        total += float(np.linalg.norm(np.diff(pulled, axis=0), axis=1).sum())
        cur = goal
    return np.array(pts)


def coverage_viewpoints(rm: Roadmap, start: int, cover_m: float = 1.5) -> list[int]:
    """Roadmap nodes whose ``cover_m`` geodesic neighbourhoods cover every node (greedy set cover,
    ties to the lowest index), ordered as a nearest-neighbour tour from ``start`` by geodesic
    distance. Geodesic, so a node behind a rack row or a wall is not covered from the other side."""
    near = rm.dist <= cover_m  # (N, N): node j within cover_m of node i along the roadmap
    left = np.ones(len(rm.nodes), bool)
    chosen: list[int] = []
    while left.any():
        gain = (near & left[None, :]).sum(1)
        best = int(np.argmax(gain))
        chosen.append(best)
        left &= ~near[best]
    tour, cur, todo = [], start, set(chosen) - {start}
    while todo:
        nxt = min(todo, key=lambda k: (rm.dist[cur, k], k))
        tour.append(nxt)
        todo.discard(nxt)
        cur = nxt
    return _two_opt(rm.dist, [start, *tour, start])[1:-1]


def _two_opt(d: NDArray[np.float64], loop: list[int]) -> list[int]:
    """Reverse segments of a closed tour (first = last node) while that shortens it (2-opt)."""
    t = np.array(loop)
    improved = True
    while improved:
        improved = False
        for i in range(1, len(t) - 2):
            a, b = t[i - 1], t[i]
            c, e = t[i + 1:-1], t[i + 2:]
            gain = d[a, b] + d[c, e] - d[a, c] - d[b, e]
            if len(gain) and gain.max() > 1e-9:
                j = i + 1 + int(np.argmax(gain))
                t[i:j + 1] = t[i:j + 1][::-1].copy()
                improved = True
    return [int(k) for k in t]


def coverage_route(rm: Roadmap, rng: np.random.Generator, cover_m: float = 1.5, start: int | None = None
                   ) -> tuple[NDArray[np.float64], float]:
    """A polyline from ``start`` through :func:`coverage_viewpoints` and back to ``start`` (the
    mapping run closes its loop), waypoints jittered as in :func:`random_route`; and its length (m)."""
    cur = int(rng.integers(len(rm.nodes))) if start is None else start
    first = cur
    pts = [rm.nodes[cur]]
    total = 0.0
    for goal in [*coverage_viewpoints(rm, cur, cover_m), first]:
        if goal == cur:
            continue
        leg = [pts[-1]]
        for k in rm.path(cur, goal)[1:]:
            jitter = rng.uniform(-1, 1, 2) * max(0.0, min(0.15, rm.clearance[k] - 0.45))
            leg.append(rm.nodes[k] + jitter)
        pulled = string_pull(np.array(leg), rm)
        pts.extend(pulled[1:])
        total += float(np.linalg.norm(np.diff(pulled, axis=0), axis=1).sum())
        cur = goal
    return np.array(pts), total


def coverage_share(rm: Roadmap, positions: NDArray[np.float64], cover_m: float = 1.5) -> float:
    """Share of the roadmap's nodes within ``cover_m`` (geodesic, along the roadmap) of a node the
    robot passed (the node nearest each of ``positions``, world m): how much of the reachable floor
    a run saw up close."""
    from scipy.spatial import cKDTree

    if len(positions) == 0 or len(rm.nodes) == 0:
        return 0.0
    _, idx = cKDTree(rm.nodes).query(np.asarray(positions, float)[:, :2])
    visited = np.unique(idx)
    return float((rm.dist[visited] <= cover_m).any(0).mean())


@dataclass
class RobotTrajectory:
    """Robot states on the internal clock: ``t, x, y, yaw, v, omega, a_long``."""

    t: NDArray[np.float64]
    pose: NDArray[np.float64]  # (K, 3) T_world_base
    v: NDArray[np.float64]
    omega: NDArray[np.float64]
    accel: NDArray[np.float64]


def drive_route(route: NDArray[np.float64], n_steps: int, dt: float, rng: np.random.Generator,
                limits: RobotLimits = RobotLimits(), lookahead: float = 0.35) -> RobotTrajectory:
    """Follow ``route`` for exactly ``n_steps`` steps (stops at the end if reached early)."""
    pose = np.zeros((n_steps, 3))
    vs = np.zeros(n_steps)
    ws = np.zeros(n_steps)
    x, y = route[0]
    d0 = route[1] - route[0] if len(route) > 1 else np.array([1.0, 0.0])
    yaw = float(sm.arctan2(d0[1], d0[0]))
    v = w = 0.0
    seg = 0
    cruise = rng.uniform(limits.v_min_cruise, limits.v_max)
    next_speed_change = rng.exponential(8.0)
    stop_until = -1.0
    next_stop = rng.exponential(60.0)
    turning = False
    for k in range(n_steps):
        t = k * dt
        pose[k] = (x, y, yaw)
        vs[k], ws[k] = v, w
        # advance along route: pick the lookahead point
        while seg < len(route) - 2 and np.hypot(*(route[seg + 1] - (x, y))) < lookahead:
            seg += 1
        target = route[min(seg + 1, len(route) - 1)]
        at_end = seg >= len(route) - 2 and np.hypot(*(target - (x, y))) < 0.1
        if t >= next_speed_change:
            cruise = rng.uniform(limits.v_min_cruise, limits.v_max)
            next_speed_change = t + rng.exponential(8.0)
        if t >= next_stop:
            stop_until = t + rng.uniform(0.5, 3.0)
            next_stop = t + rng.exponential(60.0)
        alpha = float(wrap_angle(sm.arctan2(target[1] - y, target[0] - x) - yaw))
        if abs(alpha) > np.deg2rad(70):
            turning = True
        elif abs(alpha) < np.deg2rad(15):
            turning = False
        if at_end or t < stop_until:
            v_cmd, w_cmd = 0.0, 0.0
        elif turning:  # in-place turn
            v_cmd = 0.0
            w_cmd = np.sign(alpha) * min(limits.omega_max, 0.6 + 1.2 * abs(alpha))
        else:
            v_cmd = cruise * max(0.3, sm.cos(alpha))
            w_cmd = 2.0 * max(v_cmd, 0.05) * sm.sin(alpha) / lookahead
            w_cmd = float(np.clip(w_cmd, -limits.omega_max, limits.omega_max))
            # slow down where curvature is high (wheel speed limit)
            v_cmd = min(v_cmd, limits.v_max - abs(w_cmd) * limits.wheel_separation / 2)
        v += float(np.clip(v_cmd - v, -limits.accel * dt, limits.accel * dt))
        w += float(np.clip(w_cmd - w, -limits.alpha * dt, limits.alpha * dt))
        # exact unicycle step
        if abs(w) > 1e-9:
            x += v / w * (sm.sin(yaw + w * dt) - sm.sin(yaw))
            y -= v / w * (sm.cos(yaw + w * dt) - sm.cos(yaw))
        else:
            x += v * dt * sm.cos(yaw)
            y += v * dt * sm.sin(yaw)
        yaw = float(wrap_angle(yaw + w * dt))
    t = np.arange(n_steps) * dt
    accel = np.gradient(vs, dt)
    return RobotTrajectory(t, pose, vs, ws, accel)


@dataclass
class PeopleTrajectory:
    """People states on the internal clock: ``pos (K, P, 2)``, ``vel (K, P, 2)``, gait phase."""

    pos: NDArray[np.float64]
    vel: NDArray[np.float64]
    phase: NDArray[np.float64]  # (K, P) gait phase (rad)


def walk_people(rm: Roadmap, n_people: int, robot: RobotTrajectory, dt: float, rng: np.random.Generator,
                speed_range: tuple[float, float] = (1.0, 1.5), keep_away_m: float = 0.8) -> PeopleTrajectory:
    """People walk node to node at 1.0 to 1.5 m/s, pause at goals, and wait near the robot."""
    K = len(robot.t)
    pos = np.zeros((K, n_people, 2))
    vel = np.zeros((K, n_people, 2))
    phase = np.zeros((K, n_people))
    for p in range(n_people):
        far = np.flatnonzero(np.linalg.norm(rm.nodes - robot.pose[0, :2], axis=1) > 2.0)
        cur = int(rng.choice(far if len(far) else np.arange(len(rm.nodes))))
        xy = rm.nodes[cur].copy()
        queue: list[NDArray[np.float64]] = []
        speed = rng.uniform(*speed_range)
        pause_until = rng.uniform(0, 2.0)
        ph = rng.uniform(0, 2 * np.pi)
        for k in range(K):
            t = k * dt
            if not queue and t >= pause_until:
                goal = int(rng.choice(np.flatnonzero(np.isfinite(rm.dist[cur]))))
                queue = [rm.nodes[j] + rng.uniform(-0.1, 0.1, 2) for j in rm.path(cur, goal)[1:]]
                cur = goal
                speed = rng.uniform(*speed_range)
                if not queue:
                    pause_until = t + rng.uniform(0.5, 3.0)
            v = np.zeros(2)
            near_robot = np.linalg.norm(xy - robot.pose[k, :2]) < keep_away_m
            if queue and t >= pause_until and not near_robot:
                d = queue[0] - xy
                dist = np.linalg.norm(d)
                if dist < speed * dt:
                    xy = queue.pop(0)
                    if not queue:
                        pause_until = t + rng.uniform(0.5, 3.0)
                else:
                    v = speed * d / dist
                    xy = xy + v * dt
            pos[k, p], vel[k, p] = xy, v
            ph += 2 * np.pi * 1.8 * dt * (np.linalg.norm(v) > 0.1)  # ~1.8 Hz gait
            phase[k, p] = ph
    return PeopleTrajectory(pos, vel, phase)
