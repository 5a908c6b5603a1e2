"""What a run records about where it ran: package versions, git commit, the lock's digest and the
machine (written as ``environment.json`` next to every run's results)."""

from __future__ import annotations

import hashlib
import os
import platform
import subprocess
import sys
from importlib import metadata
from pathlib import Path
from typing import Any

import ragnnarok

VERSIONED_PACKAGES = ("numpy", "scipy", "pandas", "torch", "torch-geometric", "gtsam", "kiss-icp", "filterpy",
                      "open3d", "ray", "pydantic", "matplotlib")


def environment_info() -> dict[str, Any]:
    """Versions, git commit and machine (CPU model, vector extensions, BLAS, ONNX Runtime:
    :func:`ragnnarok.hardware.machine_record`), written next to every run's results."""
    from ragnnarok.hardware import machine_record

    vers = {}
    for p in VERSIONED_PACKAGES:
        try:
            vers[p] = metadata.version(p)
        except metadata.PackageNotFoundError:
            vers[p] = None
    git: dict[str, Any] = {}
    try:
        root = Path(__file__).resolve().parents[2]
        git["commit"] = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True,
                                       check=True).stdout.strip()
        # changed tracked files outside results/ (a rerun rewrites committed reports; that is not code)
        git["dirty"] = bool(subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", ".",
                                            ":(exclude)results"], cwd=root, capture_output=True, text=True,
                                           check=True).stdout.strip())
    except (OSError, subprocess.CalledProcessError):
        git = {"commit": None, "dirty": None}
    lock = Path(__file__).resolve().parents[2] / "requirements.lock"
    lock_sha = hashlib.sha256(lock.read_bytes()).hexdigest() if lock.exists() else None
    return {"ragnnarok_bench": ragnnarok.__version__, "python": sys.version.split()[0], "packages": vers, "git": git,
            "requirements_lock_sha256": lock_sha,
            "machine": {"platform": platform.platform(), "processor": platform.processor() or platform.machine(),
                        "cpus": os.cpu_count(), **machine_record()}}
