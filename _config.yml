# Jupyter Book 1.x configuration. Build: `make book` (jupyter-book build . -W -n --keep-going).
title: "Rotations in Robotics: An Executable Textbook"
author: The Rotations Book authors
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [_build, .venv, "**/.ipynb_checkpoints", README.md, exercises, solutions, tests, lib, bench]

execute:
  execute_notebooks: cache
  raise_on_error: true
  timeout: 300
  exclude_patterns: []

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - deflist
    - dollarmath
    - html_image
    - substitution

bibtex_bibfiles:
  - references.bib

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  colab_url: ""
  thebe: false

sphinx:
  extra_extensions:
    - sphinx_proof
    - sphinx_exercise
    - sphinx_togglebutton
  config:
    numfig: true
    math_numfig: true
    math_eqref_format: "({number})"
    bibtex_reference_style: author_year
    nb_execution_show_tb: true
    suppress_warnings: []
