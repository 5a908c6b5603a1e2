"""Draw one frame of a sequence: walls, lidar, radar detections by truth label, robot, people."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ragnnarok.data.sequence import DetectionLabel, Sequence
from ragnnarok.geometry import transform_points

LABEL_STYLE = {
    DetectionLabel.VALID_STATIC: ("tab:green", "valid static"),
    DetectionLabel.VALID_DYNAMIC: ("tab:blue", "valid dynamic"),
    DetectionLabel.MULTIPATH: ("tab:red", "multipath ghost"),
    DetectionLabel.CLUTTER: ("tab:orange", "clutter / noise"),
    DetectionLabel.UNKNOWN: ("tab:purple", "radar (no label)"),
}


def plot_frame(seq: Sequence, index: int, out: str | Path, layout_segments: np.ndarray | None = None,
               dpi: int = 120) -> Path:
    """Write frame ``index`` of ``seq`` as a PNG (world frame when ground truth exists, else base)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fr = seq.frame(index)
    T = fr.pose_gt if fr.pose_gt is not None else np.zeros(3)
    fig, ax = plt.subplots(figsize=(8, 7))
    if layout_segments is not None and fr.pose_gt is not None:
        for (a, b) in layout_segments:
            ax.plot([a[0], b[0]], [a[1], b[1]], color="0.3", lw=1.2)
    if len(fr.lidar_base):  # only the streams the source has
        lid_w = transform_points(T, fr.lidar_base)
        ax.scatter(lid_w[:, 0], lid_w[:, 1], s=2, c="0.6", label="lidar")
    pts_b = fr.radar_points_base()
    lab = fr.radar_labels()
    pts_w = transform_points(T, pts_b[:, :2]) if len(pts_b) else np.zeros((0, 2))
    for l, (color, name) in LABEL_STYLE.items():
        m = lab == l
        if m.any():
            ax.scatter(pts_w[m, 0], pts_w[m, 1], s=18, c=color, label=f"{name} ({int(m.sum())})", edgecolors="k",
                       linewidths=0.3)
    ax.arrow(T[0], T[1], 0.4 * np.cos(T[2]), 0.4 * np.sin(T[2]), width=0.05, color="k")
    ax.add_patch(plt.Circle((T[0], T[1]), 0.17, fill=False, color="k"))
    if fr.people is not None and fr.pose_gt is not None:
        for p in fr.people:
            ax.add_patch(plt.Circle((p[1], p[2]), 0.25, color="tab:cyan", alpha=0.5))
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, world)" if fr.pose_gt is not None else "x (m, base)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{seq.meta.name} frame {index}  t={fr.t:.2f} s")
    ax.legend(loc="upper right", fontsize=7)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    return out


#: Colours of the simulator's materials in plan figures.
MATERIAL_COLORS = {"concrete": "0.25", "plasterboard": "tab:olive", "glass": "tab:cyan", "metal": "tab:red",
                   "wood": "tab:brown"}


def plot_environment(env, out: str | Path | None = None, ax=None, title: str | None = None):
    """Draw a floor plan (a :class:`ragnnarok.sim.environment.Environment`): walls and furniture by
    material, point scatterers as dots, movable objects dashed; world frame, metres. Saves a PNG
    to ``out`` when given; returns the axes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    own = ax is None
    if own:
        x0, y0, x1, y1 = env.realise().bounds()
        w = 7.0
        fig, ax = plt.subplots(figsize=(w, max(2.5, w * (y1 - y0) / max(x1 - x0, 1e-6))))
    seen = set()
    for mat, poly in env.walls:
        name = mat.name.lower()
        ax.plot(poly[:, 0], poly[:, 1], color=MATERIAL_COLORS[name], lw=2.0,
                label=name if name not in seen else None)
        seen.add(name)
    for b in env.boxes:
        name = b.material.name.lower()
        c = np.vstack([b.corners(), b.corners()[:1]])
        ax.plot(c[:, 0], c[:, 1], color=MATERIAL_COLORS[name], lw=1.0, ls="--" if b.movable else "-",
                label=name if name not in seen else None)
        seen.add(name)
    if env.points:
        p = np.array([q.position for q in env.points])
        ax.scatter(p[:, 0], p[:, 1], s=6, c="tab:red", label="point scatterers")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title or env.name, fontsize=9)
    ax.legend(fontsize=6, loc="upper right", framealpha=0.8)
    if own and out is not None:
        fig.tight_layout()
        fig.savefig(out, dpi=110)
        plt.close(fig)
    return ax
