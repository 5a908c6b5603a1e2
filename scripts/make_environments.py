"""Writes the three built-in floor plans to ragnnarok/sim/environments/*.yaml.

    python scripts/make_environments.py

env1_office (test, unseen), env2_basement (training), env3_hall (test, unseen):
the paper trains on environment 2 and tests on 1 and 3.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ragnnarok.sim.environment import Box, Environment, Material, PointObject

OUT = Path(__file__).resolve().parents[1] / "ragnnarok" / "sim" / "environments"


def wall_with_doors(a, b, doors, mat):
    """Polylines of the wall a->b with door gaps (centre offset along the wall, width)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    L = np.linalg.norm(b - a)
    u = (b - a) / L
    cuts = sorted((c - w / 2, c + w / 2) for c, w in doors)
    out, s = [], 0.0
    for c0, c1 in cuts:
        if c0 > s:
            out.append((mat, np.array([a + s * u, a + c0 * u])))
        s = c1
    if s < L:
        out.append((mat, np.array([a + s * u, b])))
    return out


def rect(x0, y0, x1, y1, mat):
    return [(mat, np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]], float))]


C, P, G, M, W = Material.CONCRETE, Material.PLASTERBOARD, Material.GLASS, Material.METAL, Material.WOOD


def office() -> Environment:
    walls = rect(0, 0, 16, 11, C)
    # meeting room (glass front) in the north-east corner
    walls += wall_with_doors([10, 11], [10, 7], [(1.8, 1.2)], G)
    walls += wall_with_doors([10, 7], [16, 7], [], G)
    # plasterboard partition with two doors (kitchen / print room in the west)
    walls += wall_with_doors([4, 0], [4, 7], [(2.0, 1.2), (5.4, 1.2)], P)
    walls += wall_with_doors([0, 7], [4, 7], [], P)
    boxes = []
    for i, (x, y) in enumerate([(6.0, 2.0), (8.2, 2.0), (6.0, 4.6), (8.2, 4.6), (12.2, 2.2), (12.2, 4.6)]):
        boxes.append(Box(W, np.array([x, y]), np.array([1.6, 0.8]), 0.0, True, 0.3, np.deg2rad(8)))
    boxes += [Box(M, np.array([15.6, 3.5]), np.array([0.5, 1.8]), 0.0, False),  # metal cabinet
              Box(M, np.array([0.4, 9.0]), np.array([0.5, 1.2]), 0.0, False),
              Box(W, np.array([13.0, 9.0]), np.array([2.4, 1.1]), 0.0, True, 0.3, np.deg2rad(10)),  # meeting table
              Box(C, np.array([8.0, 7.5]), np.array([0.4, 0.4]), 0.0, False),  # pillar
              Box(W, np.array([2.0, 3.5]), np.array([1.2, 0.6]), 0.0, True, 0.4, np.deg2rad(15))]
    rng = np.random.default_rng(1)
    points = [PointObject(M, np.array(p), -6.0, True, 0.5) for p in
              [(6.0, 3.1), (8.2, 3.1), (6.0, 5.7), (8.2, 5.7), (12.2, 3.3), (12.2, 5.7), (11.8, 8.0), (14.2, 8.0)]]
    points += [PointObject(M, np.array([x, y]), -10.0, True, 0.3)
               for x, y in rng.uniform([5, 8.5], [9, 10.5], (3, 2))]  # bins, chairs by the window
    return Environment("env1_office", walls, boxes, points,
                       "Office floor: desks and chairs, plasterboard partition, glass meeting room.")


def basement() -> Environment:
    walls = rect(0, 0, 22, 12, C)
    # central corridor between y = 5 and y = 7.2, rooms on both sides with doors
    walls += wall_with_doors([0, 5], [22, 5], [(2.5, 1.2), (8.5, 1.2), (14.0, 1.2), (19.5, 1.2)], C)
    walls += wall_with_doors([0, 7.2], [22, 7.2], [(4.0, 1.2), (11.0, 1.2), (17.5, 1.2)], C)
    for x in (6.0, 12.0, 17.0):
        walls += [(C, np.array([[x, 0], [x, 5]], float))]
    for x in (8.0, 15.0):
        walls += [(P, np.array([[x, 7.2], [x, 12]], float))]
    boxes = [Box(M, np.array([2.0, 0.5]), np.array([2.5, 0.5]), 0.0, False),  # metal shelves
             Box(M, np.array([9.0, 0.4]), np.array([3.0, 0.5]), 0.0, False),
             Box(M, np.array([21.5, 2.5]), np.array([0.5, 3.0]), 0.0, False),
             Box(W, np.array([3.0, 2.8]), np.array([1.4, 0.7]), 0.0, True, 0.4, np.deg2rad(20)),
             Box(W, np.array([14.5, 2.5]), np.array([1.8, 0.8]), 0.0, True, 0.4, np.deg2rad(15)),
             Box(W, np.array([4.0, 10.0]), np.array([2.0, 0.9]), 0.0, True, 0.4, np.deg2rad(15)),
             Box(W, np.array([11.5, 9.8]), np.array([1.2, 1.2]), 0.0, True, 0.4, np.deg2rad(25)),
             Box(M, np.array([19.0, 11.5]), np.array([3.0, 0.5]), 0.0, False),
             Box(C, np.array([11.0, 6.1]), np.array([0.3, 0.3]), 0.0, False)]
    points = [PointObject(M, np.array(p), -4.0, True, 0.4) for p in
              [(9.5, 3.0), (20.0, 1.0), (2.0, 9.0), (13.0, 10.5), (18.0, 9.0), (6.5, 6.8)]]
    points += [PointObject(M, np.array(p), 0.0, False) for p in [(0.3, 6.1), (21.7, 6.1)]]  # pipes, radiators
    return Environment("env2_basement", walls, boxes, points,
                       "Basement: a long concrete corridor with rooms on both sides, metal shelving.")


def hall() -> Environment:
    width, height = 18.0, 12.0
    walls = [(C, np.array([[0, 0], [width, 0]], float)), (C, np.array([[width, 0], [width, height]], float)),
             (C, np.array([[0, height], [0, 0]], float))]
    # glass facade with metal mullions along the north side
    walls += [(G, np.array([[x, height], [x + 1.5, height]], float)) for x in np.arange(0, width, 1.5)]
    boxes = []
    for x in (4.5, 9.0, 13.5):
        for y in (3.5, 8.5):
            boxes.append(Box(C, np.array([x, y]), np.array([0.6, 0.6]), 0.0, False))  # pillars
    boxes += [Box(M, np.array([2.2, 6.0]), np.array([0.9, 0.9]), np.deg2rad(45), True, 0.4, np.deg2rad(30)),
              Box(M, np.array([15.8, 6.0]), np.array([0.9, 0.9]), 0.0, True, 0.4, np.deg2rad(30)),
              Box(W, np.array([6.8, 6.0]), np.array([1.8, 0.9]), 0.0, True, 0.5, np.deg2rad(30)),
              Box(W, np.array([11.2, 6.0]), np.array([1.8, 0.9]), 0.0, True, 0.5, np.deg2rad(30)),
              Box(W, np.array([9.0, 1.0]), np.array([3.5, 0.7]), 0.0, False),  # reception desk
              Box(P, np.array([16.8, 10.5]), np.array([1.6, 2.2]), 0.0, False)]  # kiosk
    points = [PointObject(M, np.array([x, height - 0.05]), -2.0, False) for x in np.arange(1.5, width, 1.5)]  # mullions
    points += [PointObject(M, np.array(p), -6.0, True, 0.6) for p in
               [(3.0, 2.0), (15.0, 2.0), (3.0, 10.0), (14.5, 9.5), (9.0, 10.5)]]
    return Environment("env3_hall", walls, boxes, points,
                       "Open hall (18 x 12 m): concrete pillars, a glass facade with metal mullions, movable stands.")


if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    for env in (office(), basement(), hall()):
        env.save(OUT / f"{env.name}.yaml")
        print("wrote", OUT / f"{env.name}.yaml")
