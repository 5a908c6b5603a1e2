"""The trial simulator: environment + motion + sensors -> :class:`Sequence`.

The simulator runs on an internal clock of ``internal_rate_hz`` (200 Hz, also the IMU
rate) and emits a frame every ``internal_rate_hz / frame_rate_hz`` steps. Outputs
that a robot would see (radar, lidar, wheel odometry, IMU) are computed from the
true state through sensor models only; ground truth is stored beside them.
"""

from __future__ import annotations

import hashlib
import time
from dataclasses import asdict, dataclass, field

import numpy as np

from ragnnarok.data.sequence import GENERATOR_VERSION, Ragged, RadarStream, Sequence, SequenceMeta
from ragnnarok.sim.environment import Environment
from ragnnarok.sim.motion import RobotLimits, build_roadmap, drive_route, random_route, walk_people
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


@dataclass
class SimConfig:
    frame_rate_hz: float = 20.0
    internal_rate_hz: float = 200.0
    radars: tuple[RadarConfig, ...] = field(default_factory=default_radars)
    lidar: LidarConfig = field(default_factory=LidarConfig)
    odometry: OdometryConfig = field(default_factory=OdometryConfig)
    robot: RobotLimits = field(default_factory=RobotLimits)
    keep_paths: tuple[str, ...] = ("front",)

    def to_dict(self) -> dict:
        return asdict(self)


def trial_seed(base_seed: int, environment: str, trial: int) -> int:
    """A stable per-trial seed from the preset's base seed (independent of trial order)."""
    h = hashlib.sha256(f"{base_seed}:{environment}:{trial}".encode()).digest()
    return int.from_bytes(h[:4], "little")


def trial_rngs(seed: int) -> tuple[np.random.Generator, ...]:
    """Independent generators ``(motion, sensor, radar, layout)`` of a trial seed."""
    rng = np.random.default_rng(seed)
    return tuple(np.random.default_rng(s) for s in rng.integers(0, 2**63, 4))


def realise_layout(env: Environment, seed: int):
    """The floor plan of the trial with ``seed`` (movable objects placed as simulated)."""
    return env.realise(trial_rngs(seed)[3])


def simulate_trial(env: Environment, spec: TrialSpec, cfg: SimConfig | None = None,
                   timing: dict[str, float] | None = None) -> Sequence:
    """Simulate one trial; deterministic for a given ``(env, spec, cfg)``."""
    cfg = cfg or SimConfig()
    rng_motion, rng_sensor, rng_radar, rng_layout = trial_rngs(spec.seed)
    timing = timing if timing is not None else {}
    tic = time.perf_counter()
    layout = env.realise(rng_layout)
    roadmap = build_roadmap(layout)
    step = int(round(cfg.internal_rate_hz / cfg.frame_rate_hz))
    dt = 1.0 / cfg.internal_rate_hz
    n_steps = spec.n_frames * step
    duration = n_steps * dt
    route = random_route(roadmap, rng_motion, length_m=cfg.robot.v_max * duration + 5.0)  # never runs out
    robot = drive_route(route, n_steps, dt, rng_motion, cfg.robot)
    people = walk_people(roadmap, spec.n_people, robot, dt, rng_motion)
    odo = measure_odometry(cfg.odometry, robot.t, robot.v, robot.omega, robot.accel, robot.pose[0], rng_sensor)
    timing["motion"] = timing.get("motion", 0.0) + time.perf_counter() - tic

    lidar = Lidar(cfg.lidar, layout)
    scat = build_static_scatterers(layout, rng_layout)
    models = [RadarModel(rc, layout, scat) for rc in cfg.radars]
    frame_steps = np.arange(1, spec.n_frames + 1) * step - 1  # frame i at the end of its interval
    lidar_rows, people_rows = [], []
    radar_rows: dict[str, dict[str, list]] = {rc.name: {"det": [], "lab": [], "bnc": [], "paths": []} for rc in cfg.radars}
    t_lidar = t_radar = 0.0
    for k in frame_steps:
        pose = robot.pose[k]
        ppos, pvel, pph = people.pos[k], people.vel[k], people.phase[k]
        t0 = time.perf_counter()
        lidar_rows.append(lidar.scan(pose, ppos, rng_sensor))
        t1 = time.perf_counter()
        for m in models:
            out = m.simulate(pose, robot.v[k], robot.omega[k], ppos, pvel, pph, rng_radar)
            rr = radar_rows[m.cfg.name]
            rr["det"].append(out.detections)
            rr["lab"].append(out.labels)
            rr["bnc"].append(out.bounces)
            rr["paths"].append(out.paths)
        t_radar += time.perf_counter() - t1
        t_lidar += t1 - t0
        ids = np.arange(len(ppos), dtype=float)
        people_rows.append(np.column_stack([ids, ppos, pvel]) if len(ppos) else np.zeros((0, 5)))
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
            z_m=rc.z_m)
    meta = SequenceMeta(
        name=f"{env.name}_t{spec.trial:02d}", environment=env.name, trial=spec.trial, seed=spec.seed,
        source="simulator", generator_version=GENERATOR_VERSION,
        sensor_config={"radars": [rc.to_dict() for rc in cfg.radars], "lidar": asdict(cfg.lidar),
                       "odometry": asdict(cfg.odometry), "frame_rate_hz": cfg.frame_rate_hz,
                       "internal_rate_hz": cfg.internal_rate_hz},
        extra={"split": spec.split, "n_people": spec.n_people})
    return Sequence(meta=meta, t=t_frames, odom=np.column_stack([v_frame, w_frame]),
                    imu=Ragged.from_list(imu_rows, 7, np.float64), lidar=Ragged.from_list(lidar_rows, 2, np.float32),
                    radars=radars, pose_gt=robot.pose[frame_steps].copy(),
                    people=Ragged.from_list(people_rows, 5, np.float32), odom_pose=odo.odom_pose[frame_steps].copy())
