# Two commands do all set-up: `make demo` (install, plan the shipped example) and `make test`.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test lint bench fuzz clean bench-skeleton bench-wind bench-scaling bench-peers

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[dev]'
	touch $(STAMP)

demo: $(STAMP)
	mkdir -p out
	$(BIN)/boustro plan examples/field_with_zones.geojson -o out/field_with_zones.plan.geojson \
		-o out/field_with_zones.png --spacing 10 --margin 5

test: $(STAMP)
	$(BIN)/ruff check src tests bench
	$(BIN)/python -m pytest -n 2 tests

lint: $(STAMP)
	$(BIN)/ruff check src tests bench

bench: $(STAMP)
	$(BIN)/python bench/plan.py

clean:
	rm -rf $(VENV) out .pytest_cache .ruff_cache .hypothesis

fuzz: $(STAMP)
	$(BIN)/python bench/fuzz.py --examples 10000

bench-skeleton: $(STAMP)
	$(BIN)/python bench/skeleton.py

bench-wind: $(STAMP)
	$(BIN)/python bench/wind.py

bench-scaling: $(STAMP)
	$(BIN)/python bench/scaling.py

bench-peers: $(STAMP)
	$(BIN)/python bench/peers.py
