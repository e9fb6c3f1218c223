# The two commands of the README: `make run` and `make test`. Both set up what they need.
BUILD ?= build
MESON_OPTIONS ?= -Dwerror=true

.PHONY: run test build deps bench viz clean format

deps:
	@scripts/install-deps

$(BUILD)/build.ninja:
	meson setup $(BUILD) $(MESON_OPTIONS)

build: deps $(BUILD)/build.ninja
	meson compile -C $(BUILD)

# Until the compositor exists the main job draws the warp of a demo bubble.
run: build
	$(BUILD)/warp/tools/warp-viz --demo kidney --out out/warp-viz

test: build
	meson test -C $(BUILD) --print-errorlogs

bench: build
	$(BUILD)/warp/tools/warp-bench --json

clean:
	rm -rf $(BUILD) out

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')
