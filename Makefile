# The two commands a newcomer needs: `make run` and `make test`.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
# make run installs the package alone; make test adds its extras and the test group.
RUN_STAMP := $(VENV)/.installed-run
TEST_STAMP := $(VENV)/.installed-test
# The suites run on every core (pytest-xdist); `make test WORKERS=0` runs them in one process.
WORKERS ?= auto

.PHONY: run test test-slow app bench clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade 'pip>=25.1'  # 25.1 reads [dependency-groups]

$(RUN_STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/pip install --quiet -e .
	touch $@

$(TEST_STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/pip install --quiet -e '.[postgres,serve,dask,lsp,symbolic]' --group test
	touch $@ $(RUN_STAMP)

run: $(RUN_STAMP)  ## the main job: check the bundled specs, compare automata, plan scenario 1
	$(BIN)/hltl check samples/specs/*.hltl
	$(BIN)/hltl compare samples/specs/scenario1.hltl
	$(BIN)/hltl plan samples/scenarios/scenario1.yaml --robots 6 --seed 1

app: $(RUN_STAMP)  ## the terminal app
	$(BIN)/hltl-tui

test: $(TEST_STAMP)  ## the test suite, the docstrings' examples included (the long runs are in test-slow)
	$(BIN)/python -m pytest -m "not slow" -n $(WORKERS) --dist worksteal --durations=10

test-slow: $(TEST_STAMP)  ## long runs: load and crash tests, big flat automata sizes, MONA on big formulas
	$(BIN)/python -m pytest -m slow -n $(WORKERS) --dist loadgroup  # the big automata share one worker: memory

bench: $(RUN_STAMP)
	$(BIN)/hltl bench automata
	$(BIN)/hltl bench plan

clean:
	rm -rf $(VENV) build *.egg-info
