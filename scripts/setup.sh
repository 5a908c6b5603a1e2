#!/usr/bin/env bash
# Creates .venv and installs the project with its test extras. Idempotent and quiet.
# torch is installed first as the CPU wheel (torch==2.13.0 lies on this machine's disk);
# pyproject.toml declares torch with a range so other machines may use other builds.
# open3d (the open3d-cpu wheel) is a regular dependency: its libusb-1.0 comes from the libusb-package
# wheel, loaded before `import open3d` (localizers/icp/open3d_import.py), so pip alone installs it.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
[ -x .venv/bin/python ] || "$PY" -m venv .venv
if ! .venv/bin/python -c "import torch" >/dev/null 2>&1; then
  .venv/bin/pip install -q --disable-pip-version-check "torch==${TORCH_VERSION:-2.13.0}" 2>&1 | grep -v '^WARNING' || true
fi
.venv/bin/pip install -q --disable-pip-version-check -e '.[test,docs]' 2>&1 | grep -v '^WARNING' || true
.venv/bin/python -c "import ragnnarok, torch, gtsam, rosbags
from localizers.icp.open3d_import import import_open3d; import_open3d()" || { echo "setup failed: core imports" >&2; exit 1; }
