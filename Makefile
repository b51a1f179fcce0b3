# The two commands a newcomer needs: `make run` and `make test`.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: run test test-slow app bench clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test]'
	touch $(STAMP)

run: $(STAMP)  ## the main job: check the bundled specs, compare automata, plan scenario 1
	$(BIN)/hltl check samples/specs/*.hltl
	$(BIN)/hltl compare samples/specs/scenario1.hltl
	$(BIN)/hltl plan samples/scenarios/scenario1.yaml --robots 6 --seed 1

app: $(STAMP)  ## the terminal app
	$(BIN)/hltl-tui

test: $(STAMP)  ## the whole test suite and the docstrings' examples (the long oracle runs are in test-slow)
	$(BIN)/python -m pytest -m "not slow"

test-slow: $(STAMP)  ## long runs: big flat automata sizes, MONA on big formulas
	$(BIN)/python -m pytest -m slow

bench: $(STAMP)
	$(BIN)/hltl bench automata
	$(BIN)/hltl bench plan

clean:
	rm -rf $(VENV) build *.egg-info
