"""RaGNNarok benchmarking suite: radar data, simulator, front ends and models.

Frames and units used throughout the package (SI units: metres, seconds, radians):

- ``world``: the fixed map frame of an environment (x, y in metres).
- ``base``: the robot's base_link, x forward, y left, origin between the wheels.
- ``radar``: a radar's own frame, x along boresight, y left.

Poses are planar and written ``T_a_b = (x, y, yaw)``: they map points in frame
``b`` into frame ``a`` (``p_a = R(yaw) p_b + (x, y)``).
"""

__version__ = "0.1.0"
