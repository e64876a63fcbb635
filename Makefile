# The two commands: `make book` and `make test`. Both set up .venv first, from requirements.txt.
SHELL := /bin/bash
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
BIN := $(VENV)/bin
INSTALLED := $(VENV)/.installed

.PHONY: setup book test bench exercises clean

setup: $(INSTALLED)

$(INSTALLED): requirements.txt constraints.txt lib/pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip==26.3
	$(BIN)/python -m pip install --quiet -r requirements.txt
	touch $@

book: setup
	$(BIN)/jupyter-book build . -W -n --keep-going
	@echo "Book built: open $(CURDIR)/_build/html/index.html"

test: book
	$(BIN)/python -m pytest

bench: setup
	$(BIN)/python -m bench

exercises: setup
	$(BIN)/python -m grading generate

clean:
	rm -rf _build
