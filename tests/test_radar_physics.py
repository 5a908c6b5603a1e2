"""Radar geometry: mirror ghosts, line of sight, velocity sign conventions, angle grid."""

import numpy as np
import pytest

from ragnnarok.data.sequence import DetectionLabel
from ragnnarok.sim.environment import Layout, Material
from ragnnarok.sim.radar import RadarConfig, RadarModel, StaticScatterers
from ragnnarok.sim.raycast import cast_rays, segments_blocked


def one_point_world(wall_y=3.0, point=(2.0, 1.0), extra_segments=()):
    """A single metal wall along y = wall_y and one isotropic point scatterer."""
    segs = [[[-20.0, wall_y], [20.0, wall_y]], *extra_segments]
    layout = Layout(seg=np.array(segs, float), seg_mat=np.full(len(segs), int(Material.METAL)),
                    points=np.zeros((0, 2)), point_rcs_dbsm=np.zeros(0), point_mat=np.zeros(0, np.int64))
    scat = StaticScatterers(pos=np.array([point], float), normal=np.zeros((1, 2)), seg=np.array([-1]),
                            spec_dbsm=np.array([-99.0]), diff_dbsm=np.array([5.0]), kind=np.array([2]),
                            phase=np.zeros(1))
    return layout, scat


def quiet(**kw):
    base = dict(false_alarms_per_frame=0.0, floor_clutter_per_frame=0.0, amp_fluct_db=0.0,
                T_base_radar=(0.0, 0.0, 0.0), fov_deg=89.0)
    base.update(kw)
    return RadarConfig(**base)


def test_same_wall_double_bounce_lands_at_mirror_image_and_is_static():
    layout, scat = one_point_world(wall_y=3.0, point=(4.0, 1.0))
    model = RadarModel(quiet(), layout, scat)
    v = 0.3
    out = model.simulate(np.zeros(3), v, 0.0, np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0),
                         np.random.default_rng(0))
    paths = out.paths
    mirror = np.array([4.0, 5.0])  # M(P) across y = 3
    two = paths[paths[:, 7] == 2]
    assert len(two) == 1, "one same-wall double-bounce path expected"
    r, vr, aod, aoa = two[0, :4]
    assert np.isclose(r, np.linalg.norm(mirror), atol=1e-4)
    assert np.isclose(aod, aoa) and np.isclose(aod, np.arctan2(5.0, 4.0), atol=1e-5)
    # a static ghost's radial velocity is what a static point at M(P) would give: passes the static test
    u = mirror / np.linalg.norm(mirror)
    assert np.isclose(vr, -u @ np.array([v, 0.0]), atol=1e-5)
    # and it is detected near the mirror image, labelled as multipath with two bounces
    det = out.detections
    ghost = out.labels == DetectionLabel.MULTIPATH
    d = np.linalg.norm(det[:, :2] - mirror, axis=1)
    assert (ghost & (d < 0.3) & (out.bounces == 2)).any()


def test_single_bounce_ghost_sits_between_target_and_mirror():
    layout, scat = one_point_world(wall_y=3.0, point=(4.0, 1.0))
    model = RadarModel(quiet(), layout, scat)
    out = model.simulate(np.zeros(3), 0.0, 0.0, np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0),
                         np.random.default_rng(0))
    one = out.paths[out.paths[:, 7] == 1]
    assert len(one) == 2  # out-direct/back-mirrored and the reverse
    r_direct, r_mirror = np.hypot(4, 1), np.hypot(4, 5)
    assert np.allclose(one[:, 0], 0.5 * (r_direct + r_mirror), atol=1e-4)
    expected = sorted([np.arctan2(1, 4), np.arctan2(5, 4)])
    assert np.allclose(sorted(one[:, 2]), expected, atol=1e-5)
    assert np.allclose(sorted(one[:, 3]), expected, atol=1e-5)


def test_line_of_sight_blocks_direct_and_reflected_paths():
    # a wall between radar and point blocks the direct path
    blocker = [[1.0, -1.0], [1.0, 0.5]]  # cuts R->P (y=0.25 at x=1), not R->S (y=1.25)
    layout, scat = one_point_world(wall_y=3.0, point=(4.0, 1.0), extra_segments=[blocker])
    model = RadarModel(quiet(), layout, scat)
    out = model.simulate(np.zeros(3), 0.0, 0.0, np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0),
                         np.random.default_rng(0))
    assert not (out.paths[:, 7] == 0).any()
    assert not (out.paths[:, 7] == 1).any()  # mixed paths need the direct leg
    # the mirror path passes above the blocker (the specular point is at y = 3)
    assert (out.paths[:, 7] == 2).any()
    assert segments_blocked(np.array([[0.0, 0.0]]), np.array([[4.0, 1.0]]), layout.seg)[0]


def test_finite_wall_required_for_reflection():
    layout, scat = one_point_world(wall_y=3.0, point=(4.0, 1.0))
    layout.seg[0] = [[10.0, 3.0], [20.0, 3.0]]  # wall exists but not where the specular point is
    model = RadarModel(quiet(), layout, scat)
    out = model.simulate(np.zeros(3), 0.0, 0.0, np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0),
                         np.random.default_rng(0))
    assert (out.paths[:, 7] == 0).any() and not (out.paths[:, 7] > 0).any()


@pytest.mark.parametrize("mount_yaw", [0.0, np.pi])
def test_radial_velocity_sign_positive_when_receding_and_rotation_term(mount_yaw):
    layout, scat = one_point_world(wall_y=50.0, point=(3.0, 0.0) if mount_yaw == 0 else (-3.0, 0.0))
    cfg = quiet(T_base_radar=(0.147 if mount_yaw == 0 else -0.147, 0.0, mount_yaw))
    model = RadarModel(cfg, layout, scat)
    # driving forward at 0.3 m/s: the front target approaches (negative), the rear one recedes (positive)
    out = model.simulate(np.zeros(3), 0.3, 0.0, np.zeros((0, 2)), np.zeros((0, 2)), np.zeros(0),
                         np.random.default_rng(0))
    vr = out.paths[out.paths[:, 7] == 0][0, 1]
    assert np.isclose(vr, -0.3 if mount_yaw == 0 else 0.3, atol=1e-6)
    # pure rotation: an off-centre sensor moves sideways at omega * 0.147; a target at its side sees it
    pos, yaw_r, vel = model.sensor_state(np.zeros(3), 0.0, 1.0)
    assert np.allclose(vel, [0.0, 1.0 * pos[0]], atol=1e-9)


def test_detected_angles_sit_on_the_fft_grid():
    layout, scat = one_point_world(wall_y=50.0, point=(3.0, 1.3))
    out = RadarModel(quiet(), layout, scat).simulate(np.zeros(3), 0.0, 0.0, np.zeros((0, 2)), np.zeros((0, 2)),
                                                     np.zeros(0), np.random.default_rng(0))
    th = np.arctan2(out.detections[:, 1], out.detections[:, 0])
    k = np.sin(th) * 32
    assert np.allclose(k, np.round(k), atol=1e-4)
    # the strongest detection is within one angle bin and one range bin of the truth
    best = out.detections[np.argmax(out.detections[:, 4])]
    assert abs(np.hypot(*best[:2]) - np.hypot(3.0, 1.3)) < 0.07
    assert abs(np.sin(np.arctan2(best[1], best[0])) - np.sin(np.arctan2(1.3, 3.0))) <= 1.0 / 32 + 1e-6


def test_cast_rays_hits_walls_and_circles():
    seg = np.array([[[2.0, -5.0], [2.0, 5.0]]])
    r, hit = cast_rays(np.zeros(2), np.array([0.0, np.pi]), seg, 10.0)
    assert np.isclose(r[0], 2.0) and hit[0] == 0 and np.isinf(r[1]) and hit[1] == -1
    r, hit = cast_rays(np.zeros(2), np.array([0.0]), seg, 10.0, circles=np.array([[1.0, 0.0, 0.2]]))
    assert np.isclose(r[0], 0.8) and hit[0] == -2


def test_simulated_frame_is_consistent_with_truth(small_sequence):
    """Valid static detections lie near walls seen by the lidar; ghosts mostly do not."""
    from scipy.spatial import cKDTree

    d_valid, d_ghost = [], []
    for fr in small_sequence:
        pts = fr.radar_points_base()
        lab = fr.radar_labels()
        if len(fr.lidar_base) == 0 or len(pts) == 0:
            continue
        d, _ = cKDTree(fr.lidar_base).query(pts[:, :2])
        d_valid.append(d[lab == DetectionLabel.VALID_STATIC])
        d_ghost.append(d[lab == DetectionLabel.MULTIPATH])
    dv, dg = np.concatenate(d_valid), np.concatenate(d_ghost)
    assert np.median(dv) < 0.25 < np.median(dg)
