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

# The shipped policy on the paper's three scenarios (100 trials of 70 s each), the table beside the paper's,
# the Boxes trajectory figure, one recorded rollout and the curriculum terrain.
demo: build
	$(BUILD)/tandem report --policy models/ppo_centralized.pt --mappo models/mappo.pt --trials 100 --no-generalization --out out/demo
	$(BUILD)/tandem rollout --method ppo --policy models/ppo_centralized.pt --scenario configs/scenarios/boxes.yaml --out out/demo/rollout
	$(BUILD)/tandem terrain --out out/demo/terrain
	cat out/demo/report.md

bench: build
	$(BUILD)/tandem bench env

clean:
	rm -rf $(BUILD)
