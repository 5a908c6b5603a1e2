"""The radar ego-velocity and radar-inertial odometry of a radar + IMU recording that starts and ends
at rest, against its own IMU: ``<out>/ego_velocity.{md,csv}`` and ``loop_closure.csv``.

Rows: each ego-velocity estimator (REVE's 3D fit, :func:`ragnnarok.ego_velocity.frame_ego_velocity`;
the planar fit of a wheeled robot, :func:`ragnnarok.ego_velocity.frame_base_motion`) against the IMU
reference bounded by either kind of rest (:func:`ragnnarok.inertial.imu_velocity_reference`); and
the loop-closure error of radar-inertial odometry under both motion models."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from ragnnarok.data.atomic import atomic_write_text

#: The issue's targets on moving frames.
TARGETS = {"speed_error_mps_median": 0.2, "direction_error_deg_median": 5.0, "backwards_frames": 0.0}
LOOP_TARGET = (0.5, 5.0)  # m, deg


def estimates(seq) -> dict[str, np.ndarray]:
    """Per frame, each estimator's base velocity (m/s, body frame; the planar one along x only)."""
    from ragnnarok.ego_velocity import frame_base_motion, frame_ego_velocity

    v3 = np.array([frame_ego_velocity(seq.frame(k)).v_base for k in range(seq.n_frames)])
    planar = np.array([frame_base_motion(seq.frame(k)).params for k in range(seq.n_frames)])
    v2 = np.column_stack([planar[:, 0], np.zeros((len(planar), 2))])
    return {"reve_3d": v3, "planar": v2}


def check(seq) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The ego-velocity table and the loop-closure table of one sequence."""
    from localizers.core.radar_inertial import RIOSettings, radar_inertial_odometry
    from ragnnarok.inertial import imu_velocity_reference, velocity_errors

    est = estimates(seq)
    rows = []
    for rest in ("zero_doppler", "imu"):
        ref = imu_velocity_reference(seq, rest=rest)
        for name, v in est.items():
            e = velocity_errors(v, ref)
            rows.append({"estimator": name, "reference_rest": rest, "segment": f"{ref.segment[0]}-{ref.segment[1]}",
                         **e, "meets_targets": all(e[k] <= t for k, t in TARGETS.items())})
    loops = []
    variants = (("body_3d", RIOSettings(motion_model="body_3d")),
                ("body_3d, zero-rate updates at every zero-Doppler frame",
                 RIOSettings(motion_model="body_3d", zero_rate_updates="zero_doppler")),
                ("planar", RIOSettings(motion_model="planar")))
    for model, settings in variants:
        p, m = radar_inertial_odometry(seq, np.zeros(3), settings)
        d = float(np.hypot(*(p[-1, :2] - p[0, :2])))
        h = float(np.degrees(abs(np.angle(np.exp(1j * (p[-1, 2] - p[0, 2]))))))
        length = float(np.linalg.norm(np.diff(p[:, :2], axis=0), axis=1).sum())
        loops.append({"rio_motion_model": model, "end_to_start_m": d, "end_to_start_deg": h, "path_length_m": length,
                      "end_to_start_pct": 100 * d / length if length else float("nan"),
                      "meets_targets": d <= LOOP_TARGET[0] and h <= LOOP_TARGET[1],
                      **{k: v for k, v in m.items() if k in ("gyro_bias_radps", "zero_velocity_share")}})
    return pd.DataFrame(rows), pd.DataFrame(loops)


def write(seq, out: str | Path) -> Path:
    """:func:`check` of ``seq`` written under ``out``; returns ``out/ego_velocity.md``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    ev, loops = check(seq)
    atomic_write_text(out / "ego_velocity.csv", ev.to_csv(index=False))
    atomic_write_text(out / "loop_closure.csv", loops.to_csv(index=False))
    lines = [f"# Radar ego-velocity and radar-inertial odometry against the IMU: {seq.meta.name}", "",
             "Moving frames of the motion segment between the recording's two rests; the reference is the IMU "
             "integrated over that segment (zero velocity at both ends, drift removed as a linear trend), the "
             "segment bounded by the radar's zero-Doppler rests or by the IMU's own stationarity. Errors in the "
             "world's horizontal plane. Targets: median speed error <= 0.2 m/s, median direction error <= 5 deg, "
             "no frame pointing backwards (over the frames where the reference moves at 0.2 m/s or more).", "",
             "| estimator | rest | frames | vector error median / p90 (m/s) | speed error median / p90 (m/s) | "
             "direction error median (deg) | backwards | targets |", "|---|---|---:|---:|---:|---:|---:|---|"]
    for _, r in ev.iterrows():
        lines.append(f"| {r['estimator']} | {r['reference_rest']} | {int(r['frames'])} | "
                     f"{r['velocity_error_mps_median']:.3f} / {r['velocity_error_mps_p90']:.3f} | "
                     f"{r['speed_error_mps_median']:.3f} / {r['speed_error_mps_p90']:.3f} | "
                     f"{r['direction_error_deg_median']:.1f} | {int(r['backwards_frames'])} | "
                     f"{'met' if r['meets_targets'] else 'NOT met'} |")
    lines += ["", "Loop closure (the recording starts and ends at the same spot; target 0.5 m and 5 deg):", "",
              "| rio motion model | end-to-start (m) | heading (deg) | path (m) | % of path | targets |",
              "|---|---:|---:|---:|---:|---|"]
    for _, r in loops.iterrows():
        lines.append(f"| {r['rio_motion_model']} | {r['end_to_start_m']:.3f} | {r['end_to_start_deg']:.2f} | "
                     f"{r['path_length_m']:.1f} | {r['end_to_start_pct']:.2f} | "
                     f"{'met' if r['meets_targets'] else 'NOT met'} |")
    lines.append("")
    atomic_write_text(out / "ego_velocity.md", "\n".join(lines))
    return out / "ego_velocity.md"
