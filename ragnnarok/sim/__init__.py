"""Physically grounded indoor simulator: floor plans, robot and people motion, lidar,
wheel odometry, IMU and two mmWave radars with multipath, writing :class:`Sequence`s."""
