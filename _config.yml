# Jupyter Book 1.x configuration of the EE3002 part 2 course book.
# Build: ./dev build   (jupyter-book build -W -n --keep-going .)
title: "EE3002 Part 2: Dynamic models of physical systems"
author: EE3002 course team
copyright: "2026"
only_build_toc_files: true
exclude_patterns:
  - .venv
  - _build
  - node_modules
  - README.md
  - benchmarks
  - tests
  - "**/.ipynb_checkpoints"
  - .pytest_cache
  - .hypothesis
  - test-artifacts

execute:
  # Notebooks are stored without outputs; the build runs them, caching the
  # results in _build/.jupyter_cache so that an unchanged book rebuilds fast.
  execute_notebooks: cache
  timeout: 300
  # A cell error fails the build.
  allow_errors: false
  stderr_output: error

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - dollarmath
    - deflist

html:
  favicon: book/_static/favicon.svg   # a site icon (no favicon.ico 404 on every page)
  use_download_button: true    # the .ipynb of every notebook page
  use_repository_button: false
  use_issues_button: false
  home_page_in_navbar: true

# Launch buttons, ready to switch on: set repository.url and one of the URLs.
# The in-page explorers need none of them.
repository:
  url: ""
  path_to_book: ""
  branch: main
launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: ""
  jupyterhub_url: ""
  colab_url: ""
  thebe: false


sphinx:
  extra_extensions:
    - sphinx_exercise
  local_extensions:
    ee3002_book: book/_ext
    ee3002_figures: book/_ext   # a figure's alt text from its SVG <title>
  config:
    html_static_path: ["book/_static"]
    # Template overrides: lighter <head> scripts, an accessible search button.
    templates_path: ["book/_templates"]
    # Maths is typeset at build time as MathML by Temml in node (book/_ext/ee3002_book.py),
    # which also removes the MathJax script tag Sphinx writes; the site serves its
    # maths font (STIX Two Math, cut to the book's characters) from _static.
    mathjax_path: mathjax/tex-chtml.js
    # No widget JavaScript from a CDN: explorers carry their own in-page
    # runtime in their text/html output, which the book prefers over the
    # kernel-backed widget view.
    nb_ipywidgets_js: {}
    nb_mime_priority_overrides:
      - ["html", "application/vnd.jupyter.widget-view+json", null]
      - ["html", "application/vnd.jupyter.widget-state+json", null]
    suppress_warnings: []
    html_show_sourcelink: false
