"""The documentation site renders what its sources mean: built with mkdocs (strict, as CI builds it),
no page shows a raw reST role (``:class:``, ``:func:``...) or a list marker run into a paragraph,
and the build hook is not published."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    mkdocs = Path(sys.executable).with_name("mkdocs")
    if not mkdocs.exists() and shutil.which("mkdocs") is None:
        pytest.skip("mkdocs is not installed")
    out = tmp_path_factory.mktemp("site")
    p = subprocess.run([str(mkdocs if mkdocs.exists() else "mkdocs"), "build", "--strict", "--quiet", "-d", str(out)],
                       cwd=ROOT, capture_output=True, text=True, timeout=600, env={"NO_MKDOCS_2_WARNING": "1",
                                                                                    "PATH": "/usr/bin:/bin"})
    assert p.returncode == 0, p.stderr
    return out


def test_no_page_shows_raw_rest_roles_or_run_on_lists(site):
    roles, run_on, literal = [], [], []
    for page in site.rglob("*.html"):
        text = page.read_text()
        literal += [str(page.relative_to(site))] if "::</p>" in text else []
        roles += [f"{page.relative_to(site)}: {m.group(0)}" for m in
                  re.finditer(r":(?:class|func|meth|mod|data|attr|exc|obj):(?:<code>|`)", text)]
        for para in re.finditer(r"<p>((?:(?!</p>).)*)</p>", text, re.S):
            run_on += [f"{page.relative_to(site)}: {ln.strip()[:60]}" for ln in para.group(1).split("\n")
                       if re.match(r"\s*(?:[-*+]|\d+\.) \S", ln)]
    assert not roles, roles[:10]
    assert not run_on, run_on[:10]
    assert not literal, literal[:10]  # reST's "text::" before a literal block


def test_the_build_hook_is_not_published_and_the_decisions_have_one_entry(site):
    assert not list(site.rglob("hooks.py")) and not (site / "hooks").exists()
    nav = (site / "index.html").read_text()
    assert nav.count("decisions/00") == 0  # the records are reached through their index page
    assert (site / "decisions" / "index.html").exists()


def test_every_script_is_cited_by_the_docs():
    """scripts/ holds the benchmarks people run and the commands that reproduce a documented
    finding: each is named by a docs page (or the README), so none is a leftover of a finished
    investigation. Helpers of the folder (imported by the scripts) and the setup/lock scripts are
    named by the pages about them too."""
    docs = "\\n".join(p.read_text() for p in [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))])
    helpers = {"settings.py", "worktree.py"}  # imported by other scripts, documented in their docstrings
    uncited = [p.name for p in sorted((ROOT / "scripts").iterdir())
               if p.is_file() and p.name not in helpers and p.name not in docs]
    assert not uncited, uncited
