# RadCloud retrained on every frame of the training split (5,400 samples) against the shipped
# model trained on every 4th frame (1,350), on the validation trial only (env2_basement_t03: the split
# that chose the best epoch; no test trial). Evidence of docs/decisions/0015-radcloud-full-training-split.md:
#   ragnnarok bench bench/studies/radcloud_full_split.yaml
# Relative paths resolve against this file's folder.
name: radcloud_full_split
data_root: ../../work/data
cache_dir: ../../work/cache
maps_dir: ../../work/maps
results_dir: ../../work/results
seed: 0
datasets:
  - name: paper_val
    kind: preset
    preset: paper
    seed: 0
    groups: {val: seen}
frontends:
  - name: naive
  - name: radcloud
    label: radcloud[stride4]
    params: {checkpoint: ../../build/radcloud_stride4/model.pth}
  - name: radcloud
    label: radcloud[full]
    params: {checkpoint: ../../build/radcloud_full/model.pth}
  - name: ragnnarok
backends:
  - kind: ekf
    params: {icp: {engine: p2p}}
latency:
  enabled: false
