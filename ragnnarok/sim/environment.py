"""Indoor floor plans: wall segments with materials, obstacles, movable furniture.

File format (YAML, all lengths in metres, world frame)::

    name: office
    description: free text
    walls:                        # polylines of wall segments
      - {material: concrete, points: [[0, 0], [12, 0], [12, 9]], closed: false}
    boxes:                        # rectangles (desks, pillars, cabinets)
      - {material: wood, center: [3, 2], size: [1.6, 0.8], yaw_deg: 0,
         movable: true, jitter_m: 0.4, jitter_deg: 20}
    points:                       # small strong point scatterers (chair legs, bins)
      - {material: metal, position: [4, 3], rcs_dbsm: -5, movable: true, jitter_m: 0.5}

``movable`` objects are displaced per trial (uniform within ``jitter_m`` and
``jitter_deg``) by :meth:`Environment.realise` with the trial's random generator; with
:class:`LayoutChanges`, some are moved much further (to another free spot 0.5 to 2 m away)
and some are absent, as furniture in a building changes between a mapping day and a test day.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from numpy.typing import NDArray

from pydantic import Field

from ragnnarok import stable_math as sm
from ragnnarok.config import NonNeg2, StrictConfig
from ragnnarok.data.errors import DataError


class LayoutChanges(StrictConfig):
    """How movable objects change from trial to trial (each trial draws its own layout).

    Each movable object is, independently: absent with probability ``absent_share``; else
    relocated with probability ``relocate_share`` by a distance uniform in ``relocate_m`` in a
    random direction (to a spot inside the floor plan that crosses no fixed wall; kept in place
    after 20 tries), and turned by up to ``relocate_deg``; else jittered within its own
    ``jitter_m`` / ``jitter_deg`` as before. ``none()`` keeps only the jitter.
    """

    absent_share: float = Field(0.15, ge=0, le=1)
    relocate_share: float = Field(0.3, ge=0, le=1)
    relocate_m: NonNeg2 = (0.5, 2.0)
    relocate_deg: float = Field(45.0, ge=0)

    @classmethod
    def none(cls) -> "LayoutChanges":
        return cls(absent_share=0.0, relocate_share=0.0)


def _segments_cross(a: NDArray[np.float64], b: NDArray[np.float64]) -> bool:
    """Whether any segment of ``a`` ``(N, 2, 2)`` properly crosses any of ``b`` ``(M, 2, 2)``."""
    if len(a) == 0 or len(b) == 0:
        return False
    p, r = a[:, None, 0], a[:, None, 1] - a[:, None, 0]
    q, s = b[None, :, 0], b[None, :, 1] - b[None, :, 0]

    def cross(u, v):
        return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]

    den = cross(r, s)
    ok = np.abs(den) > 1e-12
    t = np.where(ok, cross(q - p, s) / np.where(ok, den, 1), -1)
    u = np.where(ok, cross(q - p, r) / np.where(ok, den, 1), -1)
    return bool((ok & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1)).any())


class Material(enum.IntEnum):
    CONCRETE = 0
    PLASTERBOARD = 1
    GLASS = 2
    METAL = 3
    WOOD = 4


@dataclass(frozen=True)
class MaterialProps:
    """Radar and lidar properties of a material at 77 GHz.

    ``gamma``: normal-incidence amplitude reflection coefficient (reference.md s.4:
    concrete -8 dB, glass -7 dB, plasterboard -12 dB, metal 0 dB).
    ``spec_dbsm``: specular-lobe RCS of a wall sample point; ``diff_dbsm_per_m``:
    diffuse RCS per metre of wall; ``corner_dbsm``: RCS of an edge or corner.
    ``lidar_visible``: glass is transparent to the lidar.
    """

    gamma: float
    spec_dbsm: float
    diff_dbsm_per_m: float
    corner_dbsm: float
    lidar_visible: bool = True


MATERIALS: dict[Material, MaterialProps] = {
    Material.CONCRETE: MaterialProps(10 ** (-8 / 20), 9.0, -18.0, 1.0),
    Material.PLASTERBOARD: MaterialProps(10 ** (-12 / 20), 2.0, -20.0, -6.0),
    Material.GLASS: MaterialProps(10 ** (-7 / 20), 7.0, -24.0, -6.0, lidar_visible=False),
    Material.METAL: MaterialProps(1.0, 12.0, -14.0, 4.0),
    Material.WOOD: MaterialProps(10 ** (-14 / 20), 0.0, -19.0, -6.0),
}


#: the largest coordinate a plan may use (m): a floor plan, not a map of the world
MAX_COORD_M = 1e4
#: the largest map_server image :func:`from_map_server` takes (pixels), and the most wall segments
MAX_MAP_PIXELS = 16_000_000
MAX_WALL_SEGMENTS = 20_000


@dataclass
class Box:
    material: Material
    center: NDArray[np.float64]
    size: NDArray[np.float64]
    yaw: float = 0.0
    movable: bool = False
    jitter_m: float = 0.0
    jitter_rad: float = 0.0

    def corners(self) -> NDArray[np.float64]:
        hx, hy = 0.5 * self.size
        local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
        c, s = sm.cos(self.yaw), sm.sin(self.yaw)
        return local @ np.array([[c, s], [-s, c]]) + self.center


@dataclass
class PointObject:
    material: Material
    position: NDArray[np.float64]
    rcs_dbsm: float
    movable: bool = False
    jitter_m: float = 0.0


@dataclass
class Layout:
    """A realised floor plan: flat arrays ready for ray casting and scattering.

    ``seg``: ``(S, 2, 2)`` segment end points; ``seg_mat``: ``(S,)`` material;
    ``points``/``point_rcs_dbsm``: point scatterers.
    """

    seg: NDArray[np.float64]
    seg_mat: NDArray[np.int64]
    points: NDArray[np.float64]
    point_rcs_dbsm: NDArray[np.float64]
    point_mat: NDArray[np.int64]

    @property
    def n_segments(self) -> int:
        return len(self.seg)

    def bounds(self) -> tuple[float, float, float, float]:
        p = self.seg.reshape(-1, 2)
        return float(p[:, 0].min()), float(p[:, 1].min()), float(p[:, 0].max()), float(p[:, 1].max())


@dataclass
class Environment:
    name: str
    walls: list[tuple[Material, NDArray[np.float64]]]  # polylines, already split into segments
    boxes: list[Box] = field(default_factory=list)
    points: list[PointObject] = field(default_factory=list)
    description: str = ""

    # ------------------------------------------------------------------ realisation
    def realise(self, rng: np.random.Generator | None = None, changes: LayoutChanges | None = None) -> Layout:
        """Flatten into segments; with ``rng``, movable objects are displaced for this trial
        (jitter only, or with ``changes`` also relocated far or absent)."""
        segs: list[NDArray[np.float64]] = []
        mats: list[int] = []
        for mat, poly in self.walls:
            for a, b in zip(poly[:-1], poly[1:]):
                segs.append(np.array([a, b]))
                mats.append(int(mat))
        fixed = [np.array(s) for s in segs]
        for box in self.boxes:
            if not box.movable:
                c = box.corners()
                fixed += [np.array([c[k], c[(k + 1) % 4]]) for k in range(4)]
        fixed_arr = np.array(fixed, float).reshape(-1, 2, 2)
        lo, hi = fixed_arr.reshape(-1, 2).min(0), fixed_arr.reshape(-1, 2).max(0)

        def step() -> NDArray[np.float64]:
            a = rng.uniform(0, 2 * np.pi)
            return rng.uniform(*changes.relocate_m) * np.array([sm.cos(a), sm.sin(a)])

        def fate(jitter_m: float, jitter_rad: float) -> tuple[str, NDArray[np.float64], float]:
            """``(kind, offset, dyaw)``: 'absent', 'relocate' or 'jitter'."""
            if changes is not None and rng.random() < changes.absent_share:
                return "absent", np.zeros(2), 0.0
            if changes is not None and rng.random() < changes.relocate_share:
                return "relocate", step(), np.deg2rad(rng.uniform(-changes.relocate_deg, changes.relocate_deg))
            return "jitter", rng.uniform(-jitter_m, jitter_m, 2), rng.uniform(-jitter_rad, jitter_rad)

        def placeable(c: NDArray[np.float64]) -> bool:
            """Inside the floor plan's bounds and crossing no fixed wall (for a box's corners)."""
            if not ((c >= lo).all() and (c <= hi).all()):
                return False
            edges = np.array([[c[k], c[(k + 1) % len(c)]] for k in range(len(c))]) if len(c) > 1 else np.zeros((0, 2, 2))
            return not _segments_cross(edges, fixed_arr)

        for box in self.boxes:
            center, yaw = box.center.copy(), box.yaw
            if box.movable and rng is not None:
                kind, off, dyaw = fate(box.jitter_m, box.jitter_rad)
                if kind == "absent":
                    continue
                if kind == "jitter":
                    center, yaw = center + off, yaw + dyaw
                else:
                    for _ in range(20):
                        if placeable(Box(box.material, center + off, box.size, yaw + dyaw).corners()):
                            center, yaw = center + off, yaw + dyaw
                            break
                        off = step()
            c = Box(box.material, center, box.size, yaw).corners()
            for k in range(4):
                segs.append(np.array([c[k], c[(k + 1) % 4]]))
                mats.append(int(box.material))
        pts, rcs, pm = [], [], []
        for p in self.points:
            pos = p.position.copy()
            if p.movable and rng is not None:
                kind, off, _ = fate(p.jitter_m, 0.0)
                if kind == "absent":
                    continue
                if kind == "jitter":
                    pos = pos + off
                else:
                    for _ in range(20):
                        if placeable((pos + off)[None]):
                            pos = pos + off
                            break
                        off = step()
            pts.append(pos)
            rcs.append(p.rcs_dbsm)
            pm.append(int(p.material))
        return Layout(
            seg=np.array(segs, float).reshape(-1, 2, 2),
            seg_mat=np.array(mats, np.int64),
            points=np.array(pts, float).reshape(-1, 2),
            point_rcs_dbsm=np.array(rcs, float),
            point_mat=np.array(pm, np.int64),
        )

    # ------------------------------------------------------------------ YAML
    @classmethod
    def from_dict(cls, d: dict[str, Any], source: str = "<dict>") -> "Environment":
        def mat(v: Any, where: str) -> Material:
            try:
                return Material[str(v).upper()]
            except KeyError as exc:
                raise DataError(f"unknown material {v!r} at {where}; allowed: "
                                f"{[m.name.lower() for m in Material]}", source=source) from exc

        def vec(v: Any, where: str, positive: bool = False) -> NDArray[np.float64]:
            """A finite [x, y] within the plan's bound (m), > 0 each where ``positive``."""
            try:
                a = np.asarray(v, float)
            except (TypeError, ValueError) as exc:
                raise DataError(f"{where} must be [x, y] numbers, got {v!r}", source=source) from exc
            if a.shape != (2,) or not np.isfinite(a).all() or np.abs(a).max() > MAX_COORD_M:
                raise DataError(f"{where} must be two finite numbers within +/-{MAX_COORD_M:g} m, got {v!r}",
                                source=source)
            if positive and (a <= 0).any():
                raise DataError(f"{where} must be positive, got {v!r}", source=source)
            return a

        def num(v: Any, where: str, low: float = -MAX_COORD_M, high: float = MAX_COORD_M) -> float:
            try:
                x = float(v)
            except (TypeError, ValueError) as exc:
                raise DataError(f"{where} must be a number, got {v!r}", source=source) from exc
            if not (np.isfinite(x) and low <= x <= high):
                raise DataError(f"{where} must be a finite number in [{low:g}, {high:g}], got {v!r}", source=source)
            return x

        def need(item: dict[str, Any], key: str, where: str) -> Any:
            if not isinstance(item, dict) or key not in item:
                raise DataError(f"{where} needs the key {key!r}", source=source)
            return item[key]

        if "name" not in d:
            raise DataError("missing key 'name'", source=source)
        walls = []
        for i, w in enumerate(d.get("walls", [])):
            raw = need(w, "points", f"walls[{i}]")
            if not isinstance(raw, (list, tuple)) or len(raw) < 2:
                raise DataError(f"walls[{i}].points must be a list of at least two [x, y]", source=source)
            pts = np.array([vec(q, f"walls[{i}].points[{j}]") for j, q in enumerate(raw)])
            if w.get("closed", False):
                pts = np.vstack([pts, pts[:1]])
            walls.append((mat(w.get("material", "concrete"), f"walls[{i}]"), pts))
        boxes = [Box(mat(b.get("material", "wood"), f"boxes[{i}]"), vec(need(b, "center", f"boxes[{i}]"), f"boxes[{i}].center"),
                     vec(need(b, "size", f"boxes[{i}]"), f"boxes[{i}].size", positive=True),
                     np.deg2rad(num(b.get("yaw_deg", 0.0), f"boxes[{i}].yaw_deg", -360, 360)),
                     bool(b.get("movable", False)), num(b.get("jitter_m", 0.0), f"boxes[{i}].jitter_m", 0),
                     np.deg2rad(num(b.get("jitter_deg", 0.0), f"boxes[{i}].jitter_deg", 0, 180)))
                 for i, b in enumerate(d.get("boxes", []))]
        points = [PointObject(mat(p.get("material", "metal"), f"points[{i}]"),
                              vec(need(p, "position", f"points[{i}]"), f"points[{i}].position"),
                              num(p.get("rcs_dbsm", -5.0), f"points[{i}].rcs_dbsm", -100, 100),
                              bool(p.get("movable", False)), num(p.get("jitter_m", 0.0), f"points[{i}].jitter_m", 0))
                  for i, p in enumerate(d.get("points", []))]
        from ragnnarok.config import check_name

        try:  # the name becomes the data folder's and the map's file name: nothing may escape them
            name = check_name(str(d["name"]), "name")
        except ValueError as exc:
            raise DataError(str(exc), source=source) from exc
        return cls(name=name, walls=walls, boxes=boxes, points=points, description=str(d.get("description", "")))

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "description": self.description,
            "walls": [{"material": m.name.lower(), "points": p.round(4).tolist()} for m, p in self.walls],
            "boxes": [{"material": b.material.name.lower(), "center": b.center.round(4).tolist(),
                       "size": b.size.round(4).tolist(), "yaw_deg": round(float(np.rad2deg(b.yaw)), 3),
                       "movable": b.movable, "jitter_m": b.jitter_m,
                       "jitter_deg": round(float(np.rad2deg(b.jitter_rad)), 3)} for b in self.boxes],
            "points": [{"material": p.material.name.lower(), "position": p.position.round(4).tolist(),
                        "rcs_dbsm": p.rcs_dbsm, "movable": p.movable, "jitter_m": p.jitter_m}
                       for p in self.points],
        }

    @classmethod
    def load(cls, path: str | Path) -> "Environment":
        path = Path(path)
        try:
            d = yaml.safe_load(path.read_text())
        except FileNotFoundError as exc:
            raise DataError("environment file not found", source=path) from exc
        except yaml.YAMLError as exc:
            raise DataError(f"invalid YAML ({exc})", source=path) from exc
        if not isinstance(d, dict):
            raise DataError("top level must be a mapping", source=path)
        try:
            return cls.from_dict(d, source=str(path))
        except (KeyError, TypeError, ValueError) as exc:
            if isinstance(exc, DataError):
                raise
            raise DataError(f"malformed environment ({type(exc).__name__}: {exc})", source=path) from exc

    def save(self, path: str | Path) -> None:
        from ragnnarok.data.atomic import atomic_write_text

        atomic_write_text(path, yaml.safe_dump(self.to_dict(), sort_keys=False, width=120))


# --------------------------------------------------------------------------- map_server import

def _runs(boundary: NDArray[np.bool_]) -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.int64]]:
    """Maximal runs of True along each row of ``boundary``: (row, start, end) with end exclusive."""
    d = np.diff(np.pad(boundary.astype(np.int8), ((0, 0), (1, 1))), axis=1)
    r0, s0 = np.nonzero(d == 1)
    _, e0 = np.nonzero(d == -1)  # row-major order: the k-th start and the k-th end share a row
    return r0, s0, e0


def from_map_server(yaml_path: str | Path, material: Material = Material.CONCRETE,
                    name: str | None = None, allow_outside: bool = False) -> Environment:
    """Build an environment from a ROS map_server map (YAML + PGM/PNG image).

    Occupied pixels (``occupancy > occupied_thresh`` with ROS's trinary convention,
    honouring ``negate``) become wall segments along the boundaries between occupied
    and free pixels; collinear unit edges are merged into long segments. The image must lie in
    the YAML's folder (symlinks resolved) unless ``allow_outside``; an image over
    :data:`MAX_MAP_PIXELS` or a map over :data:`MAX_WALL_SEGMENTS` merged segments is refused
    before any per-segment work, in one line.
    """
    from PIL import Image

    yaml_path = Path(yaml_path)
    try:
        info = yaml.safe_load(yaml_path.read_text())
    except FileNotFoundError as exc:
        raise DataError("map YAML not found", source=yaml_path) from exc
    except (yaml.YAMLError, UnicodeDecodeError) as exc:
        raise DataError(f"not a YAML file ({type(exc).__name__})", source=yaml_path) from exc
    if not isinstance(info, dict):
        raise DataError("empty map YAML: it needs the keys image, resolution, origin", source=yaml_path)
    for key in ("image", "resolution", "origin"):
        if key not in info:
            raise DataError(f"missing key '{key}'", source=yaml_path)
    try:
        res = float(info["resolution"])
        ox, oy = float(info["origin"][0]), float(info["origin"][1])
        thresh = float(info.get("occupied_thresh", 0.65))
    except (TypeError, ValueError, IndexError, KeyError) as exc:
        raise DataError(f"resolution, origin and occupied_thresh must be numbers ({exc})", source=yaml_path) from exc
    if not (np.isfinite(res) and res > 0):
        raise DataError(f"resolution must be a finite number > 0 (m per pixel), got {info['resolution']!r}",
                        source=yaml_path)
    if not (np.isfinite([ox, oy]).all() and max(abs(ox), abs(oy)) <= MAX_COORD_M):
        raise DataError(f"origin must be finite, within +/-{MAX_COORD_M:g} m, got {info['origin']!r}", source=yaml_path)
    if not 0 < thresh < 1:
        raise DataError(f"occupied_thresh must lie in (0, 1), got {info.get('occupied_thresh')!r}", source=yaml_path)
    folder = yaml_path.parent.resolve()
    img_path = (yaml_path.parent / str(info["image"])).resolve()
    if not allow_outside and not img_path.is_relative_to(folder):
        raise DataError(f"image {info['image']!r} resolves to {img_path}, outside the map's folder {folder} "
                        "(allow it with --allow-outside)", source=yaml_path)
    try:
        with Image.open(img_path) as im:
            if im.width * im.height > MAX_MAP_PIXELS:
                raise DataError(f"map image of {im.width} x {im.height} pixels is over the {MAX_MAP_PIXELS:,} "
                                "this importer takes; crop or downsample it", source=img_path)
            img = np.asarray(im.convert("L"), dtype=float)
    except (FileNotFoundError, OSError, Image.DecompressionBombError, ValueError) as exc:
        raise DataError(f"cannot read map image ({type(exc).__name__}: {exc})", source=img_path) from exc
    occ_p = (255.0 - img) / 255.0 if not info.get("negate", 0) else img / 255.0
    occ = occ_p > thresh
    occ = occ[::-1]  # row 0 = lowest y
    pad = np.pad(occ, 1)
    # horizontal boundaries between padded rows r-1 and r, one run per merged segment; vertical ones
    # between padded columns c-1 and c (the transposed runs)
    hr, hs, he = _runs(pad[1:, 1:-1] != pad[:-1, 1:-1])
    vc, vs, ve = _runs((pad[1:-1, 1:] != pad[1:-1, :-1]).T)
    n_segments = len(hr) + len(vc)
    if n_segments > MAX_WALL_SEGMENTS:
        raise DataError(f"map gives {n_segments:,} wall segments after merging collinear edges, over the "
                        f"{MAX_WALL_SEGMENTS:,} the simulator ray-casts in reasonable time; crop it, downsample "
                        "it or clean isolated pixels", source=img_path)
    h_segs = np.stack([np.column_stack([ox + hs * res, oy + hr * res]), np.column_stack([ox + he * res, oy + hr * res])], 1)
    v_segs = np.stack([np.column_stack([ox + vc * res, oy + vs * res]), np.column_stack([ox + vc * res, oy + ve * res])], 1)
    segs = list(np.concatenate([h_segs, v_segs]).astype(np.float64))
    if not segs:
        raise DataError("map has no occupied cells", source=img_path)
    from ragnnarok.config import check_name

    try:
        env_name = check_name(name or yaml_path.stem, "name")
    except ValueError as exc:
        raise DataError(str(exc), source=yaml_path) from exc
    return Environment(name=env_name, walls=[(material, s) for s in segs],
                       description=f"imported from map_server map {yaml_path.name}")
