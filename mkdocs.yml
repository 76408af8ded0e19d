# labkit's documentation site. From the repository's root:
#   pip install -e ".[docs]" && mkdocs build --strict -d /tmp/site    (or: mkdocs serve)
site_name: labkit
site_description: Run, record and analyse shared-autonomy human-robot-interaction user studies
docs_dir: docs
strict: true

# Python helpers of the site itself live in docs/ but are not pages.
exclude_docs: |
  *.py
  __pycache__/

theme:
  name: material
  features:
    - navigation.sections
    - navigation.indexes
    - navigation.top
    - content.code.copy
    - search.highlight
  palette:
    - scheme: default
      toggle:
        icon: material/brightness-7
        name: Dark mode
    - scheme: slate
      toggle:
        icon: material/brightness-4
        name: Light mode

# Every broken link, anchor or page left out of the nav is a warning, so --strict fails on it.
validation:
  nav:
    omitted_files: warn
    not_found: warn
    absolute_links: warn
  links:
    not_found: warn
    anchors: warn
    absolute_links: warn
    unrecognized_links: warn

markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.superfences
  - pymdownx.arithmatex:
      generic: true
  # Pages that show another folder's README include that file (docs/devices/, docs/reference/).
  - pymdownx.snippets:
      base_path: [!relative $config_dir]
      check_paths: true

extra_javascript:
  - javascripts/mathjax.js
  - https://unpkg.com/mathjax@3/es5/tex-mml-chtml.js

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: ["."]
          options:
            docstring_style: numpy
            # The docstrings' reST roles, math and tables as Markdown; each package's public
            # names listed, its re-exports rendered once (see docs/griffe_rst.py).
            extensions:
              - docs/griffe_rst.py:RestRoles
              - docs/griffe_rst.py:PublicNames
            preload_modules: [labkit]
            show_submodules: true
            filters: ["!^_"]
            members_order: source
            show_root_heading: true
            show_root_full_path: true
            show_source: false
            show_signature_annotations: true
            separate_signature: true
            merge_init_into_class: true
            heading_level: 2

nav:
  - Home: index.md
  - User guide:
      - Experimenter:
          - guide/experimenter.md
          - The participant's screen: guide/participant-screen.md
      - Analyst:
          - guide/analyst.md
          - Reproducing Mullen et al.: guide/reproduction.md
      - Study designer:
          - guide/designer.md
          - Your own study: your-own-study.md
          - Protocol calibration: guide/calibration.md
          - Fit of the original study: design/mullen2021-fit/fit.md
      - Plugins: plugins.md
      - Device builder:
          - guide/devices.md
          - Wristband firmware: devices/firmware/overview.md
          - Building the wristband: devices/firmware/HARDWARE.md
          - Wristband wire protocol: devices/firmware/PROTOCOL.md
          - AR headset: devices/headset.md
  - Reference:
      - Command line: reference/cli.md
      - Protocol files: reference/protocols.md
      - Data format: reference/data-format.md
      - API:
          - labkit.autonomy: reference/api/autonomy.md
          - labkit.protocol: reference/api/spec.md
          - labkit.study: reference/api/study.md
          - labkit.design: reference/api/design.md
          - labkit.sim: reference/api/sim.md
          - labkit.devices: reference/api/devices.md
          - labkit.feedback: reference/api/feedback.md
          - labkit.live: reference/api/live.md
          - labkit.record: reference/api/record.md
          - analysis: reference/api/analysis.md
  - Measurements: measurements.md
  - Numerics and reproducibility: numerics.md
  - Known limits: limits.md
  - Architecture: architecture.md
  - Development: development.md
  - Changelog: changelog.md
