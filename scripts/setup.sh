#!/usr/bin/env bash
# Creates .venv and installs the project with its test and docs extras at the exact versions of
# requirements.lock (scripts/lock.sh makes it). Idempotent and quiet.
# torch is locked to its CPU wheel (torch==2.13.0+cpu lies on this machine's disk); pyproject.toml
# keeps ranges so other machines and library users may use other builds.
# open3d (the open3d-cpu wheel) is a regular dependency: its libusb-1.0 comes from the libusb-package
# wheel, loaded before `import open3d` (localizers/icp/open3d_import.py), so pip alone installs it.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
[ -x .venv/bin/python ] || "$PY" -m venv .venv
stamp=.venv/.requirements.lock.sha256
want=$(sha256sum requirements.lock | cut -d' ' -f1)
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  .venv/bin/pip install -q --disable-pip-version-check -r requirements.lock 2>&1 | grep -v '^WARNING' || true
  echo "$want" > "$stamp"
fi
.venv/bin/pip install -q --disable-pip-version-check --no-deps -e . 2>&1 | grep -v '^WARNING' || true
.venv/bin/python -c "import ragnnarok, torch, gtsam, rosbags
from localizers.icp.open3d_import import import_open3d; import_open3d()" || { echo "setup failed: core imports" >&2; exit 1; }
