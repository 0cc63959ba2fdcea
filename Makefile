# Two commands do all set-up: `make demo` (install, plan the shipped example) and `make test`.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test lint bench fuzz clean web-assets bench-skeleton bench-wind bench-scaling bench-peers \
	bench-noise bench-sorties bench-batch bench-speed bench-search bench-sitl bench-photos \
	bench-percell bench-web bench-fixedwing

LEAFLET := src/boustro/data/leaflet
# Leaflet-Geoman (MIT), the drawing and editing plugin of the interactive planner.
GEOMAN := src/boustro/data/geoman

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[dev]'
	touch $(STAMP)

# Leaflet (BSD-2-Clause) and Leaflet-Geoman (MIT) are part of the package, with their licence
# files, under src/boustro/data/ (every wheel and sdist carries them; nothing is fetched at
# install or run time). `make web-assets` replaces them with the versions named here, from the
# npm registry.
LEAFLET_VERSION := 1.9.4
GEOMAN_VERSION := 2.20.2

web-assets:
	tmp=$$(mktemp -d) && cd $$tmp && \
	  npm pack leaflet@$(LEAFLET_VERSION) @geoman-io/leaflet-geoman-free@$(GEOMAN_VERSION) \
	    --silent >/dev/null && \
	  mkdir l g && tar xzf leaflet-$(LEAFLET_VERSION).tgz -C l && \
	  tar xzf geoman-io-leaflet-geoman-free-$(GEOMAN_VERSION).tgz -C g && cd - >/dev/null && \
	  mkdir -p $(LEAFLET) $(GEOMAN) && \
	  cp $$tmp/l/package/dist/leaflet.js $$tmp/l/package/dist/leaflet.css \
	     $$tmp/l/package/LICENSE $(LEAFLET)/ && \
	  cp $$tmp/g/package/dist/leaflet-geoman.js $$tmp/g/package/dist/leaflet-geoman.css \
	     $$tmp/g/package/LICENSE $(GEOMAN)/ && \
	  echo "leaflet $(LEAFLET_VERSION)" > $(LEAFLET)/VERSION && \
	  echo "@geoman-io/leaflet-geoman-free $(GEOMAN_VERSION)" > $(GEOMAN)/VERSION && \
	  rm -rf $$tmp

demo: $(STAMP)
	mkdir -p out
	$(BIN)/boustro plan examples/field_with_zones.geojson -o out/field_with_zones.plan.geojson \
		-o out/field_with_zones.png --spacing 10 --margin 5

test: $(STAMP)
	$(BIN)/ruff check src tests bench
	@# Bytecode written once, so the command-line tests' subprocesses and the batch's workers
	@# do not each compile the package (PYTHONDONTWRITEBYTECODE may be set).
	$(BIN)/python -m compileall -q src
	@# Work stealing: a worker that runs out takes tests queued for the other, so the two
	@# finish together (measured: 68 s against 82 s with xdist's default split).
	$(BIN)/python -m pytest -n 2 --dist worksteal tests

lint: $(STAMP)
	$(BIN)/ruff check src tests bench

bench: $(STAMP)
	$(BIN)/python bench/plan.py
	$(BIN)/python bench/speed.py

clean:
	rm -rf $(VENV) out .pytest_cache .ruff_cache .hypothesis

fuzz: $(STAMP)
	$(BIN)/python bench/fuzz.py --examples 10000

# One target per benchmark script, alike on purpose (a deliberate mirror: `make bench-NAME`
# runs bench/NAME.py, and the README names each).
bench-skeleton: $(STAMP)
	$(BIN)/python bench/skeleton.py

bench-batch: $(STAMP)
	$(BIN)/python bench/batch.py

bench-sorties: $(STAMP)
	$(BIN)/python bench/sorties.py

bench-search: $(STAMP)
	$(BIN)/python bench/search.py

bench-wind: $(STAMP)
	$(BIN)/python bench/wind.py

bench-scaling: $(STAMP)
	$(BIN)/python bench/scaling.py

bench-peers: $(STAMP)
	$(BIN)/python bench/peers.py

bench-speed: $(STAMP)
	$(BIN)/python bench/speed.py

bench-sitl: $(STAMP)
	$(BIN)/python bench/sitl.py --markdown

bench-web: $(STAMP)
	$(BIN)/python bench/web.py

bench-percell: $(STAMP)
	$(BIN)/python bench/percell.py

bench-photos: $(STAMP)
	$(BIN)/python bench/photos.py

bench-fixedwing: $(STAMP)
	$(BIN)/python bench/fixedwing.py

bench-noise: $(STAMP)
	$(BIN)/python bench/noise.py --markdown
