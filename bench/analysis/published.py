"""Published SLAM errors on the real laser logs (``bench/published/slam_relations.yaml``) and the
report's rows that put our relative-relations error beside them.

The published values are Kuemmerle et al.'s (2009) relative-relations errors of Graph Mapping, and
Cartographer's, as Hess et al. (ICRA 2016, Table II) list them: mean and standard deviation of the
absolute translational (m) and rotational (deg) error over each log's manually verified relations.
Ours are over relations taken from the corrected poses, one per pose (the first pose at least 1 m
further along the path), so the two are comparable in scale, not relation by relation.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd
from pydantic import Field

from ragnnarok.config import StrictConfig, load_yaml, validate_config
from ragnnarok.eval.table2 import fmt_number

PUBLISHED_SLAM = Path(__file__).resolve().parents[1] / "published" / "slam_relations.yaml"
TARGET_RATIO = 2.0  # issue 13: our translational RRE within 2x of the published graph-mapping value


class MeanStd(StrictConfig):
    mean: float = Field(ge=0)
    std: float = Field(ge=0)


class PublishedErrors(StrictConfig):
    tr_m: MeanStd  # absolute translational error (m)
    rot_deg: MeanStd  # absolute rotational error (deg)


class PublishedLog(StrictConfig):
    dataset: str  # the log's name in the publication
    graph_mapping: PublishedErrors
    cartographer: PublishedErrors


class PublishedRelations(StrictConfig):
    source: str
    relations: str
    logs: dict[str, PublishedLog]  # by our log name (the fixture's file name without its suffixes)


def load_published(path: str | Path = PUBLISHED_SLAM) -> PublishedRelations:
    """The published table (errors name the file and the key)."""
    return validate_config(PublishedRelations, load_yaml(path), str(path))


def relations_table(summary: pd.DataFrame, published: PublishedRelations) -> pd.DataFrame:
    """Per log and drift strength, our SLAM's relative-relations error (mean over the drift seeds of
    each run's mean and standard deviation) beside the published Graph Mapping and Cartographer
    values, the ratio ours / Graph Mapping (translational) and whether it is within ``TARGET_RATIO``.
    ``summary``: ``slam_robustness_summary.csv``'s rows (columns log, drift, backend, rre_tr,
    rre_tr_std, rre_rot, rre_rot_std). Logs without a published value get NaN there."""
    rows = []
    for r in summary[summary.backend.str.startswith("slam")].itertuples():
        p = published.logs.get(r.log)
        gm = p.graph_mapping if p else None
        ratio = r.rre_tr / gm.tr_m.mean if gm and gm.tr_m.mean > 0 else float("nan")
        rows.append({"log": r.log, "published_as": p.dataset if p else "", "drift": r.drift, "backend": r.backend,
                     "ours_tr_m": r.rre_tr, "ours_tr_std": r.rre_tr_std, "ours_rot_deg": r.rre_rot,
                     "ours_rot_std": r.rre_rot_std,
                     "gm_tr_m": gm.tr_m.mean if gm else float("nan"), "gm_tr_std": gm.tr_m.std if gm else float("nan"),
                     "gm_rot_deg": gm.rot_deg.mean if gm else float("nan"),
                     "gm_rot_std": gm.rot_deg.std if gm else float("nan"),
                     "carto_tr_m": p.cartographer.tr_m.mean if p else float("nan"),
                     "carto_tr_std": p.cartographer.tr_m.std if p else float("nan"),
                     "carto_rot_deg": p.cartographer.rot_deg.mean if p else float("nan"),
                     "carto_rot_std": p.cartographer.rot_deg.std if p else float("nan"),
                     "ratio_tr_to_gm": ratio, "within_target": bool(ratio <= TARGET_RATIO) if gm else None})
    return pd.DataFrame(rows)


def relations_lines(table: pd.DataFrame) -> list[str]:
    """``relations_table`` as a markdown table (mean +/- std)."""
    def pm(m: float, s: float, d: int) -> str:
        return "-" if pd.isna(m) else f"{fmt_number(m, d)} +/- {fmt_number(s, d)}"

    out = [f"| log (published as) | drift | ours trans m | ours rot deg | Graph Mapping trans m | Graph Mapping rot deg | "
           f"Cartographer trans m | Cartographer rot deg | ours / GM trans | within {TARGET_RATIO:g}x |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for r in table.itertuples():
        name = f"{r.log} ({r.published_as})" if r.published_as else f"{r.log} (not published)"
        within = "-" if r.within_target is None or pd.isna(r.within_target) else ("yes" if r.within_target else "no")
        out.append(f"| {name} | {r.drift} | {pm(r.ours_tr_m, r.ours_tr_std, 3)} | {pm(r.ours_rot_deg, r.ours_rot_std, 2)} | "
                   f"{pm(r.gm_tr_m, r.gm_tr_std, 3)} | {pm(r.gm_rot_deg, r.gm_rot_std, 2)} | "
                   f"{pm(r.carto_tr_m, r.carto_tr_std, 4)} | {pm(r.carto_rot_deg, r.carto_rot_std, 3)} | "
                   f"{'-' if pd.isna(r.ratio_tr_to_gm) else f'{r.ratio_tr_to_gm:.2f}x'} | {within} |")
    return out
