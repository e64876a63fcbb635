# Jupyter Book 1.x configuration. Build: `make book` (jupyter-book build . -W -n --keep-going).
title: "Rotations in Robotics: An Executable Textbook"
author: The Rotations Book authors
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [_build, .venv, "**/.ipynb_checkpoints", README.md, exercises, solutions, tests, lib, bench, _mathjax, _ext, artifacts]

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
  # The book's own extensions, in _ext/: notebook_download adds the ".ipynb" entry to each
  # chapter's download menu; parallel_execution runs the notebooks to execute one per core;
  # tied_equations ties each chapter's displayed equations to its checks again in every build.
  local_extensions:
    notebook_download: _ext
    parallel_execution: _ext
    tied_equations: _ext
  config:
    # The whole list (this key replaces Jupyter Book's default one): the default extensions
    # less sphinx_thebe, which points every page at a CDN, plus the book's own.
    extensions:
      - sphinx_togglebutton
      - sphinx_copybutton
      - myst_nb
      - jupyter_book
      - sphinx_comments
      - sphinx_external_toc
      - sphinx_design
      - sphinx_book_theme
      - sphinx_proof
      - sphinx_exercise
      - sphinxcontrib.bibtex
      - notebook_download
      - parallel_execution
      - tied_equations
      - sphinx.ext.autodoc
      - sphinx.ext.autosummary
      - sphinx.ext.napoleon
    # Offline math: MathJax 3 from the built book. `make book` copies it into _mathjax/ (from the
    # django-static-mathjax package), which Sphinx copies to the root of the HTML; a relative
    # mathjax_path is taken relative to _static/, hence the "../".
    html_extra_path: [_mathjax]
    mathjax_path: ../mathjax/es5/tex-chtml.js
    numfig: true
    math_numfig: true
    math_eqref_format: "({number})"
    bibtex_reference_style: author_year
    nb_execution_show_tb: true
    # one output box for all the text a cell prints (stdout and stderr merged in order)
    nb_merge_streams: true
    suppress_warnings: []
    # The library page (library.md) is generated from the docstrings, written in the NumPy style
    autosummary_generate: false
    napoleon_google_docstring: false
    napoleon_use_param: false  # parameter types as plain text (array_like, shape (..., 3)), not cross-references
    napoleon_use_rtype: false
    add_module_names: false
