"""mkdocs hooks: the committed result figures (``results/**/*.png``) become part of the site under
``assets/results/``, so pages show the very files the runs wrote, without copies in ``docs/``; the
docstrings' cross-reference roles (``:class:`X```, ``:func:`~m.f```) and reST's ``::`` before a
literal block render as plain code and a colon in the API pages (mkdocstrings reads the docstrings
as Markdown). This file is excluded from the site (``exclude_docs``)."""

from __future__ import annotations

import re
from pathlib import Path

from mkdocs.structure.files import File

ROOT = Path(__file__).resolve().parents[1]


def on_files(files, config):
    for png in sorted((ROOT / "results").rglob("*.png")):
        rel = png.relative_to(ROOT)
        files.append(File.generated(config, f"assets/{rel.as_posix()}", abs_src_path=str(png)))
    return files


_ROLE = re.compile(r":(?:class|func|meth|mod|data|attr|exc|obj|const|py:\w+):<code>~?([^<]*)</code>")
_LITERAL = re.compile(r"::(</p>)")


def on_page_content(html, page, config, files):
    html = _ROLE.sub(lambda m: f"<code>{m.group(1)}</code>", html)
    return _LITERAL.sub(r":\1", html)
