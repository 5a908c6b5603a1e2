#!/usr/bin/env bash
# Regenerates requirements.lock: every dependency of the project, its test and docs extras, at one
# exact version, for CPython 3.11 on x86_64 Linux, with torch's CPU wheel (torch==2.13.0+cpu, which
# lies on this machine's disk under /opt/wheels). With --from-venv the versions of .venv are kept
# where they satisfy pyproject.toml (use it to lock what a result was made with).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v uv >/dev/null || python3 -m pip install -q uv
extra=()
if [ "${1:-}" = "--from-venv" ]; then
  .venv/bin/pip freeze --exclude-editable | grep '==' > .lock-constraints.tmp
  extra=(--constraint .lock-constraints.tmp)
fi
uv pip compile pyproject.toml --extra test --extra docs --python-version 3.11.7 \
  --python-platform x86_64-manylinux_2_35 --find-links /opt/wheels --index-strategy unsafe-best-match \
  --no-header --no-annotate --no-emit-find-links "${extra[@]}" -o .lock-body.tmp --quiet
{ echo "# requirements.lock: exact versions of every dependency (scripts/lock.sh; scripts/setup.sh installs it)."
  echo "# pyproject.toml keeps ranges for library users; tests/test_packaging.py fails when this file is stale."
  cat .lock-body.tmp; } > requirements.lock
rm -f .lock-body.tmp .lock-constraints.tmp
echo "requirements.lock: $(grep -c '==' requirements.lock) packages"
