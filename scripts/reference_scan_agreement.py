"""How well a real log's corrected poses agree with its own scans over short relations: the floor
under a relative-relations error (RRE) measured against those poses.

    .venv/bin/python scripts/reference_scan_agreement.py [--logs intel csail ...] [--every 2]

Per log, on SLAM's keyframes (``SLAMConfig().keyframes`` on the log's odometry), every
``--every``-th keyframe:

- **ICP at the truth**: the keyframe's scan against the previous keyframe's scan, ICP
  (``SLAMConfig().scan.icp``) started at the corrected relative pose: how far ICP moves it away
  (median, m and deg), ICP's error and the corrected poses' together;
- **ICP's own error**: the same pairwise ICP k -> k+1, k+1 -> k+2 and k -> k+2; the mismatch of the
  composed pair against the direct one involves no reference at all. With independent errors of
  similar size it is about sqrt(3) times one pair's error;
- **odometry without drift**: the RRE (1 m relations, as ``ragnnarok bench real``) of the real
  matrix's odometry with its white noise alone (``drifted_odometry`` with no scale error or heading
  drift, seeds 0-2): the corrected poses re-integrated with noise, what trusting the wheels alone
  scores against them;
- **sideways move**: of the ICP at the truth, the move across the step (steps of at least 0.3 m),
  per metre of step, as an angle (median): a yaw offset of the laser against the convention the
  corrected poses were made with (beam angles, mounting) would turn every scan and show here as
  that angle; about 0 means this reader's beam angles agree with the reference's.

When ICP moves away from the corrected poses by much more than its own error (the cycle over
sqrt(3)), the corrected poses'
short relations disagree with their scans; a SLAM that follows the scans cannot score an RRE
against them below that, and only odometry derived from them does. Printed as a markdown table.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

LOGS = ("intel", "aces", "csail", "fhw", "freiburg-079")


def agreement(log_path: Path, every: int = 2, turn_scans_deg: float = 0.0) -> dict[str, float]:
    """The figures of the module docstring for the log at ``log_path``, every scan first turned by
    ``turn_scans_deg`` about the laser (a check of the sideways move's sensitivity)."""
    from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
    from localizers.core.metrics import relative_relations_error
    from localizers.core.scan_agreement import sideways_per_m, turn_scans
    from ragnnarok.data import carmen
    from ragnnarok.geometry import compose, relative, wrap_angle
    from ragnnarok.odometry import drifted_odometry

    seq = carmen.read(log_path)
    slam = PoseGraphSLAM(SLAMConfig())
    icp = slam.cfg.scan.icp
    kf = slam.keyframes(seq.odom_pose)
    G = seq.pose_gt[kf]
    scans = turn_scans([seq.lidar[i] for i in kf], np.deg2rad(turn_scans_deg))

    def err(a: np.ndarray, b: np.ndarray) -> tuple[float, float]:
        E = relative(a, b)
        return float(np.hypot(E[0], E[1])), abs(float(wrap_angle(E[2])))

    def pair(a: int, b: int) -> np.ndarray | None:
        """ICP of keyframe b's scan against keyframe a's, from the corrected relation (None: no fit)."""
        r = slam._matcher(icp, scans[a]).align(scans[b], relative(G[a], G[b]))
        return np.asarray(r.T_world_base) if r.ok else None

    at_truth, sideways = [], []
    for k in range(1, len(kf), every):
        T = pair(k - 1, k)
        if T is not None:
            truth = relative(G[k - 1], G[k])
            at_truth.append(err(truth, T))
            s = sideways_per_m(truth, T, min_step_m=0.3)  # the same match (scan_agreement.sideways_move_rad's)
            if s is not None:
                sideways.append(s)

    cycle = []
    for k in range(0, len(kf) - 2, max(every, 3)):
        a, b, c = pair(k, k + 1), pair(k + 1, k + 2), pair(k, k + 2)
        if a is not None and b is not None and c is not None:
            cycle.append(err(c, compose(a, b)))
    rre = [relative_relations_error(drifted_odometry(seq.odom_pose, np.random.default_rng(s), 0.0, 0.0),
                                    seq.pose_gt, 1.0)["rre_tr_mean"] for s in range(3)]
    t, c = np.array(at_truth), np.array(cycle)
    return {"keyframes": float(len(kf)), "icp_at_truth_m": float(np.median(t[:, 0])),
            "icp_at_truth_deg": float(np.rad2deg(np.median(t[:, 1]))), "icp_cycle_m": float(np.median(c[:, 0])),
            "icp_cycle_deg": float(np.rad2deg(np.median(c[:, 1]))), "odometry_noise_rre_m": float(np.mean(rre)),
            "sideways_deg": float(np.rad2deg(np.median(sideways)))}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--logs", nargs="+", default=list(LOGS), choices=LOGS)
    ap.add_argument("--every", type=int, default=2, help="use every n-th keyframe")
    ap.add_argument("--turn-scans", type=float, default=0.0, metavar="DEG",
                    help="turn every scan by this angle first (the sideways move should then read about DEG)")
    ap.add_argument("--logs-dir", type=Path, default=ROOT.parent / "shared" / "fixtures" / "real_lidar")
    a = ap.parse_args()
    import logging

    logging.getLogger("ragnnarok.data.carmen").setLevel(logging.ERROR)  # CSAIL's timestamp notice
    print("| log | keyframes | pairwise ICP moves from the corrected poses (m / deg, median) | ICP's own error: "
          "pairwise cycle (m / deg, median) | RRE of the odometry without drift (m) | sideways move (deg, median) |")
    print("|---|---|---|---|---|---|")
    for log in a.logs:
        r = agreement(a.logs_dir / f"{log}-corrected.log.gz", a.every, a.turn_scans)
        print(f"| {log} | {r['keyframes']:.0f} | {r['icp_at_truth_m']:.4f} / {r['icp_at_truth_deg']:.3f} | "
              f"{r['icp_cycle_m']:.4f} / {r['icp_cycle_deg']:.3f} | {r['odometry_noise_rre_m']:.4f} | "
              f"{r['sideways_deg']:+.3f} |", flush=True)


if __name__ == "__main__":
    main()
