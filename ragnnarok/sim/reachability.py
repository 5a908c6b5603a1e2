"""Can the robot reach every part of a floor plan? A check for hand-written and imported plans.

The simulator drives the robot on a roadmap (:func:`ragnnarok.sim.motion.build_roadmap`): nodes
with 0.45 m clearance, edges with 0.32 m, its largest connected part. A room whose doorway is
narrower than the robot, or that has no doorway at all, is then never visited, and a mapping
trial there cannot map it. :func:`unreachable_regions` finds every free region of the plan, of at
least ``min_area_m2``, where the robot would fit but that the roadmap does not reach, so
``--check`` and ``simulate --env`` can name it (its centre and size) before anything runs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

#: The roadmap's edge clearance (m): a robot centre this far from every wall can pass.
ROBOT_CLEARANCE_M = 0.32


@dataclass(frozen=True)
class Region:
    """A free region of the plan (world frame, m): its centre, extent and area (m^2)."""

    center: tuple[float, float]
    size: tuple[float, float]
    area_m2: float

    def describe(self) -> str:
        return (f"a {self.size[0]:.1f} x {self.size[1]:.1f} m region around ({self.center[0]:.1f}, "
                f"{self.center[1]:.1f}) ({self.area_m2:.1f} m^2)")


def _inside_a_box(env, x: float, y: float) -> bool:
    """Whether ``(x, y)`` (world m) lies inside one of the plan's boxes (their outlines are what the
    clearance raster draws, so a large box's inside looks like an enclosed free region)."""
    for b in getattr(env, "boxes", ()):
        c, s = math.cos(b.yaw), math.sin(b.yaw)
        dx, dy = x - b.center[0], y - b.center[1]
        if abs(c * dx + s * dy) <= b.size[0] / 2 and abs(-s * dx + c * dy) <= b.size[1] / 2:
            return True
    return False


def unreachable_regions(env, min_area_m2: float = 2.0) -> tuple[list[Region], int]:
    """The plan's free regions the robot fits in but its roadmap does not reach (largest first),
    and the roadmap's node count (0: no free space wide enough for the robot anywhere)."""
    from ragnnarok.sim.motion import build_roadmap, clearance_lookup, clearance_map

    layout = env.realise()
    res = 0.05
    dist, origin = clearance_map(layout, res)
    fits = dist >= ROBOT_CLEARANCE_M
    lab, n = ndimage.label(fits)
    if n == 0:
        return [], 0
    try:
        rm = build_roadmap(layout)
        nodes = rm.nodes
    except ValueError:  # no node at all: numpy's argmax of an empty count
        nodes = np.zeros((0, 2))
    reached = set(np.unique(clearance_lookup(lab, origin, res, nodes)).tolist()) - {0}  # any raster
    out = []
    for k, sl in enumerate(ndimage.find_objects(lab), start=1):
        if k in reached or sl is None:
            continue
        cells = lab[sl] == k
        area = float(cells.sum()) * res * res
        if area < min_area_m2:
            continue
        ys, xs = np.nonzero(cells)
        x = origin[0] + (xs + sl[1].start) * res
        y = origin[1] + (ys + sl[0].start) * res
        if _inside_a_box(env, float(x.mean()), float(y.mean())):  # a solid box's inside (a rack), not a room
            continue
        # the region the robot's centre can take, grown by its clearance: the room as a reader sees it
        size = (float(x.max() - x.min()) + 2 * ROBOT_CLEARANCE_M, float(y.max() - y.min()) + 2 * ROBOT_CLEARANCE_M)
        out.append(Region((float(x.mean()), float(y.mean())), size, area))
    return sorted(out, key=lambda r: -r.area_m2), len(nodes)


def reachability_warnings(env, source: str = "") -> list[str]:
    """One line per unreachable region of ``env`` (``source``: its plan file), or for a plan where
    the robot fits nowhere."""
    regions, nodes = unreachable_regions(env)
    where = f"{source}: " if source else f"{env.name}: "
    if nodes == 0:
        return [f"{where}no free space {2 * ROBOT_CLEARANCE_M:.2f} m wide anywhere: the robot cannot be placed"]
    return [f"{where}{r.describe()} is not reachable by the robot (no opening {2 * ROBOT_CLEARANCE_M:.2f} m wide "
            "into it): no trial will visit or map it" for r in regions]
