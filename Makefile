# Two commands do all the set-up: `make run` and `make test`.
BUILD ?= build
JOBS  ?= $(shell nproc)
OUT   ?= out/run
# A new build tree uses Ninja when the machine has it (scripts/install-deps.sh installs it):
# it starts a target's compiles before the libraries it links are done, where the Makefile
# generator waits for them, so both cores stay busy (issue 23 item 3). CMake takes the
# variable for new trees only: an existing tree keeps the generator it was made with.
ifneq ($(shell command -v ninja),)
export CMAKE_GENERATOR ?= Ninja
endif

.PHONY: deps configure build run test bench accuracy sanitize fuzz deb clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# only what the command needs (stereo-vp and the libraries it links): a fresh clone's first
# run does not wait for the tests, benchmarks, fuzz replay and Python module (issue 23 item 3)
run: configure
	@cmake --build $(BUILD) -j $(JOBS) --target stereo-vp
	@$(BUILD)/stereo-vp run --out $(OUT)
	@echo "results: $(OUT)/report.json, $(OUT)/disparity_*.png"

# one test more than there are cores: many tests wait on child processes, Slurm or a stopped
# process part of their time (scripts/sanitize.sh: CTEST_JOBS)
CTEST_JOBS ?= $(shell echo $$(( $(JOBS) + 1 )))
test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(CTEST_JOBS)

# the Debian package (CPack's DEB generator, cmake/Install.cmake): $(BUILD)/stereo-vp_VERSION_ARCH.deb,
# then `apt install ./$(BUILD)/stereo-vp_*.deb` (docs/install.md)
deb: build
	@cd $(BUILD) && cpack -G DEB >/dev/null
	@ls -1 $(BUILD)/stereo-vp_*.deb

# every benchmark executable (tests/bench/: svp_bench, svp_bench_golden, ...)
bench: build
	@for b in $(BUILD)/tests/bench/svp_bench*; do \
	  if [ -f "$$b" ] && [ -x "$$b" ]; then echo "== $$b"; "$$b" || exit 1; fi; \
	done
	@echo "== tests/bench/bench_pynq.py"; /usr/bin/python3 tests/bench/bench_pynq.py $(BUILD)/stereo-vp

accuracy: build
	@bash scripts/accuracy.sh

# ASan+UBSan over the whole suite, TSan over the threaded tests (build-asan/, build-tsan/, clang 14)
sanitize:
	@bash scripts/install-deps.sh --sanitizers
	@JOBS=$(JOBS) bash scripts/sanitize.sh

# every libFuzzer target for FUZZ_SECONDS (default 30) each, in build-asan/
fuzz:
	@bash scripts/install-deps.sh --sanitizers
	@JOBS=$(JOBS) bash scripts/fuzz.sh

clean:
	@rm -rf $(BUILD) build-asan build-tsan
