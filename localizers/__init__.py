"""Back ends (EKF + ICP localization, GTSAM pose-graph SLAM, occupancy mapping) and trajectory metrics.

Not built yet: see issue 4. This package depends on :mod:`ragnnarok.data` only.
"""
