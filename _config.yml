# Jupyter Book 1.x configuration. Build: `make book` (jupyter-book build . -W -n --keep-going).
title: "Rotations in Robotics: An Executable Textbook"
author: The Rotations in Robotics authors
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [_build, .venv, .venv-lab, "**/.ipynb_checkpoints", README.md, exercises, solutions, tests, lib, bench, _mathjax, _ext, artifacts]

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

latex:
  latex_documents:
    targetname: rotations-in-robotics.tex

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  colab_url: ""
  thebe: false

sphinx:
  # The book's own extensions, in _ext/: notebook_download adds the ".ipynb" entry to each
  # chapter's download menu; exercise_downloads points the exercises offered for download at the
  # book they came from; parallel_execution runs the notebooks to execute one per core;
  # bibliography labels the reference list as the text cites; latex_book, latex_proofs and
  # animation_stills shape the PDF edition; pdf_download puts the PDF in every download menu;
  # html_accessibility mends what the theme misses for screen readers, keyboards and zoom;
  # booktie.sphinx (the booktie package) ties each chapter's displayed equations to its checks
  # again in every build, reading them with the book's notation (booktie_notation).
  local_extensions:
    notebook_download: _ext
    exercise_downloads: _ext
    parallel_execution: _ext
    bibliography: _ext
    latex_book: _ext
    latex_proofs: _ext
    animation_stills: _ext
    pdf_download: _ext
    html_accessibility: _ext
  config:
    # The whole list (this key replaces Jupyter Book's default one): the default extensions
    # less sphinx_thebe, which points every page at a CDN, plus the book's own.
    booktie_notation: rotations_book.notation
    # the ledger page's mutation figures, which tests/book/test_tie_mutations.py measures and writes
    booktie_mutation_figures: tests/book/tie_mutation_figures.json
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
      - exercise_downloads
      - parallel_execution
      - booktie.sphinx
      - sphinx.ext.autodoc
      - sphinx.ext.autosummary
      - sphinx.ext.napoleon
      - bibliography
      - latex_book
      - latex_proofs
      - animation_stills
      - pdf_download
      - html_accessibility
    # Offline math: MathJax 3 from the built book. `make book` copies it into _mathjax/ (from the
    # django-static-mathjax package), which Sphinx copies to the root of the HTML; a relative
    # mathjax_path is taken relative to _static/, hence the "../".
    html_extra_path: [_mathjax]
    mathjax_path: ../mathjax/es5/tex-chtml.js
    # MathML for screen readers beside every typeset formula (MathJax's assistive MathML)
    mathjax3_config:
      options:
        menuOptions:
          settings:
            assistiveMml: true
    numfig: true
    math_numfig: true
    math_eqref_format: "({number})"
    bibtex_reference_style: author_year
    bibtex_default_style: author_year  # the list labelled as the text cites: _ext/bibliography.py
    nb_execution_show_tb: true
    # one output box for all the text a cell prints (stdout and stderr merged in order)
    nb_merge_streams: true
    # Markdown that a cell prints (the Notation page's list) is read as MyST, formulas included
    nb_render_markdown_format: myst
    suppress_warnings: []
    # The library page (library.md) is generated from the docstrings, written in the NumPy style
    autosummary_generate: false
    napoleon_google_docstring: false
    napoleon_use_param: false  # parameter types as plain text (array_like, shape (..., 3)), not cross-references
    napoleon_use_rtype: false
    add_module_names: false
    # The PDF edition (`make pdf`: jupyter-book build --builder pdflatex, XeLaTeX). Chapters are
    # not LaTeX parts and the book has its own table of contents (sphinx-jupyterbook-latex);
    # _ext/latex_book.py numbers them as the HTML does. bbm.sty stands in for the 500 MB
    # texlive-fonts-extra that jupyterBook.cls would need for it.
    jblatex_captions_to_parts: false
    jblatex_show_tocs: false
    latex_domain_indices: false
    # the library page's index entries go through makeindex (xindy is not in the TeX Live packages installed)
    latex_use_xindy: false
    latex_additional_files: [_ext/latex/bbm.sty, _ext/latex/rotationsbook.sty]
    latex_elements:
      papersize: a4paper
      pointsize: 11pt
      # one-sided, chapters on any page: no blank pages for a reader on a screen or tablet
      extraclassoptions: oneside,openany
      # DejaVu Sans Mono has the code's Unicode (ᵀ, θ, ω) that FreeMono lacks
      fontpkg: |
        \setmainfont{FreeSerif}[Extension=.otf, UprightFont=*, ItalicFont=*Italic, BoldFont=*Bold, BoldItalicFont=*BoldItalic]
        \setsansfont{FreeSans}[Extension=.otf, UprightFont=*, ItalicFont=*Oblique, BoldFont=*Bold, BoldItalicFont=*BoldOblique]
        \setmonofont{DejaVuSansMono}[Extension=.ttf, UprightFont=*, ItalicFont=*-Oblique, BoldFont=*-Bold, BoldItalicFont=*-BoldOblique, Scale=MatchLowercase]
      preamble: \usepackage{rotationsbook}
      # code in \footnotesize, so that a line of 88 characters (tests/book/test_reading.py) fits the page unwrapped
      fvset: \fvset{fontsize=\footnotesize}
