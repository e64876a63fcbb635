# The two commands: `make book` and `make test`. Both set up .venv first, from requirements.txt.
SHELL := /bin/bash
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
BIN := $(VENV)/bin
INSTALLED := $(VENV)/.installed
# A student's own install (`make lab`): requirements-student.txt only, and JupyterLab's news off
LAB_VENV := .venv-lab
LAB_BIN := $(LAB_VENV)/bin
LAB_INSTALLED := $(LAB_VENV)/.installed
# JupyterLab refuses to run as root without --allow-root
ALLOW_ROOT := $(shell test "$$(id -u)" -eq 0 && echo --allow-root)
# MathJax 3, served from the built book (html_extra_path in _config.yml): _mathjax/mathjax/es5/
MATHJAX := _mathjax/mathjax/es5/tex-chtml.js
# Debian's packages that `make test` installs when they are missing (apt-get, as root or through
# sudo, always --no-install-recommends): Chromium and its driver for the browser tests (tests/browser/);
# bubblewrap, libseccomp, capsh and setpriv for the grader's sandbox and its tests; TeX Live and
# fonts for the PDF edition (also `make book`, where it can install them); poppler for its tests;
# Node.js and npm (when there is no npm) to install the axe-core of the browser tests' accessibility audit
BROWSER_PACKAGES := chromium chromium-driver fonts-dejavu-core fonts-liberation
SANDBOX_PACKAGES := bubblewrap libcap2-bin libseccomp2 util-linux
LATEX_PACKAGES := texlive-latex-recommended texlive-latex-extra texlive-fonts-recommended texlive-xetex latexmk fonts-freefont-otf fonts-dejavu-core
POPPLER_PACKAGES := poppler-utils
NODE_PACKAGES := nodejs npm
# axe-core, pinned exactly by its lockfile, installed from the npm registry into tests/browser/axe/node_modules
AXE_PACKAGE := tests/browser/axe
AXE := $(AXE_PACKAGE)/node_modules/axe-core/axe.min.js
SUDO := $(shell test "$$(id -u)" -eq 0 || echo sudo)
# apt-get can install: it is there, and this is root or sudo asks no password
CAN_APT = command -v apt-get >/dev/null && { test "$$(id -u)" -eq 0 || sudo -n true 2>/dev/null; }
# $(call apt,PACKAGES,WHAT): install Debian packages, saying which and what for
apt = echo "make: installing Debian's $(1) (for $(2)), with apt-get --no-install-recommends" && \
  $(SUDO) apt-get update -q && $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $(1)
# XeLaTeX and latexmk on PATH, and the FreeFont the PDF is set in (fontconfig's or TeX Live's)
TEX_FOUND = command -v xelatex >/dev/null && command -v latexmk >/dev/null && \
  { fc-list 2>/dev/null | grep -q FreeSerif || kpsewhich FreeSerif.otf >/dev/null 2>&1; }
NO_TEX := the PDF edition needs XeLaTeX, latexmk and GNU FreeFont: install TeX Live \
  (Debian, Ubuntu, WSL: sudo apt-get install $(LATEX_PACKAGES); macOS: MacTeX), then run make pdf

.PHONY: setup lab-setup lab mathjax browser axe sandbox latex poppler pdf html book lint check test \
  test-fp test-pythons bench exercises clean

setup: $(INSTALLED)

$(INSTALLED): requirements.txt constraints.txt $(wildcard lib/*/pyproject.toml)
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip==26.3
	$(BIN)/python -m pip install --quiet -r requirements.txt
	touch $@

lab-setup: $(LAB_INSTALLED)

# The student's environment: requirements-student.txt, and the settings that turn JupyterLab's news off.
# rigidbody and grading are installed as copies (not editable), so their modules and public cases are
# prerequisites too; pip builds each in place, in lib/*/build/, removed first so that no stale module is copied in
$(LAB_INSTALLED): requirements-student.txt constraints.txt lib/rigidbody/pyproject.toml lib/grading/pyproject.toml \
  jupyterlab/overrides.json $(shell find lib/rigidbody lib/grading -name build -prune -o -type f \
  \( -name '*.py' -o -name '*.json' -o -path '*/templates/*' \) -print 2>/dev/null)
	test -x $(LAB_BIN)/python || $(PYTHON) -m venv $(LAB_VENV)
	$(LAB_BIN)/python -m pip install --quiet --upgrade pip==26.3
	rm -rf lib/*/build
	$(LAB_BIN)/python -m pip install --quiet -r requirements-student.txt
	mkdir -p $(LAB_VENV)/share/jupyter/lab/settings
	cp jupyterlab/overrides.json $(LAB_VENV)/share/jupyter/lab/settings/overrides.json
	touch $@

# JupyterLab on the exercises, in the student's environment
lab: lab-setup
	$(LAB_BIN)/jupyter lab $(ALLOW_ROOT) exercises/

mathjax: $(MATHJAX)

# copied over in place (never removed first), so that a build running meanwhile always finds it
$(MATHJAX): $(INSTALLED)
	@source="$$($(BIN)/python -c 'import mathjax, pathlib; print(pathlib.Path(mathjax.__file__).parent / "static/mathjax/es5")')" && \
	  test -f "$$source/tex-chtml.js" || { echo "make: no MathJax in $(VENV) (django-static-mathjax): run make setup" >&2; exit 1; }; \
	  mkdir -p _mathjax/mathjax/es5 && cp -r "$$source"/. _mathjax/mathjax/es5/
	test -f $@ && touch $@

browser:
	@test -x /usr/bin/chromium -a -x /usr/bin/chromedriver || { $(call apt,$(BROWSER_PACKAGES),the browser tests); }

axe: $(AXE)

# npm ci: exactly the lockfile's axe-core (its integrity checked), no install scripts run; again when the pin changes
$(AXE): $(AXE_PACKAGE)/package.json $(AXE_PACKAGE)/package-lock.json
	@command -v npm >/dev/null || { $(call apt,$(NODE_PACKAGES),the browser tests' axe-core); }
	npm ci --prefix $(AXE_PACKAGE) --ignore-scripts --no-audit --no-fund
	test -f $@ && touch $@

# The grader's sandbox: bubblewrap (namespaces), libseccomp (its seccomp filter); capsh (libcap2-bin)
# and setpriv (util-linux) let the tests grade as in a container and as an unprivileged user
sandbox:
	@{ test -x /usr/bin/bwrap -a -x /usr/sbin/capsh -a -x /usr/bin/setpriv && /sbin/ldconfig -p | grep -q libseccomp.so.2; } || \
	  { $(call apt,$(SANDBOX_PACKAGES),the grader's sandbox); }

# TeX for the PDF edition: found, or installed where apt-get can, or a clear error
latex:
	@if $(TEX_FOUND); then :; \
	elif $(CAN_APT); then $(call apt,$(LATEX_PACKAGES),the PDF edition); \
	else echo "make pdf: no XeLaTeX here, and no root or sudo to install it: $(NO_TEX)" >&2; exit 1; fi

poppler:
	@test -x /usr/bin/pdftotext -a -x /usr/bin/pdftoppm || { $(call apt,$(POPPLER_PACKAGES),the PDF edition's tests); }

# The PDF edition: _build/latex/rotations-in-robotics.pdf (executed notebooks shared with the HTML
# build; MathJax too, since the shared configuration names _mathjax/ as an HTML extra path)
pdf: setup mathjax latex
	$(BIN)/jupyter-book build . --builder pdflatex -W -n --keep-going
	@echo "PDF built: $(CURDIR)/_build/latex/rotations-in-robotics.pdf"

# The HTML edition alone; it offers the PDF (copied into _build/html) only if `make pdf` built one
html: setup mathjax
	$(BIN)/jupyter-book build . -W -n --keep-going
	@echo "HTML built: open $(CURDIR)/_build/html/index.html"

# Both editions: the PDF first, so that the HTML links and carries it. Without TeX, and with no way
# to install it (no root, no sudo), the HTML alone, and one line that says so.
book:
	@if $(TEX_FOUND) || $(CAN_APT); then $(MAKE) --no-print-directory pdf; \
	else echo "make book: PDF edition skipped: $(NO_TEX)"; fi
	@$(MAKE) --no-print-directory html

# ruff, pinned in requirements.txt, configured in ruff.toml
lint: setup
	$(BIN)/ruff check lib tests bench _ext conftest.py

# The fast tier alone (pytest -m unit; the tiers are conftest.py's TIERS): the library, the notation, the
# doctests; no book build and no system package, in under a minute
check: lint
	$(BIN)/python -m pytest -m unit -q

# Every tier, on every core (at most 4): pytest-xdist, the tests of a file on one worker, in order
TEST_WORKERS ?= $(shell n=$$(nproc 2>/dev/null || echo 2); test $$n -gt 4 && n=4; echo $$n)

# when this make started (seconds since the epoch): the tests' record gives make test's whole wall time
MAKE_STARTED := $(shell date +%s)

test: lint latex book browser axe poppler sandbox lab-setup
	MAKE_STARTED=$(MAKE_STARTED) $(BIN)/python -m pytest -n $(TEST_WORKERS) --dist loadfile --durations=10

# The numeric tests again under other floating-point environments (tests/fp_environments.py)
test-fp: setup
	$(BIN)/python -m tests.fp_environments $(PYTEST_ARGS)

# The pins installed and the library's tests run on other Pythons (tests/python_versions.py):
# every python3.11 to python3.14 on PATH, or PYTHONS="/path/to/python3.12 ..."
test-pythons: setup
	$(BIN)/python -m tests.python_versions $(PYTHONS)

# every benchmark, or those BENCH names (BENCH="bench_build bench_rigidbody"): their sections of bench/RESULTS.md
bench: setup mathjax latex poppler sandbox
	$(BIN)/python -m bench $(BENCH)

exercises: setup
	$(BIN)/python -m grading generate

clean:
	rm -rf _build _mathjax
