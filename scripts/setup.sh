#!/usr/bin/env bash
# Creates .venv and installs the project with its test extras. Idempotent and quiet.
# torch is installed first as the CPU wheel (torch==2.13.0 lies on this machine's disk);
# pyproject.toml declares torch with a range so other machines may use other builds.
# open3d is an optional extra (`pip install -e '.[open3d]'`); it needs the system library
# libusb-1.0-0 (`apt-get install libusb-1.0-0`) and nothing in the core imports it.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
[ -x .venv/bin/python ] || "$PY" -m venv .venv
if ! .venv/bin/python -c "import torch" >/dev/null 2>&1; then
  .venv/bin/pip install -q --disable-pip-version-check "torch==${TORCH_VERSION:-2.13.0}" 2>&1 | grep -v '^WARNING' || true
fi
.venv/bin/pip install -q --disable-pip-version-check -e '.[test]' 2>&1 | grep -v '^WARNING' || true
.venv/bin/python -c "import ragnnarok, torch, gtsam, rosbags" || { echo "setup failed: core imports" >&2; exit 1; }
