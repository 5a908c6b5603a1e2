# Radar SLAM on the simulator (Figure 7's cells in the quick and paper matrices): the simulator preset
# with denser keyframes and submaps for sparse radar clouds, and the reference maps' loop settings.
description: radar SLAM on the simulator (Figure 7)
extends: simulator
params:
  keyframes: {dist_m: 0.3}               # a keyframe every 0.3 m
  scan: {submap_keyframes: 10}           # scan-to-submap over the last ten keyframes
  loops:
    min_gap: 60                          # closures at least 60 keyframes apart
    max_per_keyframe: 3                  # up to three closures per keyframe
    ambiguity_m: 0.0                     # no aliasing test
    correlative: {half_width_m: 0.0}     # no correlative loop search
