# Two commands do all the set-up: `make run` and `make test`.
BUILD ?= build
JOBS  ?= $(shell nproc)
OUT   ?= out/run

.PHONY: deps configure build run test bench accuracy sanitize fuzz deb clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS) -- --no-print-directory

run: build
	@$(BUILD)/stereo-vp run --out $(OUT)
	@echo "results: $(OUT)/report.json, $(OUT)/disparity_*.png"

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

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
