# Two commands for a new user (see README):  make demo   and   make test
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: install demo test fuzz model calibrate clean

# An editable install leaves the project's modules uncompiled: compileall compiles them as a
# regular install does (Python still recompiles any that change), so that start-up does not
# depend on PYTHONDONTWRITEBYTECODE.
$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -e ".[test,bench]"
	$(BIN)/python -m compileall -q lfo lfo_base robots grasp_map
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(BIN)/lfo demo

# Lint (ruff), the layer contracts (import-linter, in pyproject.toml), then the test suite.
test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/lint-imports
	$(BIN)/python -m pytest

# The fuzz run: 10,000 generated cases per property of tests/test_fuzz.py, fresh random seeds.
FUZZ_EXAMPLES ?= 10000
fuzz: $(STAMP)
	FUZZ_EXAMPLES=$(FUZZ_EXAMPLES) HYPOTHESIS_PROFILE=fuzz $(BIN)/python -m pytest tests/test_fuzz.py --hypothesis-show-statistics -q

# The shipped default model (lfo/models/default.pt and its ONNX export default.onnx): render the
# ycb set and the randomised ycb-varied set, train on both with random convolutions (the
# restyled images make validation noisier: six epochs of patience), calibrate, export.
model: $(STAMP)
	$(BIN)/lfo synth --set ycb --per-pair 60 --size 128 --seed 0 --out data/ycb_128px_60 --quiet
	$(BIN)/lfo synth --set ycb-varied --per-pair 30 --size 128 --seed 0 --out data/ycb-varied_128px_30 --quiet
	$(BIN)/lfo train data/ycb_128px_60/manifest.csv data/ycb-varied_128px_30/manifest.csv \
		-o lfo/models/default.pt --size 128 --seed 0 --threads 2 --half --augment randconv --patience 6
	$(MAKE) calibrate

# Its calibration (three minutes): temperature and out-of-distribution threshold on held-out
# renders (ycb-mimic and ycb-varied, seed 12), feature statistics on the two training looks,
# the left/right head, and the no-hand head on renders of the randomised scenes without the
# hand (seeds 50 and 51); then the ONNX export.
calibrate: $(STAMP)
	$(BIN)/lfo synth --set ycb --per-pair 60 --size 128 --seed 0 --out data/ycb_128px_60 --quiet
	$(BIN)/lfo synth --set ycb-varied --per-pair 30 --size 128 --seed 0 --out data/ycb-varied_128px_30 --quiet
	$(BIN)/lfo synth --set ycb-mimic --per-pair 12 --size 128 --seed 12 --out data/ycb-mimic_128px_12 --quiet
	$(BIN)/lfo synth --set ycb-varied --per-pair 12 --size 128 --seed 12 --out data/ycb-varied_128px_12 --quiet
	$(BIN)/lfo synth --set no-hand --per-pair 8 --size 128 --seed 50 --out data/no-hand_128px_8 --quiet
	$(BIN)/lfo synth --set no-hand-empty --per-pair 8 --size 128 --seed 51 --out data/no-hand-empty_128px_8 --quiet
	$(BIN)/lfo calibrate lfo/models/default.pt --fit data/ycb_128px_60/manifest.csv data/ycb-varied_128px_30/manifest.csv \
		--heldout data/ycb-mimic_128px_12/manifest.csv data/ycb-varied_128px_12/manifest.csv \
		--no-hand data/no-hand_128px_8/manifest.csv data/no-hand-empty_128px_8/manifest.csv --threads 2 --quiet
	$(BIN)/lfo onnx lfo/models/default.pt -o lfo/models/default.onnx

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .hypothesis
