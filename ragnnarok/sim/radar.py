"""Detection-level mmWave radar model (IWR1843-like, 2D) with image-method multipath.

Physics (reference.md s.3-4), per radar and frame:

1. Scatterers in the world: wall sample points (bistatic specular lobe plus diffuse
   term, oriented by the wall normal), wall ends and corners, point objects, and
   people (torso and two legs with micro-Doppler).
2. One-way legs from the radar to each scatterer: direct (line of sight checked
   against every wall and person) and, for strong scatterers, via one wall by the
   image method (image ``M(P) = P - 2 (n.P - c) n``; the specular point must lie on the
   finite wall; both legs need line of sight). A leg's length rate is
   ``u . (J v_P - v_R)`` with ``J = I - 2 n n^T``.
3. Round trips pair an outgoing and a returning leg (total bounces <= 2): range
   ``(l_p + l_q) / 2``, radial velocity ``0.5 (rate_p + rate_q)`` (positive when
   receding, TI convention), departure/arrival angles from the two legs, amplitude
   ``sqrt(sigma) Gamma^k g(theta_p) g(theta_q) / (l_p l_q)`` and the carrier phase.
4. Paths are quantised to range and (wrapped) Doppler bins; per cell, the 8-element
   virtual-array snapshot (2 TX x 4 RX, TDM MIMO, phase
   ``pi (4 tx sin(aod) + rx sin(aoa))``) is summed with thermal noise, a CA-CFAR test
   along range masks weak cells beside strong ones, and a 64-point angle FFT gives the
   peak (and a second peak above ``0.5 x`` the first), so azimuths sit on the
   ``sin(theta) = k/32`` grid with coherent merging and sidelobes.
5. Near-range floor clutter and CFAR false alarms are added as labelled clutter.

Each detection's label is that of the path contributing most to its FFT peak.
Amplitudes are in units of the per-element noise amplitude after range-Doppler
processing, so ``20 log10 |A|`` is a per-element SNR (dB).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ragnnarok import stable_math as sm
from ragnnarok.data.sequence import DetectionLabel
from ragnnarok.geometry import wrap_angle
from ragnnarok.sim.environment import MATERIALS, Layout, Material
from ragnnarok.sim.raycast import circles_blocked, segment_distances, segments_blocked

def dot2(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """Row-wise dot product of 2-vectors (``(N, 2)`` or broadcast ``(2,)``), without a reduction call."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1]


def norm2(a: NDArray[np.float64]) -> NDArray[np.float64]:
    """Row-wise Euclidean norm of 2-vectors."""
    return np.hypot(a[..., 0], a[..., 1])


SOURCE_WALL, SOURCE_CORNER, SOURCE_OBJECT, SOURCE_PERSON, SOURCE_CLUTTER = 0, 1, 2, 3, 4


@dataclass(frozen=True)
class RadarConfig:
    """One radar: mounting, waveform-derived resolutions and detection settings.

    Defaults follow reference.md s.3: 7 cm range bins (6.95 cm), 8.56 m maximum
    range, 32 chirp loops (about 0.079 m/s Doppler bins, +/-1.26 m/s unambiguous),
    8 virtual azimuth antennas at lambda/2, 64-point angle FFT, +/-60 deg FOV, CFAR
    about 15 dB, second peak kept above 0.5 x the first.
    """

    name: str = "front"
    T_base_radar: tuple[float, float, float] = (0.147, 0.0, 0.0)
    z_m: float = 0.11
    wavelength_m: float = 3.0e8 / 77e9
    range_res_m: float = 0.0695
    max_range_m: float = 8.56
    v_max_mps: float = 1.26
    n_doppler_bins: int = 32
    n_tx: int = 2
    n_rx: int = 4
    angle_fft: int = 64
    fov_deg: float = 60.0
    antenna_exponent: float = 1.0  # element amplitude pattern cos(theta)^k
    link_db: float = 74.0  # SNR (dB) of a 1 m^2 target at 1 m, per element
    cfar_db: float = 15.0
    cfar_guard: int = 2
    cfar_train: int = 8
    second_peak_ratio: float = 0.5
    amp_fluct_db: float = 2.0
    false_alarms_per_frame: float = 0.6
    floor_clutter_per_frame: float = 1.5
    floor_clutter_range_m: tuple[float, float] = (0.25, 1.4)
    multipath_margin_db: float = 6.0
    max_mirror_walls: int = 24
    max_multipath_sources: int = 110
    keep_path_margin_db: float = 15.0

    @property
    def doppler_res_mps(self) -> float:
        return 2.0 * self.v_max_mps / self.n_doppler_bins

    def to_dict(self) -> dict[str, object]:
        from dataclasses import asdict

        return asdict(self)


@dataclass
class StaticScatterers:
    """Per-trial static scatterers (world frame)."""

    pos: NDArray[np.float64]  # (K, 2)
    normal: NDArray[np.float64]  # (K, 2), zero for isotropic scatterers
    seg: NDArray[np.int64]  # (K,) wall segment the point lies on, -1 none
    spec_dbsm: NDArray[np.float64]
    diff_dbsm: NDArray[np.float64]  # diffuse (or isotropic) RCS
    kind: NDArray[np.int64]
    phase: NDArray[np.float64]


def build_static_scatterers(layout: Layout, rng: np.random.Generator, spacing_m: float = 0.2) -> StaticScatterers:
    pos, nrm, seg, spec, diff, kind = [], [], [], [], [], []
    for i, ((ax, ay), (bx, by)) in enumerate(layout.seg):
        mp = MATERIALS[Material(int(layout.seg_mat[i]))]
        L = np.hypot(bx - ax, by - ay)
        if L < 1e-6:
            continue
        n = max(1, int(round(L / spacing_m)))
        s = (np.arange(n) + 0.5) / n
        pts = np.column_stack([ax + s * (bx - ax), ay + s * (by - ay)])
        normal = np.array([-(by - ay), bx - ax]) / L
        pos.append(pts)
        nrm.append(np.repeat(normal[None], n, 0))
        seg.append(np.full(n, i))
        spec.append(np.full(n, mp.spec_dbsm))
        diff.append(np.full(n, mp.diff_dbsm_per_m + 10 * sm.log10(L / n)))
        kind.append(np.full(n, SOURCE_WALL))
    # corners: unique segment end points
    ends = layout.seg.reshape(-1, 2)
    end_mat = np.repeat(layout.seg_mat, 2)
    key = np.round(ends / 0.02).astype(np.int64)
    _, first = np.unique(key, axis=0, return_index=True)
    first = np.sort(first)
    pos.append(ends[first])
    nrm.append(np.zeros((len(first), 2)))
    seg.append(np.full(len(first), -1))
    spec.append(np.full(len(first), -99.0))
    diff.append(np.array([MATERIALS[Material(int(m))].corner_dbsm for m in end_mat[first]]))
    kind.append(np.full(len(first), SOURCE_CORNER))
    if len(layout.points):
        pos.append(layout.points)
        nrm.append(np.zeros((len(layout.points), 2)))
        seg.append(np.full(len(layout.points), -1))
        spec.append(np.full(len(layout.points), -99.0))
        diff.append(layout.point_rcs_dbsm)
        kind.append(np.full(len(layout.points), SOURCE_OBJECT))
    P = np.concatenate(pos)
    return StaticScatterers(P, np.concatenate(nrm), np.concatenate(seg).astype(np.int64), np.concatenate(spec),
                            np.concatenate(diff), np.concatenate(kind).astype(np.int64),
                            rng.uniform(0, 2 * np.pi, len(P)))


@dataclass
class RadarFrameOutput:
    detections: NDArray[np.float32]  # (N, 5) x, y, z, v, snr in radar frame
    labels: NDArray[np.int8]
    bounces: NDArray[np.int8]
    paths: NDArray[np.float32]  # (Q, 8) see ragnnarok.data.sequence.PATH_COLUMNS


def _bistatic_rcs_db(spec_db, diff_db, normal, a, b, lobe_rad: float = np.deg2rad(4.0)):
    """RCS (dBsm) of scatterers seen from unit directions ``a`` (incoming) and ``b`` (outgoing).

    Wall points: specular lobe around the bisector plus a Lambertian diffuse term, zero
    when the two directions lie on opposite sides of the wall. Isotropic points: ``diff_db``.
    """
    iso = ~np.any(normal != 0, axis=1)
    na = dot2(normal, a)
    nb = dot2(normal, b)
    same_side = na * nb > 0
    sgn = np.sign(na)
    ca, cb = np.abs(na), np.abs(nb)
    h = a + b
    hn = norm2(h)
    cos_beta = np.abs(dot2(normal, h)) / np.maximum(hn, 1e-9)
    beta = sm.arccos(np.clip(cos_beta, -1, 1))
    lin = sm.power(10.0, spec_db / 10) * sm.exp(-((beta / lobe_rad) ** 2)) + sm.power(10.0, diff_db / 10) * ca * cb
    wall_db = np.where(same_side & (sgn != 0), 10 * sm.log10(np.maximum(lin, 1e-30)), -300.0)
    return np.where(iso, diff_db, wall_db)


class RadarModel:
    """Simulates one radar's detections frame by frame (see module docstring)."""

    def __init__(self, cfg: RadarConfig, layout: Layout, scat: StaticScatterers) -> None:
        self.cfg = cfg
        self.layout = layout
        self.scat = scat
        seg = layout.seg
        e = seg[:, 1] - seg[:, 0]
        L = norm2(e)
        self.seg_len = L
        self.seg_n = np.column_stack([-e[:, 1], e[:, 0]]) / np.maximum(L, 1e-9)[:, None]
        self.seg_c = (self.seg_n * seg[:, 0]).sum(1)
        self.seg_gamma = np.array([MATERIALS[Material(int(m))].gamma for m in layout.seg_mat])
        m = np.arange(cfg.n_tx * cfg.n_rx)
        self.v_tx = (m // cfg.n_rx) * cfg.n_rx  # TX offset in half-wavelengths
        self.v_rx = m % cfg.n_rx
        self.mount = np.asarray(cfg.T_base_radar, float)

    # ------------------------------------------------------------------ helpers
    def _local(self, seg_idx: NDArray[np.int64]) -> NDArray[np.int64]:
        """Map global segment indices to indices into this frame's culled segment list (-1 stays -1)."""
        return np.where(seg_idx >= 0, self._remap[np.maximum(seg_idx, 0)], -1)

    def _gain(self, theta: NDArray[np.float64]) -> NDArray[np.float64]:
        c = sm.cos(theta)
        return np.where(c > 0, sm.power(np.maximum(c, 0), self.cfg.antenna_exponent), 0.0)

    def sensor_state(self, T_world_base: NDArray[np.float64], v: float, omega: float) -> tuple[NDArray, float, NDArray]:
        """Radar position (world), boresight yaw (world), and velocity (world, m/s).

        The sensor velocity includes the rotation term: ``v_s = v_base + omega x r_s``.
        """
        x, y, yaw = T_world_base
        c, s = sm.cos(yaw), sm.sin(yaw)
        mx, my, myaw = self.mount
        pos = np.array([x + c * mx - s * my, y + s * mx + c * my])
        vb = np.array([v - omega * my, omega * mx])  # base frame
        vel = np.array([c * vb[0] - s * vb[1], s * vb[0] + c * vb[1]])
        return pos, float(yaw + myaw), vel

    # ------------------------------------------------------------------ main
    def simulate(self, T_world_base: NDArray[np.float64], v: float, omega: float,
                 people_pos: NDArray[np.float64], people_vel: NDArray[np.float64], people_phase: NDArray[np.float64],
                 rng: np.random.Generator) -> RadarFrameOutput:
        cfg = self.cfg
        R, yaw_r, vR = self.sensor_state(T_world_base, v, omega)
        sc = self.scat
        seg = self.layout.seg
        # ---------------- scatterers of this frame: static within range + people
        d_static = norm2(sc.pos - R)
        cand = np.flatnonzero(d_static < cfg.max_range_m)
        rel = sc.pos[cand] - R
        ang = wrap_angle(sm.arctan2(rel[:, 1], rel[:, 0]) - yaw_r)
        cand = cand[np.abs(ang) < np.deg2rad(90)]
        P = sc.pos[cand]
        Vp = np.zeros_like(P)
        nrm = sc.normal[cand]
        pseg = sc.seg[cand]
        spec = sc.spec_dbsm[cand]
        diff = sc.diff_dbsm[cand]
        kind = sc.kind[cand]
        phase0 = sc.phase[cand]
        fluct = rng.normal(0.0, cfg.amp_fluct_db, len(cand))
        person_id = np.full(len(cand), -1)
        n_people = len(people_pos)
        circles = np.zeros((0, 3))
        if n_people:
            heading = sm.arctan2(people_vel[:, 1], people_vel[:, 0])
            speed = norm2(people_vel)
            perp = np.column_stack([-sm.sin(heading), sm.cos(heading)])
            fwd = np.column_stack([sm.cos(heading), sm.sin(heading)])
            torso = people_pos
            legs = [people_pos + 0.12 * perp + 0.15 * sm.sin(people_phase + k * np.pi)[:, None] * fwd
                    for k in (0, 1)]
            leg_v = [people_vel * (1.0 + 0.9 * sm.cos(people_phase + k * np.pi))[:, None] for k in (0, 1)]
            pp = np.concatenate([torso, legs[0], legs[1]])
            pv = np.concatenate([people_vel, leg_v[0], leg_v[1]])
            prcs = np.concatenate([np.full(n_people, -4.0), np.full(2 * n_people, -12.0)])
            # Swerling-1 fluctuation of people
            pfl = 10 * sm.log10(rng.exponential(1.0, len(pp)) + 1e-6)
            P = np.concatenate([P, pp])
            Vp = np.concatenate([Vp, pv])
            nrm = np.concatenate([nrm, np.zeros((len(pp), 2))])
            pseg = np.concatenate([pseg, np.full(len(pp), -1)])
            spec = np.concatenate([spec, np.full(len(pp), -99.0)])
            diff = np.concatenate([diff, prcs + pfl])
            kind = np.concatenate([kind, np.full(len(pp), SOURCE_PERSON)])
            phase0 = np.concatenate([phase0, rng.uniform(0, 2 * np.pi, len(pp))])
            fluct = np.concatenate([fluct, np.zeros(len(pp))])
            person_id = np.concatenate([person_id, np.tile(np.arange(n_people), 3)])
            circles = np.column_stack([people_pos, np.full(n_people, 0.22)])
            # people out of reach of every path (paths stay within 1.2 x max range of R) cannot block
            far = norm2(people_pos - R) > 1.2 * cfg.max_range_m + 0.3
            circles[far, 2] = 0.0
            del speed
        K = len(P)
        if K == 0:
            return self._detect(np.zeros((0, 9)), R, yaw_r, vR, rng)
        # ---------------- direct legs
        dvec = P - R
        l_d = norm2(dvec)
        u_d = dvec / np.maximum(l_d, 1e-9)[:, None]
        # only walls within reach of a path can block it (paths stay within 1.2 x max range of R)
        self._seg_dist = segment_distances(seg, R)
        near = np.flatnonzero(self._seg_dist <= 1.2 * cfg.max_range_m + 0.1)
        remap = np.full(len(seg), -1, np.int64)
        remap[near] = np.arange(len(near))
        self._near_seg, self._remap = seg[near], remap
        blocked = segments_blocked(np.repeat(R[None], K, 0), P, self._near_seg, exclude=self._local(pseg))
        if len(circles):
            # a person's own scatterers are not blocked by their own body circle
            blocked |= circles_blocked(np.repeat(R[None], K, 0), P, circles,
                                       exclude=np.where(person_id >= 0, person_id, -1))
        th_d = wrap_angle(sm.arctan2(u_d[:, 1], u_d[:, 0]) - yaw_r)
        g_d = self._gain(th_d)
        rate_d = dot2(u_d, (Vp - vR))
        a_d = -u_d  # direction from scatterer towards the radar
        # ---------------- reflected legs (image method, one wall) for strong scatterers
        rcs_max = np.maximum(spec, diff) + fluct
        pot = cfg.link_db + rcs_max - 40 * sm.log10(np.maximum(l_d, 0.1))
        best_gamma_db = 20 * sm.log10(self.seg_gamma.max())
        strong = np.flatnonzero(pot + best_gamma_db > cfg.cfar_db - cfg.multipath_margin_db)
        if len(strong) > cfg.max_multipath_sources:
            strong = strong[np.argsort(-pot[strong])[: cfg.max_multipath_sources]]
        legs = self._reflected_legs(R, vR, yaw_r, P, Vp, pseg, strong, circles, person_id)
        # ---------------- assemble round trips
        rows = []
        # direct-direct
        ok = ~blocked & (g_d > 0)
        idx = np.flatnonzero(ok)
        if len(idx):
            rcs = _bistatic_rcs_db(spec[idx], diff[idx], nrm[idx], a_d[idx], a_d[idx]) + fluct[idx]
            amp_db = cfg.link_db + rcs - 20 * sm.log10(l_d[idx] ** 2) + 20 * sm.log10(g_d[idx] ** 2)
            rows.append(self._rows(l_d[idx], l_d[idx], rate_d[idx], rate_d[idx], th_d[idx], th_d[idx], amp_db,
                                   phase0[idx], kind[idx], np.zeros(len(idx)), idx))
        if legs is not None:
            # every leg of a source: direct (if visible) + reflected ones
            src, l_r, rate_r, th_r, a_r, gam_r, g_r = legs
            vis = ok[src] if len(src) else np.zeros(0, bool)
            # mixed: direct out, reflected back (and the reverse)
            m = np.flatnonzero(vis)
            if len(m):
                s = src[m]
                for first_direct in (True, False):
                    a_in, a_out = (a_d[s], a_r[m]) if first_direct else (a_r[m], a_d[s])
                    rcs = _bistatic_rcs_db(spec[s], diff[s], nrm[s], a_in, a_out) + fluct[s]
                    amp_db = (cfg.link_db + rcs - 20 * sm.log10(l_d[s] * l_r[m]) + 20 * sm.log10(g_d[s] * g_r[m])
                              + 20 * sm.log10(gam_r[m]))
                    if first_direct:
                        rows.append(self._rows(l_d[s], l_r[m], rate_d[s], rate_r[m], th_d[s], th_r[m], amp_db,
                                               phase0[s], kind[s], np.ones(len(m)), s))
                    else:
                        rows.append(self._rows(l_r[m], l_d[s], rate_r[m], rate_d[s], th_r[m], th_d[s], amp_db,
                                               phase0[s], kind[s], np.ones(len(m)), s))
            # reflected-reflected (same wall: mirror ghost; different walls: cross ghosts)
            if len(src):
                i1, i2 = np.nonzero(src[:, None] == src[None, :])
                s = src[i1]
                rcs = _bistatic_rcs_db(spec[s], diff[s], nrm[s], a_r[i1], a_r[i2]) + fluct[s]
                amp_db = (cfg.link_db + rcs - 20 * sm.log10(l_r[i1] * l_r[i2]) + 20 * sm.log10(g_r[i1] * g_r[i2])
                          + 20 * sm.log10(gam_r[i1] * gam_r[i2]))
                rows.append(self._rows(l_r[i1], l_r[i2], rate_r[i1], rate_r[i2], th_r[i1], th_r[i2], amp_db,
                                       phase0[s], kind[s], np.full(len(i1), 2.0), s))
        paths = np.concatenate(rows) if rows else np.zeros((0, 9))
        # dynamic flag column for labelling
        if len(paths):
            src_idx = paths[:, 8].astype(int)
            dyn = norm2(Vp[src_idx]) > 0.05
            paths = np.column_stack([paths[:, :8], dyn.astype(float)])
        else:
            paths = np.zeros((0, 9))
        return self._detect(paths, R, yaw_r, vR, rng)

    def _rows(self, lp, lq, rp, rq, thp, thq, amp_db, phase0, kind, bounces, src):
        rng_m = 0.5 * (lp + lq)
        vr = 0.5 * (rp + rq)
        ph = phase0 - 2 * np.pi * (lp + lq) / self.cfg.wavelength_m
        amp = sm.power(10.0, amp_db / 20)
        return np.column_stack([rng_m, vr, thp, thq, amp * sm.cos(ph), amp * sm.sin(ph), kind, bounces, src])

    def _reflected_legs(self, R, vR, yaw_r, P, Vp, pseg, strong, circles, person_id):
        cfg = self.cfg
        if len(strong) == 0 or len(self.layout.seg) == 0:
            return None
        seg = self.layout.seg
        # candidate mirror walls: long enough and within range of the radar
        e = seg[:, 1] - seg[:, 0]
        dist = self._seg_dist
        walls = np.flatnonzero((self.seg_len > 0.3) & (dist < cfg.max_range_m))
        if len(walls) > cfg.max_mirror_walls:
            walls = walls[np.argsort(dist[walls])[: cfg.max_mirror_walls]]
        if len(walls) == 0:
            return None
        # same-side test as a small matrix product (sources x walls); the image method needs
        # scatterer and radar on the same side of the mirror line n.X = c
        nW, cW = self.seg_n[walls], self.seg_c[walls]
        sideP = P[strong] @ nW.T - cW[None, :]  # (M, W)
        sideR = nW @ R - cW  # (W,)
        ok = (sideP * sideR[None, :] > 0) & (pseg[strong][:, None] != walls[None, :])
        ia, ib = np.nonzero(ok)
        si, wi = strong[ia], walls[ib]
        n, sp, sr = nW[ib], sideP[ia, ib], sideR[ib]
        I = P[si] - 2 * sp[:, None] * n  # image of the scatterer
        dv = I - R
        l = norm2(dv)
        # specular point S = R + tau (I - R) on the wall line; same side => 0 < tau < 1
        tau = sr / (sp + sr)
        S = R + tau[:, None] * dv
        ew = e[wi]
        uw = dot2(S - seg[wi, 0], ew) / np.maximum(dot2(ew, ew), 1e-9)
        ok = (l < cfg.max_range_m * 1.2) & (uw >= 0) & (uw <= 1)
        k = np.flatnonzero(ok)
        if len(k) == 0:
            return None
        si, wi, S, I, dv, l = si[k], wi[k], S[k], I[k], dv[k], l[k]
        # both legs in one call: R -> S (ignoring the mirror) and S -> P (ignoring mirror and P's own wall)
        lw, lp = self._local(wi), self._local(pseg[si])
        both = segments_blocked(np.concatenate([np.repeat(R[None], len(k), 0), S]), np.concatenate([S, P[si]]),
                                self._near_seg, exclude=np.concatenate([lw, lw]),
                                exclude2=np.concatenate([np.full(len(k), -1), lp]))
        blk = both[: len(k)] | both[len(k):]
        if len(circles):
            pid = np.where(person_id[si] >= 0, person_id[si], -1)
            cb = circles_blocked(np.concatenate([np.repeat(R[None], len(k), 0), S]), np.concatenate([S, P[si]]),
                                 circles, exclude=np.concatenate([np.full(len(k), -1), pid]))
            blk |= cb[: len(k)] | cb[len(k):]
        k = np.flatnonzero(~blk)
        if len(k) == 0:
            return None
        si, wi, S, I, dv, l = si[k], wi[k], S[k], I[k], dv[k], l[k]
        u = dv / l[:, None]
        n = self.seg_n[wi]
        Jv = Vp[si] - 2 * dot2(Vp[si], n)[:, None] * n
        rate = dot2(u, (Jv - vR))
        th = wrap_angle(sm.arctan2(u[:, 1], u[:, 0]) - yaw_r)
        a_at_P = S - P[si]
        a_at_P = a_at_P / np.maximum(norm2(a_at_P), 1e-9)[:, None]
        g = self._gain(th)
        keep = g > 0
        return (si[keep], l[keep], rate[keep], th[keep], a_at_P[keep], self.seg_gamma[wi][keep], g[keep])

    # ------------------------------------------------------------------ detection
    def _detect(self, paths: NDArray[np.float64], R, yaw_r, vR, rng: np.random.Generator) -> RadarFrameOutput:
        cfg = self.cfg
        nv = cfg.n_tx * cfg.n_rx
        # floor clutter: static near-range patches (removed by the min-range filter downstream)
        n_fc = rng.poisson(cfg.floor_clutter_per_frame)
        if n_fc:
            r = rng.uniform(*cfg.floor_clutter_range_m, n_fc)
            th = rng.uniform(-np.deg2rad(cfg.fov_deg), np.deg2rad(cfg.fov_deg), n_fc)
            u = np.column_stack([sm.cos(th + yaw_r), sm.sin(th + yaw_r)])
            vr = -dot2(u, vR)
            amp = sm.power(10.0, (cfg.cfar_db + rng.exponential(6.0, n_fc) + 3.0) / 20)
            ph = rng.uniform(0, 2 * np.pi, n_fc)
            fc = np.column_stack([r, vr, th, th, amp * sm.cos(ph), amp * sm.sin(ph), np.full(n_fc, SOURCE_CLUTTER),
                                  np.zeros(n_fc), np.zeros(n_fc)])
            paths = np.concatenate([paths, fc]) if len(paths) else fc
        keep_amp = math.pow(10.0, (cfg.cfar_db - cfg.keep_path_margin_db) / 20)  # floats: the C library
        if len(paths):
            amp = np.hypot(paths[:, 4], paths[:, 5])
            paths = paths[(amp > keep_amp) & (paths[:, 0] < cfg.max_range_m) & (paths[:, 0] > 0.05)]
        dets: list[NDArray[np.float64]] = []
        labels: list[NDArray[np.int64]] = []
        bounces: list[NDArray[np.int64]] = []
        if len(paths):
            rbin = np.round(paths[:, 0] / cfg.range_res_m).astype(np.int64)
            vw = np.mod(paths[:, 1] + cfg.v_max_mps, 2 * cfg.v_max_mps) - cfg.v_max_mps
            dbin = np.mod(np.round(vw / cfg.doppler_res_mps).astype(np.int64) + cfg.n_doppler_bins // 2,
                          cfg.n_doppler_bins)
            cell = rbin * cfg.n_doppler_bins + dbin
            order = np.argsort(cell, kind="stable")
            paths, cell, rbin, dbin = paths[order], cell[order], rbin[order], dbin[order]
            ucell, start = np.unique(cell, return_index=True)
            A = paths[:, 4] + 1j * paths[:, 5]
            ph = np.pi * (self.v_tx[None, :] * sm.sin(paths[:, 2:3]) + self.v_rx[None, :] * sm.sin(paths[:, 3:4]))
            contrib = A[:, None] * np.exp(1j * ph)  # (Q, 8)
            snap = np.add.reduceat(contrib, start, axis=0)
            C = len(ucell)
            snap = snap + (rng.normal(size=(C, nv)) + 1j * rng.normal(size=(C, nv))) / np.sqrt(2)
            power = (np.abs(snap) ** 2).mean(1)  # non-coherent, noise ~ 1
            cr = rbin[start]
            cd = dbin[start]
            # CA-CFAR along range within the same Doppler bin, averaging log power as the
            # TI SDK does (noise-only cells are 0 dB, so only occupied cells raise the mean)
            # dense (Doppler, range) grid of log power; window sums from cumulative sums
            p_db = 10 * sm.log10(np.maximum(power, 1.0))
            g, tr = cfg.cfar_guard, cfg.cfar_train
            pad = g + tr + 1
            grid = np.zeros((cfg.n_doppler_bins, int(cr.max()) + 2 * pad + 1))
            x = cr + pad
            grid[cd, x] = p_db
            cs = np.zeros((grid.shape[0], grid.shape[1] + 1))
            np.cumsum(grid, axis=1, out=cs[:, 1:])
            right = cs[cd, x + g + tr + 1] - cs[cd, x + g + 1]
            left = cs[cd, x - g] - cs[cd, x - g - tr]
            noise_db = (left + right) / (2 * tr)
            noise = sm.power(10.0, noise_db / 10)
            det_cell = p_db - noise_db > cfg.cfar_db
            if det_cell.any():
                ci = np.flatnonzero(det_cell)
                Y = np.fft.fft(snap[ci], n=cfg.angle_fft, axis=1)
                mag = np.abs(Y)
                k1 = mag.argmax(1)
                peaks = (mag > np.roll(mag, 1, 1)) & (mag >= np.roll(mag, -1, 1))
                peaks[np.arange(len(ci)), k1] = False
                m2 = np.where(peaks & (mag >= cfg.second_peak_ratio * mag[np.arange(len(ci)), k1][:, None]), mag, 0)
                k2 = m2.argmax(1)
                has2 = m2[np.arange(len(ci)), k2] > 0
                det_c = np.concatenate([ci, ci[has2]])
                det_k = np.concatenate([k1, k2[has2]])
                det_mag = mag[np.concatenate([np.arange(len(ci)), np.flatnonzero(has2)]), det_k]
                ks = np.where(det_k >= cfg.angle_fft // 2, det_k - cfg.angle_fft, det_k)
                sin_th = ks / (cfg.angle_fft / 2)
                th = sm.arcsin(np.clip(sin_th, -1, 1))
                infov = np.abs(th) <= np.deg2rad(cfg.fov_deg)
                det_c, det_k, det_mag, th = det_c[infov], det_k[infov], det_mag[infov], th[infov]
                # label: dominant path at that FFT bin
                w = np.exp(-2j * np.pi * np.outer(det_k, np.arange(nv)) / cfg.angle_fft)  # (D, 8)
                starts = np.append(start, len(paths))
                cnt = starts[det_c + 1] - starts[det_c]
                jrep = np.repeat(np.arange(len(det_c)), cnt)
                goff = np.concatenate([[0], np.cumsum(cnt)[:-1]]) if len(cnt) else np.zeros(0, np.int64)
                pidx = np.arange(cnt.sum()) - np.repeat(goff, cnt) + np.repeat(starts[det_c], cnt)
                val = np.abs((contrib[pidx] * w[jrep]).sum(1))
                order = np.lexsort((-val, jrep))
                best = pidx[order[goff]]
                kind_b, bnc, dyn_b = paths[best, 6], paths[best, 7].astype(np.int64), paths[best, 8] > 0
                lab = np.where(kind_b == SOURCE_CLUTTER, DetectionLabel.CLUTTER,
                               np.where(bnc > 0, DetectionLabel.MULTIPATH,
                                        np.where(dyn_b, DetectionLabel.VALID_DYNAMIC, DetectionLabel.VALID_STATIC)))
                lab = lab.astype(np.int64)
                r = cr[det_c] * cfg.range_res_m
                v = (cd[det_c] - cfg.n_doppler_bins // 2) * cfg.doppler_res_mps
                snr = 10 * sm.log10(det_mag**2 / nv / noise[det_c])
                dets.append(np.column_stack([r * sm.cos(th), r * sm.sin(th), np.zeros(len(r)), v, snr]))
                labels.append(lab)
                bounces.append(bnc)
        # CFAR false alarms (noise), uniformly in range, Doppler bin and angle bin
        n_fa = rng.poisson(cfg.false_alarms_per_frame)
        if n_fa:
            r = rng.integers(1, int(cfg.max_range_m / cfg.range_res_m), n_fa) * cfg.range_res_m
            ks = rng.integers(-cfg.angle_fft // 2, cfg.angle_fft // 2, n_fa)
            th = sm.arcsin(ks / (cfg.angle_fft / 2))
            ok = np.abs(th) <= np.deg2rad(cfg.fov_deg)
            r, th = r[ok], th[ok]
            v = (rng.integers(0, cfg.n_doppler_bins, len(r)) - cfg.n_doppler_bins // 2) * cfg.doppler_res_mps
            snr = cfg.cfar_db + rng.exponential(1.5, len(r))
            dets.append(np.column_stack([r * sm.cos(th), r * sm.sin(th), np.zeros(len(r)), v, snr]))
            labels.append(np.full(len(r), DetectionLabel.CLUTTER))
            bounces.append(np.zeros(len(r), np.int64))
        D = np.concatenate(dets) if dets else np.zeros((0, 5))
        out_paths = paths[:, :8] if len(paths) else np.zeros((0, 8))
        return RadarFrameOutput(
            detections=D.astype(np.float32),
            labels=(np.concatenate(labels) if labels else np.zeros(0)).astype(np.int8),
            bounces=(np.concatenate(bounces) if bounces else np.zeros(0)).astype(np.int8),
            paths=out_paths.astype(np.float32),
        )
