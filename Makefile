# Shading Lab: `make run` (the main job, on the bundled teapot) and `make test` (the whole suite);
# `make test-paraview` (the ParaView plugin's tests) installs ParaView and Open MPI first.
# Both make .venv when it is missing or broken and install the project into it (tools/venv.sh);
# system packages come from tools/sysdeps.sh (apt-get as root or with sudo, else a list).
PY      ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
# Qt's xcb platform plugin and its libraries, Xvfb for the suite's display, and xdotool with a
# small window manager (openbox) for the end-to-end test of the window; a font with Hangul
# (fonts-nanum: Korean only, 10 MB to download, where fonts-noto-cjk is 57 MB) for Korean file
# names and the Korean window
SYSPKGS := xvfb libxcb-icccm4 libxcb-keysyms1 libxcb-image0 libxcb-render-util0 \
           libxcb-xinerama0 libxcb-shape0 libxcb-randr0 libxcb-xkb1 libxkbcommon-x11-0 libxcb-cursor0 \
           xdotool openbox fonts-nanum
# Chromium and its WebDriver, for the tests that drive the web page (shading-lab web) with Selenium
WEBPKGS := chromium chromium-driver

# ParaView with MPI (its own Python 3 and NumPy) and the MPI launcher, for make test-paraview;
# Debian's numba for ParaView's Python, so that the plugin tokenizes with the compiled engine
PVPKGS  := paraview openmpi-bin
PVNUMBA := python3-numba

.PHONY: lint typecheck run test test-fast test-paraview sysdeps venv teapot baselines screenshot charts bench fuzz clean

venv:
	@sh tools/venv.sh $(VENV) $(PY)

sysdeps:
	@sh tools/sysdeps.sh $(SYSPKGS) $(WEBPKGS)

# The window on the bundled teapot.  Without a display (or without Qt's libraries) shading-lab
# says so, writes build/teapot.png and prints the HW#21 report.
run: venv
	@sh tools/sysdeps.sh $(SYSPKGS) || echo "run: going on without them: the window may fall back to the headless render"
	@mkdir -p build
	$(BIN)/shading-lab -o build/teapot.png

lint: venv
	$(BIN)/python -m ruff check .

# mypy over meshio_course and shading_lab
typecheck: venv
	@sh tools/typecheck.sh $(BIN)/python

test: sysdeps venv lint typecheck
	$(BIN)/python -m pytest -q

# The inner loop: the suite without the tests marked slow (windows, child processes, builds).
test-fast: sysdeps venv lint
	$(BIN)/python -m pytest -q -m "not slow"

# The ParaView plugin and the shading state in ParaView: pvpython, pvbatch under mpiexec, the GUI.
test-paraview: sysdeps venv
	@sh tools/sysdeps.sh $(PVPKGS)
	@sh tools/sysdeps.sh $(PVNUMBA) || echo "test-paraview: without python3-numba the plugin tokenizes with NumPy \
	in ParaView's Python (about 5x slower); the test of the compiled engine is skipped" >&2
	$(BIN)/python -m pytest -q --paraview tests/paraview

# Regenerate resources/teapot.course (and its copy under the course's name, teapot.obj) from
# resources/newell_teapot.txt.
teapot: venv
	$(BIN)/python -m meshio_course.teapot resources/newell_teapot.txt resources/teapot.course
	cp resources/teapot.course resources/teapot.obj

# Regenerate the stored rendering baselines under tests/baselines/.
baselines: venv
	$(BIN)/python -m tools.make_baselines

# The README's screenshot of the window, and of the Korean window, taken under Xvfb.
screenshot: sysdeps venv
	$(BIN)/python -m tools.snapshot docs/window.png
	$(BIN)/python -m tools.snapshot --language ko docs/window_ko.png

# The measured charts and their tables under benchmarks/results/ (the normals study, with the
# installed peers; the render cost), and the lighting pictures of docs/lighting.md (each made by
# shading-lab render).
charts: venv
	$(BIN)/python -m benchmarks.study_normals --out benchmarks/results
	$(BIN)/python -m benchmarks.charts_render --out benchmarks/results
	$(BIN)/python -m tools.lighting_figures

# Every benchmark against its peers (the `bench` and `web` extras; Open3D needs libusb, the
# ParaView one ParaView and Open MPI, as for test-paraview).
bench: sysdeps venv
	@sh tools/sysdeps.sh libusb-1.0-0 $(PVPKGS)
	$(BIN)/python -m pip install -q -e '.[test,bench,web]'
	$(BIN)/python -m benchmarks.bench_reader
	$(BIN)/python -m benchmarks.bench_normals --md benchmarks/results/normals_benchmark.md
	$(BIN)/python -m benchmarks.bench_formats
	$(BIN)/python -m benchmarks.bench_bigfile
	$(BIN)/python -m benchmarks.bench_screenshot
	$(BIN)/python -m benchmarks.bench_batch
	$(BIN)/python -m benchmarks.bench_gui
	$(BIN)/python -m benchmarks.bench_window
	$(BIN)/python -m benchmarks.bench_lod
	$(BIN)/python -m benchmarks.bench_heavy
	$(BIN)/python -m benchmarks.bench_lights
	$(BIN)/python -m benchmarks.bench_web_slider
	$(BIN)/python -m benchmarks.bench_web_start
	$(BIN)/python -m benchmarks.bench_paraview

# The fuzz soak: 100,000 mutated course files and 10,000 of the other formats, each read in a
# supervised child process; exits non-zero on any exception but the clean error, crash or hang.
fuzz: venv
	$(BIN)/python -m tests.fuzz

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache
