# Two commands for a new user (see README):  make demo   and   make test
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: install demo test model clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -e ".[test,bench]"
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(BIN)/lfo demo

test: $(STAMP)
	$(BIN)/python -m pytest

# The shipped default model (lfo/models/default.pt): render the ycb set, train on it.
model: $(STAMP)
	$(BIN)/lfo synth --set ycb --per-pair 60 --size 128 --seed 0 --out data/ycb_128px_60 --quiet
	$(BIN)/lfo train data/ycb_128px_60/manifest.csv -o lfo/models/default.pt --size 128 --seed 0 --threads 2 --half

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .hypothesis
