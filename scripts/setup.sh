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
# The stamp is the lock's digest and the installed set's (pip freeze, this project left out): a failed
# install writes none, and a package changed by hand makes the next run install the lock again.
stamp=.venv/.requirements.lock.sha256
installed() { .venv/bin/pip freeze --disable-pip-version-check --exclude-editable 2>/dev/null | sha256sum | cut -d' ' -f1; }
want=$(sha256sum requirements.lock | cut -d' ' -f1)
if [ "$(cat "$stamp" 2>/dev/null)" != "$want $(installed)" ]; then
  rm -f "$stamp"
  log=$(mktemp)
  if ! .venv/bin/pip install -q --disable-pip-version-check -r requirements.lock >"$log" 2>&1; then
    grep -v '^WARNING' "$log" >&2 || true
    rm -f "$log"
    echo "setup failed: pip could not install requirements.lock (the next run tries again)" >&2
    exit 1
  fi
  grep -v '^WARNING' "$log" || true
  rm -f "$log"
  echo "$want $(installed)" > "$stamp"
fi
if ! .venv/bin/pip install -q --disable-pip-version-check --no-deps -e . >/tmp/ragnnarok-setup-$$.log 2>&1; then
  grep -v '^WARNING' /tmp/ragnnarok-setup-$$.log >&2 || true
  rm -f /tmp/ragnnarok-setup-$$.log
  echo "setup failed: pip could not install the project" >&2
  exit 1
fi
rm -f /tmp/ragnnarok-setup-$$.log
.venv/bin/python -c "import ragnnarok, torch, gtsam, rosbags
from localizers.icp.open3d_import import import_open3d; import_open3d()" || { echo "setup failed: core imports" >&2; exit 1; }
