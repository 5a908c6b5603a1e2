"""Procedural indoor floor plans in the simulator's environment format.

:func:`generate_plan` builds a seeded, connected floor plan of one of four styles:

- ``offices``: a corridor along the long side with rooms on one or both sides, a door per room
  (the recipe of office and basement floors);
- ``rooms``: recursive binary space partitioning of the rectangle into rooms, each split wall cut by
  one or two doorways (so every room is reachable);
- ``hall``: an open hall with a grid of pillars and a few free-standing partitions;
- ``warehouse``: metal rack rows with aisles and cross aisles, and a glass office in a corner
  (drawn only when asked for: its share is 0 by default).

Sizes span the built-in plans (16 x 11, 22 x 12, 18 x 12 m) and beyond: outer walls 10-32 m by
8-20 m, rooms from 3 m, corridors 1.6-3 m, doorways 1.0-1.4 m (wide enough for the robot's 0.45 m
clearance; published plan sets put real doorways at 0.8-1.2 m and corridors at 1.2-3 m). Interior
walls take the project's materials in fixed shares (``FloorPlanConfig.wall_materials``), a facade
may be glass with metal mullions, and rooms get desks, chairs, shelving and cabinets that keep
doorways and passages free. Every plan is checked: the robot's roadmap
(:func:`ragnnarok.sim.motion.build_roadmap`) must reach nearly every room, else the next sub-seed
is tried. A plan is an :class:`~ragnnarok.sim.environment.Environment`: save it as YAML, open,
plot and edit it like the built-ins.

Units: metres and degrees in the YAML; the plan's frame is the world frame, origin at a corner.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ragnnarok import stable_math as sm
from ragnnarok.sim.environment import Box, Environment, Material, PointObject

Rect = tuple[float, float, float, float]  # x0, y0, x1, y1


@dataclass(frozen=True)
class FloorPlanConfig:
    """Ranges the generator draws from (m unless named otherwise)."""

    width_m: tuple[float, float] = (10.0, 32.0)
    depth_m: tuple[float, float] = (8.0, 20.0)
    styles: tuple[str, ...] = ("offices", "rooms", "hall", "warehouse")
    #: warehouses only on request (``--style warehouse``): a share of 0 keeps the draws of the
    #: committed plans, generated before the style existed
    style_shares: tuple[float, ...] = (0.4, 0.4, 0.2, 0.0)
    min_room_m: float = 3.0
    corridor_m: tuple[float, float] = (1.6, 3.0)
    door_m: tuple[float, float] = (1.0, 1.4)
    #: material shares of interior walls (by wall); the outer walls are concrete
    wall_materials: dict[str, float] = field(default_factory=lambda: {
        "plasterboard": 0.5, "concrete": 0.25, "glass": 0.17, "metal": 0.08})
    glass_facade_share: float = 0.3  # plans with one outer side as a glass facade with metal mullions
    furniture_per_10m2: tuple[float, float] = (0.4, 1.2)
    door_keepout_m: float = 1.3  # no furniture this close to a doorway's centre
    passage_m: float = 0.95  # free gap kept between free-standing furniture and anything else
    min_reachable_rooms: float = 0.9  # share of rooms the robot's roadmap must reach
    rack_depth_m: tuple[float, float] = (0.8, 1.2)  # warehouse rack rows (metal)
    aisle_m: tuple[float, float] = (1.8, 2.6)  # between rack rows, and the cross aisles at their ends


@dataclass
class _Plan:
    walls: list[tuple[Material, NDArray[np.float64]]] = field(default_factory=list)
    rooms: list[Rect] = field(default_factory=list)
    doors: list[NDArray[np.float64]] = field(default_factory=list)
    boxes: list[Box] = field(default_factory=list)
    points: list[PointObject] = field(default_factory=list)


def _material(rng: np.random.Generator, shares: dict[str, float]) -> Material:
    names = list(shares)
    p = np.array([shares[n] for n in names], float)
    return Material[names[int(rng.choice(len(names), p=p / p.sum()))].upper()]


def _wall_with_doors(plan: _Plan, a: NDArray[np.float64], b: NDArray[np.float64], mat: Material,
                     doors: list[tuple[float, float]]) -> None:
    """A straight wall from ``a`` to ``b`` with gaps: ``doors`` are ``(centre along the wall, width)``."""
    length = float(np.linalg.norm(b - a))
    u = (b - a) / length
    s = 0.0
    for c, w in sorted(doors):
        lo, hi = c - w / 2, c + w / 2
        if lo - s > 0.05:
            plan.walls.append((mat, np.array([a + s * u, a + lo * u])))
        plan.doors.append(a + c * u)
        s = hi
    if length - s > 0.05:
        plan.walls.append((mat, np.array([a + s * u, b])))


def _door_positions(rng: np.random.Generator, length: float, cfg: FloorPlanConfig, n: int = 1) -> list[tuple[float, float]]:
    out: list[tuple[float, float]] = []
    for _ in range(n * 10):
        if len(out) == n:
            break
        w = float(rng.uniform(*cfg.door_m))
        margin = 0.35 + w / 2
        if length < 2 * margin + 0.1:
            continue
        c = float(rng.uniform(margin, length - margin))
        if all(abs(c - c2) > (w + w2) / 2 + 0.6 for c2, w2 in out):
            out.append((c, w))
    return out


def _offices(rng: np.random.Generator, plan: _Plan, W: float, H: float, cfg: FloorPlanConfig) -> None:
    cw = float(rng.uniform(*cfg.corridor_m))
    two_sided = H >= 2 * cfg.min_room_m + cw + 0.5 and rng.random() < 0.7
    y0 = float(rng.uniform(cfg.min_room_m, H - cfg.min_room_m - cw)) if two_sided else float(
        rng.choice([0.0, H - cw]) if H < 2 * cfg.min_room_m + cw else rng.uniform(cfg.min_room_m, H - cw))
    y1 = y0 + cw
    sides = [(0.0, y0, y0), (y1, H, y1)]  # (room strip y-range, corridor wall y)
    for lo, hi, wall_y in sides:
        if hi - lo < cfg.min_room_m * 0.9:
            continue
        mat = _material(rng, cfg.wall_materials)
        # rooms along this strip
        xs = [0.0]
        while W - xs[-1] > cfg.min_room_m * 2:
            xs.append(xs[-1] + float(rng.uniform(cfg.min_room_m, min(7.0, W - xs[-1] - cfg.min_room_m))))
        xs.append(W)
        doors = []
        for xa, xb in zip(xs[:-1], xs[1:]):
            plan.rooms.append((xa, lo, xb, hi))
            d = _door_positions(rng, xb - xa, cfg)
            doors += [(xa + c, w) for c, w in d]
        _wall_with_doors(plan, np.array([0.0, wall_y]), np.array([W, wall_y]), mat, doors)
        for x in xs[1:-1]:  # walls between rooms; sometimes a door between neighbours
            m2 = _material(rng, cfg.wall_materials)
            d = _door_positions(rng, hi - lo, cfg) if rng.random() < 0.3 else []
            _wall_with_doors(plan, np.array([x, lo]), np.array([x, hi]), m2, d)
    plan.rooms.append((0.0, y0, W, y1))  # the corridor


def _bsp(rng: np.random.Generator, plan: _Plan, rect: Rect, cfg: FloorPlanConfig, depth: int = 0) -> None:
    x0, y0, x1, y1 = rect
    w, h = x1 - x0, y1 - y0
    can_x, can_y = w >= 2 * cfg.min_room_m, h >= 2 * cfg.min_room_m
    stop = (not can_x and not can_y) or (depth >= 2 and rng.random() < 0.35) or w * h < 20.0
    if stop:
        plan.rooms.append(rect)
        return
    split_x = can_x and (not can_y or w / max(h, 1e-9) > rng.uniform(0.7, 1.4))
    mat = _material(rng, cfg.wall_materials)
    if split_x:
        x = float(rng.uniform(x0 + cfg.min_room_m, x1 - cfg.min_room_m))
        d = _door_positions(rng, h, cfg, 2 if h > 8 else 1)
        _wall_with_doors(plan, np.array([x, y0]), np.array([x, y1]), mat, d)
        _bsp(rng, plan, (x0, y0, x, y1), cfg, depth + 1)
        _bsp(rng, plan, (x, y0, x1, y1), cfg, depth + 1)
    else:
        y = float(rng.uniform(y0 + cfg.min_room_m, y1 - cfg.min_room_m))
        d = _door_positions(rng, w, cfg, 2 if w > 8 else 1)
        _wall_with_doors(plan, np.array([x0, y]), np.array([x1, y]), mat, d)
        _bsp(rng, plan, (x0, y0, x1, y), cfg, depth + 1)
        _bsp(rng, plan, (x0, y, x1, y1), cfg, depth + 1)


def _hall(rng: np.random.Generator, plan: _Plan, W: float, H: float, cfg: FloorPlanConfig) -> None:
    pitch = float(rng.uniform(4.0, 7.0))
    s = float(rng.uniform(0.35, 0.6))
    for x in np.arange(pitch, W - pitch / 2, pitch):
        for y in np.arange(pitch, H - pitch / 2, pitch):
            plan.boxes.append(Box(Material.CONCRETE, np.array([x, y]), np.array([s, s])))
    for _ in range(int(rng.integers(1, 4))):  # free-standing partitions
        horiz = rng.random() < 0.5
        length = float(rng.uniform(2.0, 5.0))
        c = np.array([rng.uniform(2.5, W - 2.5), rng.uniform(2.5, H - 2.5)])
        d = np.array([length / 2, 0.0]) if horiz else np.array([0.0, length / 2])
        plan.walls.append((_material(rng, cfg.wall_materials), np.array([c - d, c + d])))
    plan.rooms.append((0.0, 0.0, W, H))


def _warehouse(rng: np.random.Generator, plan: _Plan, W: float, H: float, cfg: FloorPlanConfig) -> None:
    """Metal rack rows along the long side with aisles between them and cross aisles at both ends
    (a row longer than 14 m gets a middle cross aisle), and a glass-walled office in the far corner,
    its door on the cross aisle. Every aisle is a room for the reachability check."""
    ow, oh = float(rng.uniform(3.0, 4.5)), float(rng.uniform(3.0, 4.0))
    door = _door_positions(rng, oh, cfg)
    _wall_with_doors(plan, np.array([W - ow, H]), np.array([W - ow, H - oh]), Material.GLASS, door)
    plan.walls.append((Material.GLASS, np.array([[W - ow, H - oh], [W, H - oh]])))
    plan.rooms.append((W - ow, H - oh, W, H))
    cross = float(rng.uniform(*cfg.aisle_m))
    x0, x1 = cross, W - ow - cross
    plan.rooms += [(0.0, 0.0, x0, H), (x1, 0.0, W - ow, H)]
    if x1 - x0 < 4.0:
        return
    splits = [(x0, x1)] if x1 - x0 <= 14.0 else [(x0, (x0 + x1) / 2 - cross / 2), ((x0 + x1) / 2 + cross / 2, x1)]
    y = float(rng.uniform(*cfg.aisle_m))
    plan.rooms += [(a, 0.0, b, y) for a, b in splits]
    while True:
        depth = float(rng.uniform(*cfg.rack_depth_m))
        if y + depth > H - cfg.aisle_m[0]:
            break
        aisle = float(rng.uniform(*cfg.aisle_m))
        for a, b in splits:
            plan.boxes.append(Box(Material.METAL, np.array([(a + b) / 2, y + depth / 2]), np.array([b - a, depth])))
            plan.rooms.append((a, y + depth, b, min(y + depth + aisle, H)))
        y += depth + aisle


def _outer(rng: np.random.Generator, plan: _Plan, W: float, H: float, cfg: FloorPlanConfig) -> None:
    corners = np.array([[0, 0], [W, 0], [W, H], [0, H], [0, 0]], float)
    if rng.random() < cfg.glass_facade_share:
        side = int(rng.integers(4))
        for k in range(4):
            a, b = corners[k], corners[k + 1]
            if k != side:
                plan.walls.append((Material.CONCRETE, np.array([a, b])))
                continue
            plan.walls.append((Material.GLASS, np.array([a, b])))
            n = int(np.linalg.norm(b - a) // 1.5)
            for t in np.linspace(0, 1, n + 1)[1:-1]:  # metal mullions, as env3's facade
                plan.points.append(PointObject(Material.METAL, a + t * (b - a), -2.0))
    else:
        plan.walls.append((Material.CONCRETE, corners))


def _segments(plan: _Plan) -> NDArray[np.float64]:
    segs = [np.array([p[i], p[i + 1]]) for _, p in plan.walls for i in range(len(p) - 1)]
    for b in plan.boxes:
        c = b.corners()
        segs += [np.array([c[k], c[(k + 1) % 4]]) for k in range(4)]
    return np.array(segs, float).reshape(-1, 2, 2)


def _seg_dist(p: NDArray[np.float64], segs: NDArray[np.float64]) -> NDArray[np.float64]:
    """Distance of each point in ``p`` (N, 2) to the nearest segment."""
    a, b = segs[:, 0], segs[:, 1]
    ab = b - a
    t = np.clip(np.einsum("nsk,sk->ns", p[:, None] - a[None], ab) / np.maximum((ab * ab).sum(1), 1e-12), 0, 1)
    q = a[None] + t[..., None] * ab[None]
    return np.linalg.norm(p[:, None] - q, axis=2).min(1)


def _furnish(rng: np.random.Generator, plan: _Plan, cfg: FloorPlanConfig, style: str) -> None:
    doors = np.array(plan.doors).reshape(-1, 2)
    kinds = [("desk", Material.WOOD, (1.2, 1.8), (0.6, 0.9), True, 0.45),
             ("shelf", Material.METAL, (1.0, 2.0), (0.4, 0.6), False, 0.2),
             ("cabinet", Material.METAL, (0.5, 0.9), (0.4, 0.6), True, 0.15),
             ("table", Material.WOOD, (0.8, 1.2), (0.8, 1.2), True, 0.2)]
    p = np.array([k[5] for k in kinds])
    for x0, y0, x1, y1 in plan.rooms:
        area = (x1 - x0) * (y1 - y0)
        if min(x1 - x0, y1 - y0) < 2.5:  # corridors stay clear
            continue
        n = int(round(area / 10 * rng.uniform(*cfg.furniture_per_10m2)))
        for _ in range(n):
            name, mat, ls, ws, movable, _ = kinds[int(rng.choice(len(kinds), p=p / p.sum()))]
            size = np.array([rng.uniform(*ls), rng.uniform(*ws)])
            for _try in range(30):
                against = rng.random() < 0.6
                yaw = 0.0 if rng.random() < 0.5 else np.pi / 2
                half = np.abs(np.array([[sm.cos(yaw), sm.sin(yaw)], [sm.sin(yaw), sm.cos(yaw)]]) @ size) / 2
                if against:  # along one of the room's walls, 5 cm off it
                    side = int(rng.integers(4))
                    cx = rng.uniform(x0 + half[0] + 0.05, max(x0 + half[0] + 0.06, x1 - half[0] - 0.05))
                    cy = rng.uniform(y0 + half[1] + 0.05, max(y0 + half[1] + 0.06, y1 - half[1] - 0.05))
                    cx = [cx, x1 - half[0] - 0.05, cx, x0 + half[0] + 0.05][side]
                    cy = [y0 + half[1] + 0.05, cy, y1 - half[1] - 0.05, cy][side]
                    gap_walls = 0.0
                else:
                    cx = rng.uniform(x0 + half[0] + cfg.passage_m, x1 - half[0] - cfg.passage_m) \
                        if x1 - x0 > 2 * (half[0] + cfg.passage_m) else None
                    cy = rng.uniform(y0 + half[1] + cfg.passage_m, y1 - half[1] - cfg.passage_m) \
                        if y1 - y0 > 2 * (half[1] + cfg.passage_m) else None
                    if cx is None or cy is None:
                        continue
                    gap_walls = cfg.passage_m
                box = Box(mat, np.array([cx, cy]), size, yaw, movable, 0.3 if movable else 0.0,
                          np.deg2rad(8.0) if movable else 0.0)
                c = box.corners()
                probe = np.vstack([c, box.center[None], (c + np.roll(c, 1, 0)) / 2])
                if len(doors) and np.linalg.norm(probe[:, None] - doors[None], axis=2).min() < cfg.door_keepout_m:
                    continue
                others = [b for b in plan.boxes]
                if others:
                    oc = np.array([b.corners() for b in others]).reshape(-1, 4, 2)
                    osegs = np.array([[q[k], q[(k + 1) % 4]] for q in oc for k in range(4)])
                    if _seg_dist(probe, osegs).min() < cfg.passage_m:
                        continue
                wsegs = np.array([np.array([p[i], p[i + 1]]) for _, p in plan.walls
                                  for i in range(len(p) - 1)]).reshape(-1, 2, 2)
                if gap_walls and _seg_dist(probe, wsegs).min() < gap_walls:
                    continue
                plan.boxes.append(box)
                if name == "desk":  # a chair: a metal point scatterer in front of the desk
                    off = np.array([-sm.sin(yaw), sm.cos(yaw)]) * (size[1] / 2 + 0.35)
                    chair = box.center + off * (1 if rng.random() < 0.5 else -1)
                    if x0 < chair[0] < x1 and y0 < chair[1] < y1:
                        plan.points.append(PointObject(Material.METAL, chair, float(rng.uniform(-7, -4)), True, 0.3))
                break


def _reachable_share(env: Environment, rooms: list[Rect]) -> float:
    from ragnnarok.sim.motion import build_roadmap

    rm = build_roadmap(env.realise())
    if len(rm.nodes) < 30:
        return 0.0
    hit = 0
    for x0, y0, x1, y1 in rooms:
        inside = (rm.nodes[:, 0] > x0) & (rm.nodes[:, 0] < x1) & (rm.nodes[:, 1] > y0) & (rm.nodes[:, 1] < y1)
        hit += bool(inside.any())
    return hit / max(len(rooms), 1)


def generate_plan(seed: int, name: str | None = None, cfg: FloorPlanConfig | None = None,
                  max_tries: int = 20) -> Environment:
    """A connected floor plan from ``seed`` (the same seed gives the same plan). Raises
    ``RuntimeError`` if no sub-seed gives a plan whose rooms the robot can reach."""
    cfg = cfg or FloorPlanConfig()
    for attempt in range(max_tries):
        rng = np.random.default_rng(np.random.SeedSequence([int(seed), attempt]))
        W, H = float(rng.uniform(*cfg.width_m)), float(rng.uniform(*cfg.depth_m))
        W, H = round(W, 2), round(H, 2)
        style = cfg.styles[int(rng.choice(len(cfg.styles), p=np.array(cfg.style_shares) / sum(cfg.style_shares)))]
        plan = _Plan()
        _outer(rng, plan, W, H, cfg)
        if style == "offices":
            _offices(rng, plan, W, H, cfg)
        elif style == "rooms":
            _bsp(rng, plan, (0.0, 0.0, W, H), cfg)
        elif style == "warehouse":
            _warehouse(rng, plan, W, H, cfg)
        else:
            _hall(rng, plan, W, H, cfg)
        _furnish(rng, plan, cfg, style)
        env = Environment(name or f"plan_{seed:04d}", plan.walls, plan.boxes, plan.points,
                          f"generated ({style}, seed {seed}, try {attempt}): {W:.1f} x {H:.1f} m, "
                          f"{len(plan.rooms)} rooms or corridors, {len(plan.doors)} doorways")
        if _reachable_share(env, plan.rooms) >= cfg.min_reachable_rooms:
            return env
    raise RuntimeError(f"no connected floor plan from seed {seed} in {max_tries} tries")


def generate_plans(n: int, seed: int = 0, prefix: str = "plan", cfg: FloorPlanConfig | None = None) -> list[Environment]:
    """``n`` plans named ``<prefix>_<i>`` (i = 0..n-1), plan i from the seed sequence (seed, i)."""
    return [generate_plan(int(np.random.SeedSequence([seed, i]).generate_state(1)[0]), f"{prefix}_{i:03d}", cfg)
            for i in range(n)]


def plan_stats(env: Environment) -> dict[str, float]:
    """Size and composition of a plan: bounds (m), wall length by material (m), counts."""
    layout = env.realise()
    x0, y0, x1, y1 = layout.bounds()
    seg = layout.seg
    length = np.linalg.norm(seg[:, 1] - seg[:, 0], axis=1)
    wall_len = {m.name.lower(): 0.0 for m in Material}
    n_wall = sum(len(p) - 1 for _, p in env.walls)
    for m, l in zip(layout.seg_mat[:n_wall], length[:n_wall]):
        wall_len[Material(int(m)).name.lower()] += float(l)
    return {"width_m": x1 - x0, "depth_m": y1 - y0, "area_m2": (x1 - x0) * (y1 - y0), "boxes": len(env.boxes),
            "points": len(env.points), **{f"wall_{k}_m": v for k, v in wall_len.items()}}
