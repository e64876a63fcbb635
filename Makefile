# The two commands: `make book` and `make test`. Both set up .venv first, from requirements.txt.
SHELL := /bin/bash
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
BIN := $(VENV)/bin
INSTALLED := $(VENV)/.installed
# MathJax 3, served from the built book (html_extra_path in _config.yml): _mathjax/mathjax/es5/
MATHJAX := _mathjax/mathjax/es5/tex-chtml.js
# Debian's Chromium and its driver, for the browser tests (tests/browser/)
CHROMIUM := /usr/bin/chromium /usr/bin/chromedriver
# Debian's TeX Live (XeLaTeX, latexmk) and fonts for the PDF edition; poppler-utils for its tests
LATEX_PACKAGES := texlive-latex-recommended texlive-latex-extra texlive-fonts-recommended texlive-xetex latexmk fonts-freefont-otf
SUDO := $(shell test "$$(id -u)" -eq 0 || echo sudo)

.PHONY: setup mathjax browser sandbox latex poppler pdf html book lint test bench exercises clean

setup: $(INSTALLED)

$(INSTALLED): requirements.txt constraints.txt lib/pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip==26.3
	$(BIN)/python -m pip install --quiet -r requirements.txt
	touch $@

mathjax: $(MATHJAX)

# copied over in place (never removed first), so that a build running meanwhile always finds it
$(MATHJAX): $(INSTALLED)
	mkdir -p _mathjax/mathjax/es5
	cp -r "$$($(BIN)/python -c 'import mathjax, pathlib; print(pathlib.Path(mathjax.__file__).parent / "static/mathjax/es5")')"/. _mathjax/mathjax/es5/
	test -f $@ && touch $@

browser:
	@test -x /usr/bin/chromium -a -x /usr/bin/chromedriver || { \
	  $(SUDO) apt-get update && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium chromium-driver fonts-dejavu-core; }

# The grader's sandbox: bubblewrap (namespaces), libseccomp (its seccomp filter); capsh (libcap2-bin)
# and setpriv (util-linux) let the tests grade as in a container and as an unprivileged user
sandbox:
	@{ test -x /usr/bin/bwrap -a -x /usr/sbin/capsh -a -x /usr/bin/setpriv && /sbin/ldconfig -p | grep -q libseccomp.so.2; } || { \
	  $(SUDO) apt-get update && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -q bubblewrap libcap2-bin libseccomp2 util-linux; }

latex:
	@test -x /usr/bin/xelatex -a -x /usr/bin/latexmk -a -f /usr/share/fonts/opentype/freefont/FreeSerif.otf || { \
	  $(SUDO) apt-get update && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $(LATEX_PACKAGES); }

poppler:
	@test -x /usr/bin/pdftotext -a -x /usr/bin/pdftoppm || { \
	  $(SUDO) apt-get update && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends poppler-utils; }

# The PDF edition: _build/latex/rotations-in-robotics.pdf (executed notebooks shared with the HTML
# build; MathJax too, since the shared configuration names _mathjax/ as an HTML extra path)
pdf: setup mathjax latex
	$(BIN)/jupyter-book build . --builder pdflatex -W -n --keep-going
	@echo "PDF built: $(CURDIR)/_build/latex/rotations-in-robotics.pdf"

# The HTML edition alone; it offers the PDF (copied into _build/html) only if `make pdf` built one
html: setup mathjax
	$(BIN)/jupyter-book build . -W -n --keep-going
	@echo "HTML built: open $(CURDIR)/_build/html/index.html"

# Both editions: the PDF first, so that the HTML links and carries it
book: pdf
	$(MAKE) --no-print-directory html

# ruff, pinned in requirements.txt, configured in ruff.toml
lint: setup
	$(BIN)/ruff check lib tests bench _ext conftest.py

test: lint book browser poppler sandbox
	$(BIN)/python -m pytest

bench: setup mathjax latex sandbox
	$(BIN)/python -m bench

exercises: setup
	$(BIN)/python -m grading generate

clean:
	rm -rf _build _mathjax
