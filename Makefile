# The two entry points of the README. Both install what is missing (scripts/setup.sh), then build.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: setup build test demo clean bench

setup:
	bash scripts/setup.sh

build: setup
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

demo: build
	$(BUILD)/tandem rollout --scenario configs/scenarios/boxes.yaml --out out/demo
	$(BUILD)/tandem terrain --out out/demo/terrain

bench: build
	$(BUILD)/tandem bench env

clean:
	rm -rf $(BUILD)
