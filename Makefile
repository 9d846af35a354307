# The two commands of the README: `make demo` and `make test`.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
FUZZ_SECONDS ?= 60
FUZZ_BUILD_DIR ?= build-fuzz

.PHONY: deps build demo test suite fuzz clean

deps:
	@./scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	@$(BUILD_DIR)/dynobs demo --out out/demo

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

suite: build
	@./scripts/render-suite.sh out/suite $(BUILD_DIR)/dynobs

# Every libFuzzer harness of fuzz/ for FUZZ_SECONDS each (fuzz/README.md).
fuzz: deps
	@./scripts/fuzz.sh $(FUZZ_SECONDS) $(FUZZ_BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR) $(FUZZ_BUILD_DIR) out
