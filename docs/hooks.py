"""mkdocs hook: the committed result figures (``results/**/*.png``) become part of the site under
``assets/results/``, so pages show the very files the runs wrote, without copies in ``docs/``."""

from __future__ import annotations

from pathlib import Path

from mkdocs.structure.files import File

ROOT = Path(__file__).resolve().parents[1]


def on_files(files, config):
    for png in sorted((ROOT / "results").rglob("*.png")):
        rel = png.relative_to(ROOT)
        files.append(File.generated(config, f"assets/{rel.as_posix()}", abs_src_path=str(png)))
    return files
