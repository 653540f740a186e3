# The two commands of the README, and the steps they are made of.
#   make demo   installs what is missing, builds, runs the main job on the built-in scene
#   make test   installs what is missing, builds, runs every test
BUILD ?= build
BUILD_TYPE ?= Release
# Debian's interpreter: the one the Debian packages (numpy, moderngl, glad) belong to.
PYTHON ?= /usr/bin/python3
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: all deps configure build test demo install clean

all: build

deps:
	@scripts/install-deps

configure: deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) \
	    -DPython3_EXECUTABLE=$(PYTHON) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@ctest --test-dir $(BUILD) --output-on-failure

# The main job: every technique and setting on the built-in scene under a directional, a
# spot and a point light, four views, against the ray-traced reference (a few minutes).
demo: build
	@$(BUILD)/bin/antumbra-bench --views 4 --light directional --light spot --light point

install: build
	@cmake --install $(BUILD)

clean:
	rm -rf $(BUILD)
