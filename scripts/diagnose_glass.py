"""Diagnostic: how much of the unseen Chamfer comes from radar points on glass walls (lidar-transparent).

    .venv/bin/python scripts/diagnose_glass.py

For four test trials (every 7th), one-way Chamfer per frame (every 5th frame) with and without
the output points within 0.3 m of a glass segment of that trial's realised floor plan.
"""
import numpy as np
from ragnnarok.sim.dataset import load_dataset
from ragnnarok.sim.builtin import load_environment
from ragnnarok.sim.simulator import realise_layout
from ragnnarok.sim.environment import Material
from ragnnarok.frontends import create_frontend, run_frontend
from ragnnarok.eval.pointcloud import one_way_distances
from ragnnarok.geometry import transform_points
from ragnnarok.sim.raycast import segment_distances
for seq in load_dataset('data/paper', split='test')[::7][:4]:
    lay = realise_layout(load_environment(seq.meta.environment), seq.meta.seed)
    glass = lay.seg[lay.seg_mat == int(Material.GLASS)]
    for fe in ('naive', 'ragnnarok'):
        run = run_frontend(create_frontend(fe), seq)
        ch_all, ch_ng, share = [], [], []
        for i in range(0, seq.n_frames, 5):
            pts = run.clouds[i]; lid = seq.lidar[i]
            if len(pts) == 0: continue
            d = one_way_distances(pts, lid)
            pw = transform_points(seq.pose_gt[i], pts)
            near = np.array([segment_distances(glass, p).min() < 0.3 for p in pw]) if len(glass) else np.zeros(len(pts), bool)
            ch_all.append(d.mean()); share.append(near.mean())
            if (~near).any(): ch_ng.append(d[~near].mean())
        print(seq.meta.name, fe, 'chamfer all %.3f  without glass-wall points %.3f  share of points at glass %.1f%%' % (np.mean(ch_all), np.mean(ch_ng), 100*np.mean(share)))
