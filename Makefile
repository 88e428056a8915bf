# The two README commands: `make run` (main job on bundled data) and `make test`.
# `make run` builds only the executable it runs; `make build` and `make test` build
# everything (libraries, tests, benchmarks).
BUILD ?= build
JOBS ?= $(shell nproc)
# WERROR=1: compiler warnings are errors (-DBORESIGHT_WERROR=ON; CI sets it).
WERROR ?= 0
CMAKE_FLAGS = -DBORESIGHT_WERROR=$(if $(filter 1,$(WERROR)),ON,OFF)

.PHONY: deps configure build build-tool run test test-sanitize clean

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

build-tool: configure
	@cmake --build $(BUILD) -j $(JOBS) --target boresight

run: build-tool
	@scripts/run-main.sh $(BUILD)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The unit tests again under AddressSanitizer and UndefinedBehaviorSanitizer (CI runs it).
test-sanitize: deps
	@cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo $(CMAKE_FLAGS) \
	  -DBORESIGHT_SANITIZE=address,undefined -DBORESIGHT_BUILD_BENCH=OFF >/dev/null
	@cmake --build build-sanitize -j $(JOBS)
	@cd build-sanitize && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD) build-sanitize
