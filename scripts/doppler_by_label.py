"""Which detections fit their frame's Doppler ego-motion, per truth label (simulated data).

    .venv/bin/python scripts/doppler_by_label.py [--dataset work/data/quick] [--split test]

The evidence of docs/decisions/0014-label-free-metrics.md: the share of each label's detections
that a trivial Doppler gate (:func:`ragnnarok.metrics.label_free.trivial_gate`: within 0.15 m/s of
the frame's own RANSAC ego-velocity) keeps, over every frame of the split's trials.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from ragnnarok.data import DetectionLabel
from ragnnarok.metrics.label_free import trivial_gate
from ragnnarok.sim.dataset import load_dataset


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", type=Path, default=Path("work/data/quick"))
    ap.add_argument("--split", default=None, help="A split of the dataset (default: every trial).")
    a = ap.parse_args()
    inl, lab = [], []
    for seq in load_dataset(a.dataset, split=a.split):
        i = trivial_gate(seq)
        inl.append(i)
        lab.append(np.concatenate([seq.frame(k).radar_labels() for k in range(seq.n_frames)]))
    inl, lab = np.concatenate(inl), np.concatenate(lab)
    print("| label | detections | Doppler-consistent |\n|---|---|---|")
    for label in DetectionLabel:
        m = lab == label
        if m.any():
            print(f"| {label.name.lower()} | {int(m.sum()):,} | {inl[m].mean():.1%} |")


if __name__ == "__main__":
    main()
