"""Reference maps that cover the plan: warehouse plans with rack rows, a mapping run on a coverage
route that enters every aisle and closes its loop, and the coverage share that flags a map of part
of a plan (issue 40 #1, decision 0026)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bench.reference_map import COVERAGE_M, MIN_COVERAGE, map_quality
from ragnnarok.sim.builtin import load_environment
from ragnnarok.sim.environment import Environment, Material
from ragnnarok.sim.floorplan import FloorPlanConfig, generate_plan, generate_plans
from ragnnarok.sim.motion import coverage_share, drive_route
from ragnnarok.sim.simulator import SimConfig, TrialSpec, trial_rngs, trial_roadmap, trial_route

ROOT = Path(__file__).resolve().parents[1]
WAREHOUSES = ROOT / "bench" / "plans" / "warehouses"
WAREHOUSE = FloorPlanConfig(styles=("warehouse",), style_shares=(1.0,))


def _aisles(env: Environment) -> list[tuple[float, float, float, float]]:
    """The aisles between consecutive rack rows (x0, y0, x1, y1), from the plan's metal racks."""
    racks = [b for b in env.boxes if b.material == Material.METAL and b.size[0] >= 4.0]
    out = []
    for x in sorted({round(float(b.center[0]), 3) for b in racks}):
        row = sorted((b for b in racks if round(float(b.center[0]), 3) == x), key=lambda b: b.center[1])
        for lo, hi in zip(row, row[1:]):
            out.append((lo.center[0] - lo.size[0] / 2, lo.center[1] + lo.size[1] / 2,
                        lo.center[0] + lo.size[0] / 2, hi.center[1] - hi.size[1] / 2))
    return out


def _drive(env: Environment, route: str, n_frames: int) -> tuple[np.ndarray, float, object]:
    """The mapping trial's true path (world m, 20 Hz) on ``route`` for ``n_frames`` frames, its
    planned length, and the roadmap (motion only: no sensors)."""
    cfg = SimConfig(route=route)
    spec = TrialSpec(env.name, 99, n_frames, 1234, 0, "map")
    rm = trial_roadmap(env, spec, cfg)
    rng = trial_rngs(spec.seed)[0]
    n_steps = n_frames * 10
    path, planned = trial_route(rm, rng, cfg, cfg.robot.v_max * n_steps / 200 + 5.0)
    robot = drive_route(path, n_steps, 1 / 200, rng, cfg.robot)
    return robot.pose[9::10, :2], planned, rm


def test_the_shipped_warehouse_plans_are_what_the_generator_makes():
    """bench/plans/warehouses/ holds `generate-plans --n 4 --seed 7 --style warehouse --prefix warehouse`."""
    shipped = sorted(WAREHOUSES.glob("warehouse_*.yaml"))
    assert len(shipped) == 4
    made = {p.name: p.to_dict() for p in generate_plans(4, seed=7, prefix="warehouse", cfg=WAREHOUSE)}
    for f in shipped:
        assert Environment.load(f).to_dict() == made[f.stem], f.name


def test_a_warehouse_plan_has_rack_rows_with_reachable_aisles():
    env = generate_plan(21, cfg=WAREHOUSE)
    aisles = _aisles(env)
    assert len(aisles) >= 2 and "warehouse" in env.description
    rm = trial_roadmap(env, TrialSpec(env.name, 0, 10, 5, 0), SimConfig())
    for x0, y0, x1, y1 in aisles:  # the robot's roadmap runs down every aisle
        inside = (rm.nodes[:, 0] > x0) & (rm.nodes[:, 0] < x1) & (rm.nodes[:, 1] > y0) & (rm.nodes[:, 1] < y1)
        assert inside.sum() >= 5, (x0, y0, x1, y1)
    # the other styles' draws are untouched by the new style (its default share is 0)
    assert "warehouse" not in " ".join(p.description for p in generate_plans(8, seed=0))


@pytest.mark.parametrize("name", ["warehouse_001", "warehouse_002"])
def test_a_coverage_route_enters_every_aisle_and_closes_its_loop(name):
    env = Environment.load(WAREHOUSES / f"{name}.yaml")
    planned = _drive(env, "coverage", 10)[1]
    frames = int(np.ceil(planned / 0.33 * 20))  # bench.reference_map's allowance for the tour
    pos, _, rm = _drive(env, "coverage", frames)
    for x0, y0, x1, y1 in _aisles(env):
        # into the aisle's middle half: past a quarter of its length from either end
        q = 0.25 * (x1 - x0)
        inside = (pos[:, 0] > x0 + q) & (pos[:, 0] < x1 - q) & (pos[:, 1] > y0) & (pos[:, 1] < y1)
        assert inside.any(), f"{name}: the coverage run never entered the aisle at x {x0:.1f}-{x1:.1f}, y {y0:.1f}"
    cov = coverage_share(rm, pos, COVERAGE_M)
    assert cov >= 0.98
    # the tour ends where it began (the mapping run closes its loop), then the robot waits or roams
    tour_end = np.flatnonzero(np.linalg.norm(pos - pos[0], axis=1) < 0.6)
    assert tour_end.max() > 0.5 * len(pos)
    # a two-minute random drive of the same plan covers less
    assert coverage_share(rm, _drive(env, "random", 2400)[0], COVERAGE_M) < cov


def test_a_map_of_part_of_the_plan_is_flagged():
    ok = {"quality": {"f1_vs_true_poses": 0.95, "occupied_cells": 100, "occupied_cells_true_poses": 100},
          "slam_heading_mean_deg": 0.3, "coverage_share": MIN_COVERAGE + 0.05}
    assert map_quality(ok) == []
    part = dict(ok, coverage_share=0.6)
    assert map_quality(part) == [f"mapping run covered 60% of the plan < {MIN_COVERAGE:.0%} (within {COVERAGE_M:g} m)"]
    assert map_quality({k: v for k, v in ok.items() if k != "coverage_share"}) == []  # maps built before coverage


def test_the_builtin_mapping_runs_cover_their_environments():
    """The paper's environments keep their two-minute random mapping run (their maps, and every
    result on them, unchanged): it covers each of them above the flag."""
    from ragnnarok.sim.simulator import trial_seed

    for e in ("env1_office", "env2_basement", "env3_hall"):
        env = load_environment(e)
        cfg = SimConfig()
        spec = TrialSpec(e, 99, 2400, trial_seed(0, e, 99), 0, "map")
        rm = trial_roadmap(env, spec, cfg)
        rng = trial_rngs(spec.seed)[0]
        path, _ = trial_route(rm, rng, cfg, cfg.robot.v_max * 2400 * 10 / 200 + 5.0)
        robot = drive_route(path, 24000, 1 / 200, rng, cfg.robot)
        assert coverage_share(rm, robot.pose[9::10, :2], COVERAGE_M) >= MIN_COVERAGE, e
