"""ROS 1 / ROS 2 bag reader (through the ``rosbags`` package): radar point clouds, IMU, and, with a
topic mapping (:class:`BagTopics`), several radars with extrinsics, wheel odometry, a 2D lidar and
a ground-truth pose topic.

One frame per radar ``PointCloud2`` message (fields ``x, y, z`` and optionally
``intensity`` and ``velocity``): detections ``[x, y, z, v_radial, snr]`` in the
radar frame, ``snr`` taken from ``intensity``. IMU messages between two radar
messages (``(t_prev, t]``) are that frame's samples ``[t, wx, wy, wz, ax, ay, az]``.
Times: ``time_source='header'`` uses header stamps, ``'bag'`` the recording time,
and ``'auto'`` (default) the header stamps unless some are zero (unset by the
driver, as in the TI fixture bag), then the recording time. Without a mapping, the bag's one
radar topic (or the calibration's) and its IMU are read; streams a bag lacks stay ``None``.

With :class:`BagTopics` (message types as in ``rosbags``' typestore): ``radars`` (``PointCloud2``
each, with its planar extrinsic; the first one's scans define the frames, each other radar
contributes its latest scan at or before the frame, with its own capture time),
``odometry`` (``nav_msgs/Odometry``: the pose interpolated at frame times as ``odom_pose``, the
twist's forward speed and yaw rate as wheel odometry), ``lidar`` (``sensor_msgs/LaserScan``, the
latest scan at or before each frame, into the base frame by ``lidar_T_base_lidar``) and
``ground_truth`` (``geometry_msgs/PoseStamped`` or ``nav_msgs/Odometry``, interpolated at frame
times; frames outside its time span are dropped and counted in ``meta.extra``).

Extrinsics: a calibration YAML in the ``rio`` style (``l_b_r_{x,y,z}`` translation,
``q_b_r_{x,y,z,w}`` radar-to-body rotation ``R_b_r``) places the radar. That rotation is defined
in the radar frame of the calibration's authors, which need not be the axes the driver publishes:
``point_axes`` says how a message's ``(x, y, z)`` map into it (:data:`POINT_AXES`).
``'ti_mmwave_rospkg'`` is REVE's reading of TI's ROS driver, ``x = -y_msg, y = x_msg, z = z_msg``
(the driver's boresight, ``x_msg``, is the calibration frame's ``y``); ``'as_is'`` takes the message
axes as the calibration's; ``'auto'`` (default) picks ``'ti_mmwave_rospkg'`` for a topic under
``/ti_mmwave`` and ``'as_is'`` otherwise. With a calibration, each detection is rotated by the full
3D extrinsic into the radar's **levelled frame**: centred on the radar, ``z`` along the body's ``z``,
``x`` along the driver's boresight projected onto the body x-y plane. ``T_base_radar`` is
``(t_x, t_y, yaw of that boresight)`` and ``z_m`` is ``t_z``, so ``RadarFrame.points_base`` puts
the points where the full 3D extrinsic does (a radar mounted upside down or pitched stays
unmirrored). The raw 3D extrinsic is kept in ``meta.sensor_config``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ragnnarok.config import Float3, StrictConfig, tuple_of
from ragnnarok.data.errors import DataError
from ragnnarok.data.sequence import Ragged, RadarStream, Sequence, SequenceMeta


class RadarTopic(StrictConfig):
    """One radar's topic, its name in the sequence and its planar mounting ``(x, y, yaw)`` in the base frame."""

    topic: str
    name: str = "radar"
    T_base_radar: Float3 = (0.0, 0.0, 0.0)
    z_m: float = 0.0


class BagTopics(StrictConfig):
    """Which topics of a bag are which stream (see the module docstring)."""

    radars: tuple_of(RadarTopic) = ()
    imu: str | None = None
    odometry: str | None = None
    lidar: str | None = None
    lidar_T_base_lidar: Float3 = (0.0, 0.0, 0.0)
    ground_truth: str | None = None

_PF_DTYPES = {1: "i1", 2: "u1", 3: "i2", 4: "u2", 5: "i4", 6: "u4", 7: "f4", 8: "f8"}


def pointcloud2_to_array(msg: Any, fields: tuple[str, ...]) -> np.ndarray:
    """Decode named float fields of a ``sensor_msgs/PointCloud2`` into ``(N, len(fields))``.

    Missing fields become 0. Raises ``ValueError`` on inconsistent sizes.
    """
    n = int(msg.width) * int(msg.height)
    step = int(msg.point_step)
    data = np.frombuffer(bytes(msg.data), dtype=np.uint8)
    if len(data) < n * step:
        raise ValueError(f"PointCloud2 data has {len(data)} bytes, needs {n * step}")
    endian = ">" if msg.is_bigendian else "<"
    names, formats, offsets = [], [], []
    for f in msg.fields:
        if f.datatype not in _PF_DTYPES:
            raise ValueError(f"field {f.name} has unknown datatype {f.datatype}")
        names.append(f.name)
        formats.append(endian + _PF_DTYPES[f.datatype])
        offsets.append(f.offset)
    dt = np.dtype({"names": names, "formats": formats, "offsets": offsets, "itemsize": step})
    rec = np.frombuffer(data[: n * step].tobytes(), dtype=dt, count=n)
    out = np.zeros((n, len(fields)))
    for j, name in enumerate(fields):
        if name in names:
            out[:, j] = rec[name].astype(float)
    return out


def _stamp(msg: Any) -> float:
    return float(msg.header.stamp.sec) + 1e-9 * float(msg.header.stamp.nanosec)


#: How a driver's point axes map into a calibration's radar frame: ``p_calib = M @ p_msg``.
POINT_AXES: dict[str, np.ndarray] = {
    "as_is": np.eye(3),
    "ti_mmwave_rospkg": np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]),
}


def resolve_point_axes(point_axes: str, topic: str | None) -> str:
    """``'auto'``: ``'ti_mmwave_rospkg'`` for a topic under ``/ti_mmwave`` (TI's ROS driver), else
    ``'as_is'``; any other value is checked against :data:`POINT_AXES`."""
    if point_axes == "auto":
        return "ti_mmwave_rospkg" if topic and topic.lstrip("/").startswith("ti_mmwave") else "as_is"
    if point_axes not in POINT_AXES:
        raise ValueError(f"point_axes must be 'auto' or one of {sorted(POINT_AXES)}, not {point_axes!r}")
    return point_axes


def levelled_rotation(R_b_msg: np.ndarray) -> tuple[np.ndarray, float]:
    """``(R_lvl_msg, yaw)``: the rotation from a radar's message axes into its levelled frame (z
    along the body's z, x along the boresight ``R_b_msg[:, 0]`` projected onto the body x-y plane),
    and that boresight's yaw in the base frame (rad). ``R_b_msg = Rz(yaw) @ R_lvl_msg``."""
    bore = R_b_msg[:, 0]
    yaw = float(np.arctan2(bore[1], bore[0]))
    c, s = np.cos(yaw), np.sin(yaw)
    Rz_inv = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
    return Rz_inv @ R_b_msg, yaw


def read_calibration(path: str | Path, point_axes: str = "auto", topic: str | None = None) -> dict[str, Any]:
    """Parse a rio-style calibration YAML into topics and the body-to-radar extrinsic.

    ``point_axes`` (see :data:`POINT_AXES`; ``'auto'`` decides by the calibration's radar topic):
    how the driver's point axes map into the calibration's radar frame (``topic``: the radar topic
    ``auto`` decides by, where it is not the calibration's). The result's ``R_b_msg``
    rotates a message's points into the body frame, ``R_lvl_msg`` into the radar's levelled frame,
    and ``T_base_radar`` is the levelled frame's planar pose ``(x, y, yaw)``."""
    path = Path(path)
    try:
        c = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise DataError(f"unreadable calibration ({exc})", source=path) from exc
    try:
        t = np.array([c["l_b_r_x"], c["l_b_r_y"], c["l_b_r_z"]], float)
        q = np.array([c["q_b_r_w"], c["q_b_r_x"], c["q_b_r_y"], c["q_b_r_z"]], float)
    except KeyError as exc:
        raise DataError(f"missing key {exc}", source=path) from exc
    w, x, y, z = q / np.linalg.norm(q)
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                  [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                  [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    axes = resolve_point_axes(point_axes, topic or c.get("topic_radar_scan"))
    R_b_msg = R @ POINT_AXES[axes]
    R_lvl_msg, yaw = levelled_rotation(R_b_msg)
    return {"topic_radar": c.get("topic_radar_scan"), "topic_imu": c.get("topic_imu"),
            "translation_b_r": t.tolist(), "R_b_r": R.tolist(), "point_axes": axes,
            "R_b_msg": R_b_msg.tolist(), "R_lvl_msg": R_lvl_msg.tolist(),
            "T_base_radar": [float(t[0]), float(t[1]), yaw],
            "z_m": float(t[2]), "rate_hz": c.get("radar_rate")}


def read(bag: str | Path, radar_topic: str | None = None, imu_topic: str | None = None,
         calibration: str | Path | None = None, radar_name: str = "radar",
         time_source: str = "auto", point_axes: str = "auto") -> Sequence:
    """Read radar scans (and IMU) from a ROS 1 ``.bag`` or ROS 2 bag folder. With a
    ``calibration``, detections are stored in the radar's levelled frame (module docstring);
    ``point_axes`` as :func:`read_calibration` (``'auto'``: by the radar topic's name)."""
    from rosbags.highlevel import AnyReader

    bag = Path(bag)
    if not bag.exists():
        raise DataError("bag not found", source=bag)
    calib = read_calibration(calibration, point_axes, radar_topic) if calibration is not None else None
    radar_topic = radar_topic or (calib or {}).get("topic_radar")
    imu_topic = imu_topic or (calib or {}).get("topic_imu")
    if time_source not in ("auto", "header", "bag"):
        raise ValueError(f"time_source must be 'auto', 'header' or 'bag', not {time_source!r}")
    scans: list[tuple[float, float, np.ndarray]] = []
    imu: list[tuple[float, float, list[float]]] = []
    try:
        with AnyReader([bag]) as reader:
            topics = {c.topic: c for c in reader.connections}
            if radar_topic is None:
                pcs = [c.topic for c in reader.connections if c.msgtype.endswith("PointCloud2")]
                if not pcs:
                    raise DataError("no PointCloud2 topic in bag", source=bag)
                radar_topic = pcs[0]
            if imu_topic is None:
                imus = [c.topic for c in reader.connections if c.msgtype.endswith("/Imu")]
                imu_topic = imus[0] if imus else None
            if radar_topic not in topics:
                raise DataError(f"topic {radar_topic!r} not in bag (has {sorted(topics)})", source=bag)
            conns = [c for c in reader.connections if c.topic in (radar_topic, imu_topic)]
            for conn, bag_ns, raw in reader.messages(connections=conns):
                msg = reader.deserialize(raw, conn.msgtype)
                if conn.topic == radar_topic:
                    try:
                        pts = pointcloud2_to_array(msg, ("x", "y", "z", "velocity", "intensity"))
                    except ValueError as exc:
                        raise DataError(f"bad PointCloud2 ({exc})", source=bag, field=radar_topic,
                                        frame=len(scans)) from exc
                    scans.append((_stamp(msg), 1e-9 * bag_ns, pts))
                else:
                    imu.append((_stamp(msg), 1e-9 * bag_ns,
                                [msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z,
                                 msg.linear_acceleration.x, msg.linear_acceleration.y,
                                 msg.linear_acceleration.z]))
    except DataError:
        raise
    except Exception as exc:  # rosbags raises several reader-specific errors
        raise DataError(f"unreadable bag ({type(exc).__name__}: {exc})", source=bag) from exc
    if not scans:
        raise DataError(f"no messages on {radar_topic}", source=bag)
    use_header = time_source == "header" or (
        time_source == "auto" and all(s[0] > 0 for s in scans) and all(m[0] > 0 for m in imu))
    k = 0 if use_header else 1
    scans.sort(key=lambda s: s[k])
    t = np.array([s[k] for s in scans])
    imu_arr = np.array(sorted([m[k], *m[2]] for m in imu), float).reshape(-1, 7)
    edges = np.searchsorted(imu_arr[:, 0], t, side="right")
    starts = np.concatenate([[0], edges[:-1]])
    imu_rows = [imu_arr[s:e] for s, e in zip(starts, edges)]
    T_base_radar = np.asarray(calib["T_base_radar"], float) if calib else np.zeros(3)
    rows = [s[2] for s in scans]
    if calib:  # into the levelled frame: the full 3D extrinsic's rotation (Doppler is a scalar)
        R_lvl = np.asarray(calib["R_lvl_msg"], float)
        rows = [np.column_stack([p[:, :3] @ R_lvl.T, p[:, 3:]]) for p in rows]
    radar = RadarStream(name=radar_name, T_base_radar=T_base_radar,
                        detections=Ragged.from_list(rows, 5, np.float32),
                        z_m=float(calib["z_m"]) if calib else 0.0)
    meta = SequenceMeta(name=bag.stem, source=f"rosbag:{bag}",
                        sensor_config={"radar_topic": radar_topic, "imu_topic": imu_topic,
                                       "calibration": calib},
                        extra={"imu_samples": int(len(imu_arr)), "time_source": "header" if use_header else "bag"})
    return Sequence(meta=meta, t=t, odom=None, imu=Ragged.from_list(imu_rows, 7, np.float64),
                    lidar=Ragged.from_list([np.zeros((0, 2))] * len(t), 2, np.float32), radars={radar_name: radar})


def _yaw(q: Any) -> float:
    return float(np.arctan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z)))


def _interp_pose(ts: np.ndarray, P: np.ndarray, t: np.ndarray) -> np.ndarray:
    from ragnnarok.geometry import wrap_angle

    yaw = np.unwrap(P[:, 2])
    return np.column_stack([np.interp(t, ts, P[:, 0]), np.interp(t, ts, P[:, 1]), wrap_angle(np.interp(t, ts, yaw))])


def read_mapped(bag: str | Path, topics: BagTopics, time_source: str = "auto") -> Sequence:
    """Read a bag with a topic mapping (:class:`BagTopics`): radars, IMU, odometry, lidar, ground truth."""
    from rosbags.highlevel import AnyReader

    from ragnnarok.geometry import transform_points

    bag = Path(bag)
    if not bag.exists():
        raise DataError("bag not found", source=bag)
    if not topics.radars:
        raise DataError("the topic mapping names no radar (topics.radars)", source=bag)
    wanted = {r.topic for r in topics.radars} | {x for x in (topics.imu, topics.odometry, topics.lidar,
                                                              topics.ground_truth) if x}
    got: dict[str, list] = {w: [] for w in wanted}
    try:
        with AnyReader([bag]) as reader:
            have = {c.topic: c.msgtype for c in reader.connections}
            missing = sorted(wanted - set(have))
            if missing:
                raise DataError(f"topics {missing} not in bag (has {sorted(have)})", source=bag)
            conns = [c for c in reader.connections if c.topic in wanted]
            for conn, bag_ns, raw in reader.messages(connections=conns):
                msg = reader.deserialize(raw, conn.msgtype)
                tb, th = 1e-9 * bag_ns, _stamp(msg)
                tp, kind = conn.topic, conn.msgtype
                try:
                    if kind.endswith("PointCloud2"):
                        got[tp].append((th, tb, pointcloud2_to_array(msg, ("x", "y", "z", "velocity", "intensity"))))
                    elif kind.endswith("/Imu"):
                        got[tp].append((th, tb, [msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z,
                                                 msg.linear_acceleration.x, msg.linear_acceleration.y,
                                                 msg.linear_acceleration.z]))
                    elif kind.endswith("Odometry"):
                        p = msg.pose.pose
                        got[tp].append((th, tb, [p.position.x, p.position.y, _yaw(p.orientation),
                                                 msg.twist.twist.linear.x, msg.twist.twist.angular.z]))
                    elif kind.endswith("PoseStamped"):
                        p = msg.pose
                        got[tp].append((th, tb, [p.position.x, p.position.y, _yaw(p.orientation)]))
                    elif kind.endswith("LaserScan"):
                        r = np.asarray(msg.ranges, float)
                        a = msg.angle_min + msg.angle_increment * np.arange(len(r))
                        ok = np.isfinite(r) & (r >= msg.range_min) & (r <= msg.range_max)
                        got[tp].append((th, tb, np.column_stack([r[ok] * np.cos(a[ok]), r[ok] * np.sin(a[ok])])))
                    else:
                        raise DataError(f"message type {kind} is not one this reader maps", source=bag, field=tp)
                except (ValueError, AttributeError) as exc:
                    if isinstance(exc, DataError):
                        raise
                    raise DataError(f"bad {kind} message ({exc})", source=bag, field=tp, frame=len(got[tp])) from exc
    except DataError:
        raise
    except Exception as exc:  # rosbags raises several reader-specific errors
        raise DataError(f"unreadable bag ({type(exc).__name__}: {exc})", source=bag) from exc
    first = topics.radars[0]
    if not got[first.topic]:
        raise DataError(f"no messages on {first.topic}", source=bag)
    stamps_ok = all(m[0] > 0 for tp in got for m in got[tp])
    use_header = time_source == "header" or (time_source == "auto" and stamps_ok)
    k = 0 if use_header else 1
    for tp in got:
        got[tp].sort(key=lambda m: m[k])
    t = np.array([m[k] for m in got[first.topic]])
    keep = np.ones(len(t), bool)
    gt = None
    if topics.ground_truth:
        g = got[topics.ground_truth]
        if not g:
            raise DataError(f"no messages on {topics.ground_truth}", source=bag)
        gts = np.array([m[k] for m in g])
        keep = (t >= gts[0]) & (t <= gts[-1])
        gt = _interp_pose(gts, np.array([m[2][:3] for m in g], float), t[keep])
    t = t[keep]
    if len(t) < 2:
        raise DataError("fewer than two radar frames inside the ground truth's time span", source=bag)
    radars: dict[str, RadarStream] = {}
    for j, rt in enumerate(topics.radars):
        msgs = got[rt.topic]
        ts = np.array([m[k] for m in msgs])
        if j == 0:
            rows = [m[2] for m, kp in zip(msgs, keep) if kp]
            tcap = t.copy()
        else:  # the latest scan at or before each frame (none before the first: an empty scan)
            idx = np.searchsorted(ts, t, side="right") - 1
            rows = [msgs[i][2] if i >= 0 else np.zeros((0, 5)) for i in idx]
            tcap = np.where(idx >= 0, ts[np.maximum(idx, 0)], t)
        radars[rt.name] = RadarStream(rt.name, np.asarray(rt.T_base_radar, float), Ragged.from_list(rows, 5, np.float32),
                                      z_m=rt.z_m, t_capture=tcap)
    imu_rows = [np.zeros((0, 7))] * len(t)
    if topics.imu:
        arr = np.array([[m[k], *m[2]] for m in got[topics.imu]], float).reshape(-1, 7)
        edges = np.searchsorted(arr[:, 0], t, side="right")
        starts = np.concatenate([[np.searchsorted(arr[:, 0], t[0] - (t[1] - t[0]), side="right")], edges[:-1]])
        imu_rows = [arr[a:b] for a, b in zip(starts, edges)]
    odom = odom_pose = None
    if topics.odometry:
        o = got[topics.odometry]
        ots = np.array([m[k] for m in o])
        O = np.array([m[2] for m in o], float)
        odom_pose = _interp_pose(ots, O[:, :3], t)
        odom = np.column_stack([np.interp(t, ots, O[:, 3]), np.interp(t, ots, O[:, 4])])
    lidar_rows = [np.zeros((0, 2))] * len(t)
    if topics.lidar:
        sc = got[topics.lidar]
        lts = np.array([m[k] for m in sc])
        idx = np.searchsorted(lts, t, side="right") - 1
        T = np.asarray(topics.lidar_T_base_lidar, float)
        lidar_rows = [transform_points(T, sc[i][2]) if i >= 0 else np.zeros((0, 2)) for i in idx]
    meta = SequenceMeta(name=bag.stem, source=f"rosbag:{bag}", sensor_config={"topics": topics.model_dump()},
                        extra={"time_source": "header" if use_header else "bag",
                               "frames_outside_ground_truth": int((~keep).sum())})
    return Sequence(meta=meta, t=t, odom=odom, imu=Ragged.from_list(imu_rows, 7, np.float64),
                    lidar=Ragged.from_list(lidar_rows, 2, np.float32), radars=radars, pose_gt=gt, odom_pose=odom_pose)
