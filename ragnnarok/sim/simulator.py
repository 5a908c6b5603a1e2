"""The trial simulator: environment + motion + sensors -> :class:`Sequence`.

The simulator runs on an internal clock of ``internal_rate_hz`` (200 Hz, also the IMU
rate) and emits a frame every ``internal_rate_hz / frame_rate_hz`` steps. Outputs
that a robot would see (radar, lidar, wheel odometry, IMU) are computed from the
true state through sensor models only; ground truth is stored beside them.
"""

from __future__ import annotations

import functools
import hashlib
import time
from dataclasses import asdict, dataclass, field

import numpy as np

from pydantic import Field

from ragnnarok.config import StrictConfig
from ragnnarok.data.sequence import Ragged, RadarStream, Sequence, SequenceMeta
from ragnnarok.sim.environment import Environment, LayoutChanges
from ragnnarok.sim.motion import RobotLimits, build_roadmap, coverage_route, drive_route, random_route, walk_people
from ragnnarok.sim.radar import RadarConfig, RadarModel, build_static_scatterers
from ragnnarok.sim.sensors import Lidar, LidarConfig, OdometryConfig, measure_odometry


def default_radars() -> tuple[RadarConfig, RadarConfig]:
    """The paper's mounting: front radar at (0.147, 0, 0.11) m facing forward, rear facing back."""
    return (RadarConfig(name="front", T_base_radar=(0.147, 0.0, 0.0)),
            RadarConfig(name="rear", T_base_radar=(-0.147, 0.0, float(np.pi))))


@dataclass(frozen=True)
class TrialSpec:
    """One trial to simulate."""

    environment: str
    trial: int
    n_frames: int
    seed: int
    n_people: int = 2
    split: str = "test"


class RadarLatency(StrictConfig):
    """How long before its frame a radar scan was measured (s): normal with ``mean_s`` and
    ``std_s``, at least 0, on the simulator's internal clock (5 ms steps).

    Default from the real TI bag in ``../shared/fixtures/real_radar`` (IWR6843AOP with a
    hardware trigger topic): from the radar's trigger to its point cloud's arrival, median
    26.8 ms, 5-95 % 25.5-30.7 ms, std 1.7 ms over 412 scans (``scripts/measure_radar_latency.py``)."""

    mean_s: float = Field(0.027, ge=0)
    std_s: float = Field(0.0017, ge=0)

    @classmethod
    def none(cls) -> "RadarLatency":
        return cls(mean_s=0.0, std_s=0.0)


@dataclass
class SimConfig:
    frame_rate_hz: float = 20.0
    internal_rate_hz: float = 200.0
    radars: tuple[RadarConfig, ...] = field(default_factory=default_radars)
    lidar: LidarConfig = field(default_factory=LidarConfig)
    odometry: OdometryConfig = field(default_factory=OdometryConfig)
    robot: RobotLimits = field(default_factory=RobotLimits)
    keep_paths: tuple[str, ...] = ("front",)
    radar_latency: RadarLatency = field(default_factory=RadarLatency)
    layout_changes: LayoutChanges = field(default_factory=LayoutChanges)
    #: the robot's route: ``random`` (legs to random goals: the localization trials) or ``coverage``
    #: (through viewpoints within ``coverage_m`` of every roadmap node and back to the start: a mapping
    #: run that enters every room and aisle; :func:`ragnnarok.sim.motion.coverage_route`)
    route: str = "random"
    coverage_m: float = 3.0

    def __post_init__(self) -> None:
        if self.route not in ("random", "coverage"):
            raise ValueError(f"SimConfig.route: {self.route!r} is not 'random' or 'coverage'")

    @classmethod
    def ideal(cls) -> "SimConfig":
        """The simulator before the realism knobs of the localization protocol (no radar latency, no
        wheel over-read, turn slip or gyro scale error, furniture only jittered): for ablations."""
        return cls(odometry=OdometryConfig.ideal(), radar_latency=RadarLatency.none(), layout_changes=LayoutChanges.none())

    def to_dict(self) -> dict:
        d = asdict(self)
        d["radar_latency"] = self.radar_latency.model_dump()
        d["layout_changes"] = self.layout_changes.model_dump()
        return d


@functools.lru_cache(maxsize=1)
def generator_version() -> str:
    """The simulator's identity: a digest of its code (and the libraries it uses) and of the built-in
    floor plans, so data simulated by other code is never taken for current (no number to bump)."""
    from importlib import resources

    from ragnnarok.codehash import code_digest

    h = hashlib.sha256(code_digest(simulate_trial, "ragnnarok.sim.builtin").encode())
    for f in sorted(resources.files("ragnnarok.sim").joinpath("environments").iterdir(), key=lambda p: p.name):
        if f.name.endswith(".yaml"):
            h.update(f.name.encode() + f.read_bytes())
    return f"ragnnarok-sim/{h.hexdigest()[:16]}"


def trial_seed(base_seed: int, environment: str, trial: int) -> int:
    """A stable per-trial seed from the preset's base seed (independent of trial order)."""
    h = hashlib.sha256(f"{base_seed}:{environment}:{trial}".encode()).digest()
    return int.from_bytes(h[:4], "little")


def trial_rngs(seed: int) -> tuple[np.random.Generator, ...]:
    """Independent generators ``(motion, sensor, radar, layout)`` of a trial seed."""
    rng = np.random.default_rng(seed)
    return tuple(np.random.default_rng(s) for s in rng.integers(0, 2**63, 4))


def realise_layout(env: Environment, seed: int, cfg: "SimConfig | None" = None):
    """The floor plan of the trial with ``seed`` (movable objects placed as simulated)."""
    return env.realise(trial_rngs(seed)[3], (cfg or SimConfig()).layout_changes)


def trial_route(roadmap, rng_motion: np.random.Generator, cfg: SimConfig, length_m: float
                ) -> tuple[np.ndarray, float]:
    """The trial's route (world m, at least ``length_m`` long: it never runs out) and the length of
    its planned part (the coverage tour; for a random route, the whole route)."""
    if cfg.route == "random":
        route = random_route(roadmap, rng_motion, length_m=length_m)
        return route, float(np.linalg.norm(np.diff(route, axis=0), axis=1).sum())
    tour, tour_m = coverage_route(roadmap, rng_motion, cfg.coverage_m)
    if tour_m >= length_m:
        return tour, tour_m
    start = int(np.argmin(np.linalg.norm(roadmap.nodes - tour[-1], axis=1)))
    rest = random_route(roadmap, rng_motion, length_m=length_m - tour_m, start=start)
    return np.vstack([tour, rest[1:]]), tour_m


def trial_roadmap(env: Environment, spec: TrialSpec, cfg: SimConfig):
    """The roadmap the robot of ``spec``'s trial drives on (its realised furniture layout)."""
    return build_roadmap(env.realise(trial_rngs(spec.seed)[3], cfg.layout_changes))


def planned_route_m(env: Environment, spec: TrialSpec, cfg: SimConfig) -> float:
    """The length of the route :func:`simulate_trial` plans for ``spec`` (m): for a coverage route,
    its tour, so a caller can give the trial the frames to drive it."""
    return trial_route(trial_roadmap(env, spec, cfg), trial_rngs(spec.seed)[0], cfg, length_m=0.0)[1]


def simulate_trial(env: Environment, spec: TrialSpec, cfg: SimConfig | None = None,
                   timing: dict[str, float] | None = None) -> Sequence:
    """Simulate one trial; deterministic for a given ``(env, spec, cfg)``."""
    cfg = cfg or SimConfig()
    rng_motion, rng_sensor, rng_radar, rng_layout = trial_rngs(spec.seed)
    timing = timing if timing is not None else {}
    tic = time.perf_counter()
    layout = env.realise(rng_layout, cfg.layout_changes)
    roadmap = build_roadmap(layout)
    step = int(round(cfg.internal_rate_hz / cfg.frame_rate_hz))
    dt = 1.0 / cfg.internal_rate_hz
    n_steps = spec.n_frames * step
    duration = n_steps * dt
    route = trial_route(roadmap, rng_motion, cfg, length_m=cfg.robot.v_max * duration + 5.0)[0]
    robot = drive_route(route, n_steps, dt, rng_motion, cfg.robot)
    people = walk_people(roadmap, spec.n_people, robot, dt, rng_motion)
    odo = measure_odometry(cfg.odometry, robot.t, robot.v, robot.omega, robot.accel, robot.pose[0], rng_sensor)
    timing["motion"] = timing.get("motion", 0.0) + time.perf_counter() - tic

    lidar = Lidar(cfg.lidar, layout)
    scat = build_static_scatterers(layout, rng_layout)
    models = [RadarModel(rc, layout, scat) for rc in cfg.radars]
    frame_steps = np.arange(1, spec.n_frames + 1) * step - 1  # frame i at the end of its interval
    # each radar's scan of frame i was measured `latency` before the frame (its own trigger time)
    lat = cfg.radar_latency
    lag = {rc.name: np.clip(np.round(np.maximum(rng_sensor.normal(lat.mean_s, lat.std_s, spec.n_frames), 0.0)
                                     * cfg.internal_rate_hz), 0, None).astype(np.int64) for rc in cfg.radars}
    lidar_rows, people_rows = [], []
    radar_rows: dict[str, dict[str, list]] = {rc.name: {"det": [], "lab": [], "bnc": [], "paths": [], "t": []}
                                              for rc in cfg.radars}
    t_lidar = t_radar = 0.0
    for i, k in enumerate(frame_steps):
        pose = robot.pose[k]
        ppos = people.pos[k]
        t0 = time.perf_counter()
        lidar_rows.append(lidar.scan(pose, ppos, rng_sensor))
        t1 = time.perf_counter()
        for m in models:
            kc = max(int(k - lag[m.cfg.name][i]), 0)
            out = m.simulate(robot.pose[kc], robot.v[kc], robot.omega[kc], people.pos[kc], people.vel[kc],
                             people.phase[kc], rng_radar)
            rr = radar_rows[m.cfg.name]
            rr["det"].append(out.detections)
            rr["lab"].append(out.labels)
            rr["bnc"].append(out.bounces)
            rr["paths"].append(out.paths)
            rr["t"].append(robot.t[kc])
        t_radar += time.perf_counter() - t1
        t_lidar += t1 - t0
        ids = np.arange(len(ppos), dtype=float)
        people_rows.append(np.column_stack([ids, ppos, people.vel[k]]) if len(ppos) else np.zeros((0, 5)))
    timing["lidar"] = timing.get("lidar", 0.0) + t_lidar
    timing["radar"] = timing.get("radar", 0.0) + t_radar
    # frame timestamps and per-frame odometry / IMU
    t_frames = robot.t[frame_steps].copy()
    v_frame = odo.v.reshape(spec.n_frames, step).mean(1)
    w_frame = odo.omega.reshape(spec.n_frames, step).mean(1)
    imu = odo.imu.copy()
    # IMU sample k is taken at robot.t[k]: frame i owns the samples in (t_{i-1}, t_i]
    imu_rows = [imu[i * step:(i + 1) * step] for i in range(spec.n_frames)]
    radars = {}
    for rc in cfg.radars:
        rr = radar_rows[rc.name]
        radars[rc.name] = RadarStream(
            name=rc.name, T_base_radar=np.asarray(rc.T_base_radar, float),
            detections=Ragged.from_list(rr["det"], 5, np.float32),
            labels=np.concatenate(rr["lab"]).astype(np.int8),
            bounces=np.concatenate(rr["bnc"]).astype(np.int8),
            paths=Ragged.from_list(rr["paths"], 8, np.float32) if rc.name in cfg.keep_paths else None,
            z_m=rc.z_m, t_capture=np.asarray(rr["t"], float))
    meta = SequenceMeta(
        name=f"{env.name}_t{spec.trial:02d}", environment=env.name, trial=spec.trial, seed=spec.seed,
        source="simulator", generator_version=generator_version(),
        sensor_config={"radars": [rc.to_dict() for rc in cfg.radars], "lidar": asdict(cfg.lidar),
                       "odometry": asdict(cfg.odometry), "frame_rate_hz": cfg.frame_rate_hz,
                       "internal_rate_hz": cfg.internal_rate_hz, "radar_latency": cfg.radar_latency.model_dump(),
                       "layout_changes": cfg.layout_changes.model_dump()},
        extra={"split": spec.split, "n_people": spec.n_people, "odometry_errors": odo.errors})
    return Sequence(meta=meta, t=t_frames, odom=np.column_stack([v_frame, w_frame]),
                    imu=Ragged.from_list(imu_rows, 7, np.float64), lidar=Ragged.from_list(lidar_rows, 2, np.float32),
                    radars=radars, pose_gt=robot.pose[frame_steps].copy(),
                    people=Ragged.from_list(people_rows, 5, np.float32), odom_pose=odo.odom_pose[frame_steps].copy())
