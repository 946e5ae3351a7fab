# The documentation site: `./run docs` builds it into site/ (strict: every warning is an
# error). The API reference is generated at build time by docs/hooks/api_pages.py, which
# walks the packages; no module is listed by hand here.
site_name: origami_mj
site_description: Origami and compliant multistable mechanisms as MuJoCo simulations and Gymnasium environments
repo_name: origami_mj
docs_dir: docs
site_dir: site
strict: true

theme:
  name: material
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy
  palette:
    scheme: default

exclude_docs: |
  hooks/

hooks:
  - docs/hooks/api_pages.py

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            extensions:
              - docs/hooks/griffe_envs.py:EnvsUnderOrigami
            docstring_style: sphinx
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            members_order: source
            filters: ["!^_"]
            show_if_no_docstring: false
            heading_level: 1

markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.arithmatex:
      generic: true

# Internal links are checked offline: a link to a missing page or anchor, or an absolute
# link, is a warning, and strict mode makes it an error. The lab log (docs/lab-log.md, the
# unchanged history of the work) names files in code spans, not links, so it passes as it is.
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

nav:
  - Home: index.md
  - User guide:
      - The lattice model and units: guide/model.md
      - Accuracy presets: guide/accuracy.md
      - Divergence and bad input: guide/errors.md
      - Reservoir computing: guide/reservoir.md
      - Robots:
          - Kresling crawler: guide/robots/kresling-crawler.md
          - Compliant crawler: guide/robots/compliant-crawler.md
          - Miura crawler: guide/robots/miura-crawler.md
          - Quadruped: guide/robots/quadruped.md
          - Manipulator: guide/robots/manipulator.md
      - Environments: guide/envs.md
      - FOLD import and folding: guide/fold.md
      - Design optimisation and Ray: guide/optimize.md
      - Rendering: guide/rendering.md
  - Lab log: lab-log.md
  # "API reference" is appended by docs/hooks/api_pages.py, one page per public module
