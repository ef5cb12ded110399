# Shading Lab: `make run` (the main job, on the bundled teapot) and `make test` (the whole suite).
# Both create .venv when missing and install the project into it.
PY      ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
STAMP   := $(VENV)/.installed
SYSPKGS := xvfb libxcb-icccm4 libxcb-keysyms1 libxcb-image0 libxcb-render-util0 \
           libxcb-xinerama0 libxcb-shape0 libxcb-randr0 libxcb-xkb1 libxkbcommon-x11-0 libxcb-cursor0

.PHONY: run test sysdeps venv teapot baselines screenshot bench clean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e '.[test]'
	touch $(STAMP)

venv: $(STAMP)

# The Qt window's system libraries, installed only when one is missing.
sysdeps:
	@missing=""; for p in $(SYSPKGS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing system packages:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing >/dev/null; \
	fi

# With no display, shading-lab says so, writes build/teapot.png and prints the HW#21 report.
run: $(STAMP)
	@mkdir -p build
	$(BIN)/shading-lab resources/teapot.obj -o build/teapot.png

test: sysdeps $(STAMP)
	$(BIN)/python -m pytest -q

# Regenerate resources/teapot.obj from resources/newell_teapot.txt.
teapot: $(STAMP)
	$(BIN)/python -m meshio_course.teapot resources/newell_teapot.txt resources/teapot.obj

# Regenerate the stored rendering baselines under tests/baselines/.
baselines: $(STAMP)
	$(BIN)/python -m tests.make_baselines

# The README's screenshot of the window, taken under Xvfb.
screenshot: sysdeps $(STAMP)
	$(BIN)/python -m app.snapshot docs/window.png

# The benchmarks against their peers (the `bench` extra; Open3D needs libusb) and the charts.
bench: sysdeps $(STAMP)
	$(MAKE) --no-print-directory sysdeps SYSPKGS=libusb-1.0-0
	$(BIN)/python -m pip install -q -e '.[bench]'
	$(BIN)/python benchmarks/bench_reader.py
	$(BIN)/python benchmarks/bench_normals.py --md docs/normals_benchmark.md
	$(BIN)/course-mesh bench normals
	$(BIN)/python benchmarks/bench_screenshot.py
	$(BIN)/python benchmarks/bench_gui.py
	$(BIN)/python benchmarks/bench_lod.py
	$(BIN)/course-mesh bench render

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache
