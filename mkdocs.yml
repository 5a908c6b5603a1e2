site_name: ragnnarok-bench
site_description: A radar localization and SLAM benchmarking suite around RaGNNarok
docs_dir: docs
site_dir: build/site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
hooks:
  - docs/hooks.py
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            show_source: false
            show_root_heading: true
            members_order: source
            docstring_style: google
            show_if_no_docstring: false
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
validation:
  links:
    not_found: warn
    absolute_links: warn
    unrecognized_links: warn
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Using the suite:
      - Command line: cli.md
      - Benchmark matrices: matrices.md
      - Data model and frames: data-model.md
      - The simulator: simulator.md
      - Your own floor plans: custom-environments.md
      - Real radar: real-radar.md
      - Reliability: reliability.md
  - Components:
      - Front ends: frontends.md
      - Back ends: backends.md
      - Pose-graph SLAM: slam.md
      - Localization protocols: protocols.md
      - Deep-learning baselines: baselines.md
      - Extending the suite: extending.md
  - Results:
      - Results: results.md
      - Statistics: statistics.md
      - Generalisation: generalisation.md
  - Decision records:
      - decisions/index.md
      - decisions/0001-one-thread-per-worker.md
      - decisions/0002-slam-loop-search-every-second-keyframe.md
      - decisions/0003-slam-revisit-factors.md
      - decisions/0004-slam-scan-factors-known-inliers.md
      - decisions/0005-slam-correlative-window.md
      - decisions/0006-reference-map-slam-settings.md
      - decisions/0007-trial-level-inference.md
      - decisions/0008-results-folder-lock-and-staging.md
      - decisions/0009-self-verifying-cache-entries.md
      - decisions/0010-reference-map-quality.md
      - decisions/0011-procedural-floor-plans.md
      - decisions/0012-reference-maps-use-the-real-log-slam.md
      - decisions/0013-runs-write-to-a-workdir.md
      - decisions/0014-label-free-metrics.md
      - decisions/0015-radcloud-full-training-split.md
      - decisions/0016-slam-defaults.md
      - decisions/0017-compiled-paths-prove-themselves.md
      - decisions/0018-baselines-on-onnx-runtime.md
      - decisions/0019-slam-scan-factors-gnc-unknowns.md
      - decisions/0020-slam-one-scan-factor-start.md
      - decisions/0021-radar-ego-velocity-and-imu-reference.md
      - decisions/0022-reproduction-across-machines.md
  - History:
      - SLAM notebook: history/slam-notebook.md
  - API reference:
      - api/index.md
      - api/runner.md
      - api/frontends.md
      - api/backends.md
      - api/metrics.md
      - api/statistics.md
