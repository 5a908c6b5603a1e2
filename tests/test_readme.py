"""Figures quoted in the documentation come from committed result files: the generated section of
docs/results.md must equal what bench.report.docs_results makes of those files now. The README is a front
page: short, with no commit hashes or issue numbers, and every link it gives exists."""

from __future__ import annotations

import re
from pathlib import Path

from bench.report import docs_results as gen

ROOT = Path(__file__).resolve().parents[1]


def test_results_page_matches_its_files():
    page = (ROOT / "docs" / "results.md").read_text()
    assert gen.BEGIN in page and gen.END in page, "docs/results.md lost its generated results section"
    block = page[page.index(gen.BEGIN):page.index(gen.END) + len(gen.END)]
    assert block == gen.section(ROOT), ("docs/results.md differs from the result files: run "
                                        "`.venv/bin/python -m bench.report.docs_results --write`")


def test_the_generator_reads_the_numbers_it_quotes(tmp_path):
    """A changed number in a result file changes the section (the check above is not vacuous)."""
    import json
    import shutil

    (tmp_path / "results").mkdir()
    shutil.copy(ROOT / "results" / "simulator_paper_stats.json", tmp_path / "results")
    before = gen.section(tmp_path)
    p = tmp_path / "results" / "simulator_paper_stats.json"
    d = json.loads(p.read_text())
    d["overall"]["detections_per_frame"] += 1.0
    p.write_text(json.dumps(d))
    after = gen.section(tmp_path)
    assert before != after and f"{d['overall']['detections_per_frame']:.1f} detections per frame" in after


def test_readme_is_a_front_page_whose_links_resolve():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) < 200
    assert not re.search(r"\b[0-9a-f]{7,40}\b", text), "a commit hash in the README"
    assert not re.search(r"\bissue \d+|\bround\b", text, re.I), "issue numbers or 'rounds' in the README"
    targets = re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", text)
    assert targets, "the README links nothing"
    missing = [t for t in targets if not t.startswith("http") and not (ROOT / t).exists()]
    assert not missing, f"README links to files that do not exist: {missing}"
