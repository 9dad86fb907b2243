# Two commands do all the set-up: `make run` and `make test`.
BUILD ?= build
JOBS  ?= $(shell nproc)
OUT   ?= out/run

.PHONY: deps configure build run test bench accuracy clean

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

# every benchmark executable (tests/bench/: svp_bench, svp_bench_golden, ...)
bench: build
	@for b in $(BUILD)/tests/bench/svp_bench*; do \
	  if [ -f "$$b" ] && [ -x "$$b" ]; then echo "== $$b"; "$$b" || exit 1; fi; \
	done

accuracy: build
	@bash scripts/accuracy.sh

clean:
	@rm -rf $(BUILD)
