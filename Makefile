# The two commands of the README, and the steps they are made of.
#   make demo   installs what is missing, builds, runs the main job on the built-in scene
#   make test   installs what is missing, builds, runs every test
#   make sanitize  the suite again in build-sanitize, under ASan + UBSan + LSan (CI runs it)
BUILD ?= build
BUILD_TYPE ?= Release
# Debian's interpreter: the one the Debian packages (numpy, moderngl, glad) belong to.
PYTHON ?= /usr/bin/python3
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: all deps configure build test demo install clean sanitize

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
# spot, a point and a rect area light (arealight and pcss handle only area lights), four
# views, against the ray-traced reference (minutes).
demo: build
	@$(BUILD)/bin/antumbra-bench --views 4 --light directional --light spot --light point \
	    --light rect

# ASan + UBSan (any finding aborts its test) and LSan with Mesa/llvmpipe suppressed; the
# Python test preloads the runtimes (bindings/python/CMakeLists.txt). docs/reliability.md.
SANITIZE_BUILD ?= build-sanitize
SANITIZER_ENV = ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1:detect_stack_use_after_return=0 \
    LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizers/lsan.supp:print_suppressions=0 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Every test of the sanitizer build runs (python.wheel is not in it: it builds its own wheel
# without sanitizers). SANITIZE_EXCLUDE='REGEX' leaves tests out, e.g. while one is fixed.
SANITIZE_EXCLUDE ?=
sanitize: deps
	@cmake -S . -B $(SANITIZE_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Sanitize -DANTUMBRA_SANITIZE=ON \
	    -DPython3_EXECUTABLE=$(PYTHON) >/dev/null
	@cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	@$(SANITIZER_ENV) ctest --test-dir $(SANITIZE_BUILD) --output-on-failure $(if $(SANITIZE_EXCLUDE),-E '$(SANITIZE_EXCLUDE)')

install: build
	@cmake --install $(BUILD)

clean:
	rm -rf $(BUILD)
