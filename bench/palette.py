"""Figure conventions shared by every report: one colour per front end and per back end, occupancy
maps drawn one way, figures saved reproducibly."""

from __future__ import annotations

from pathlib import Path
from typing import Any


#: The built-in front ends' colours (tab10 indices), the same in every report and docs figure.
FRONTEND_COLOURS = {"naive": 0, "ragnnarok_velocity": 1, "ragnnarok_grid": 2, "ragnnarok": 3, "radcloud": 4,
                    "radarhd": 5, "oracle": 6, "lidar": 7, "odometry": 8}


def colors(labels: list[str], cmap: str = "tab10") -> dict[str, Any]:
    """``label -> colour``. With ``tab10`` (front ends), a built-in front end's label always gets its
    own colour (:data:`FRONTEND_COLOURS`), so one front end looks the same in every figure of every
    report; any other label (a variant such as ``ragnnarok[authors_final]``, a plugin) gets the next
    colour of ``tab20``'s lighter half in the order given. Other colour maps: in the order given."""
    import matplotlib

    labels = list(dict.fromkeys(labels))
    cm = matplotlib.colormaps[cmap]
    if cmap != "tab10":
        return {lab: cm(i % 20) for i, lab in enumerate(labels)}
    light = matplotlib.colormaps["tab20"]
    # a variant: first its base's lighter shade, else the next lighter shade not yet taken
    spare = [2 * i + 1 for i in (*sorted(set(range(10)) - set(FRONTEND_COLOURS.values())), *range(10))]
    out, taken = {}, set()
    for lab in labels:
        if lab in FRONTEND_COLOURS:
            out[lab] = cm(FRONTEND_COLOURS[lab])
            continue
        base = FRONTEND_COLOURS.get(lab.split("[")[0])
        k = next((j for j in ([2 * base + 1] if base is not None else []) + spare if j not in taken), len(taken) % 20)
        taken.add(k)
        out[lab] = light(k)
    return out


def save_figure(fig, stem: Path, dpi: int = 120) -> None:
    """``stem.png`` for reading and ``stem.svg`` (vector) for papers; the same figure gives the same
    bytes on every run (no date in the SVG, its element ids salted by the file name), so a rerun of a
    report does not rewrite figures whose content did not change."""
    import matplotlib

    stem = Path(stem)
    fig.savefig(stem.with_suffix(".png"), dpi=dpi, bbox_inches="tight")
    with matplotlib.rc_context({"svg.hashsalt": stem.name}):
        fig.savefig(stem.with_suffix(".svg"), bbox_inches="tight", metadata={"Date": None})


def occupancy_from_arrays(a: dict[str, Any]):
    """The occupancy map a cell stored (``map_log_odds``, ``map_resolution``, ``map_origin``)."""
    from localizers.mapping.occupancy import OccupancyMap

    return OccupancyMap(a["map_log_odds"], float(a["map_resolution"]), a["map_origin"])


def draw_occupancy(ax, m, unknown: float) -> None:
    """``m`` (an ``OccupancyMap``) on ``ax`` in world metres: free white, occupied black, unknown
    cells at grey level ``unknown`` (0 black .. 1 white)."""
    import numpy as np

    h, w = m.shape
    x0, y0 = m.origin
    ax.imshow(np.where(m.known(), 1.0 - m.probability(), unknown), origin="lower", cmap="gray", vmin=0, vmax=1,
              extent=(x0, x0 + w * m.resolution, y0, y0 + h * m.resolution))


def map_panels_figure(ref, panels, path: Path) -> None:
    """The reference map, then one panel per ``(title, OccupancyMap)``, as a PNG and SVG: every
    panel on the reference map's extent and scale (world metres), so the maps compare by eye."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    n = len(panels) + 1
    cols = 3
    rows = int(np.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows))
    axes = np.atleast_1d(axes).ravel()
    h, w = ref.shape
    x0, y0 = ref.origin
    box = (x0, x0 + w * ref.resolution, y0, y0 + h * ref.resolution)
    for ax, (title, m) in zip(axes, [("lidar reference", ref)] + panels):
        draw_occupancy(ax, m, unknown=0.8)
        ax.set_xlim(box[0], box[1])
        ax.set_ylim(box[2], box[3])
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    for ax in axes[n:]:
        ax.axis("off")
    save_figure(fig, Path(path).with_suffix(""), dpi=110)
    plt.close(fig)
