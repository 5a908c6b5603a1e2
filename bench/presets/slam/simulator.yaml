# SLAM on the simulator's wheel odometry (Figure 7's radar SLAM cells, the matrices' `preset: simulator`).
# Decision records 0002-0003: the odometry model of the simulator (no bias state; the sigmas the real-log
# defaults had before the bias state), no revisit factors, the loop search at every keyframe, and the
# scan factors known inliers of GNC (decision 0004: the real logs' change was decided on Intel, not here), and
# five starts per scan factor (decision 0020: the real logs' single start was decided on Intel, not here).
description: SLAM on the simulator's wheel odometry
params:
  odometry:
    bias: false                          # no odometry bias state
    sigma_base: [0.02, 0.02, 0.01]       # odometry factor sigma: base (m, m, rad)
    sigma_per_m: [0.05, 0.05, 0.12]      # odometry factor sigma per metre driven and radian turned
  revisits: {enabled: false}             # no second matching pass on the optimised map
  loops: {every: 1}                      # search loop closures at every keyframe
  optimiser: {gnc_unknowns: loops}        # GNC may switch off closures only
  scan: {start_yaw_offsets_rad: [-0.035, -0.0175, 0.0175, 0.035]}  # five starts per scan factor (decision 0020)
