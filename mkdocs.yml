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
exclude_docs: |
  hooks.py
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
  - Decision records: decisions/index.md
  - History:
      - SLAM notebook: history/slam-notebook.md
  - API reference:
      - api/index.md
      - api/runner.md
      - api/frontends.md
      - api/backends.md
      - api/metrics.md
      - api/statistics.md
