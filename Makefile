# The two commands of the README: `make run` and `make test`. Both set up what they need.
BUILD ?= build
MESON_OPTIONS ?= -Dwerror=true

.PHONY: run test test-apps test-asan fuzz soak build deps bench bench-compositor bench-layout bench-sensing bench-vnc viz clean format

deps:
	@scripts/install-deps

$(BUILD)/build.ninja:
	meson setup $(BUILD) $(MESON_OPTIONS)

build: deps $(BUILD)/build.ninja
	meson compile -C $(BUILD)

# The main job: bubbles as a nested window, the DRM session, or headless with a demo scene
# (see scripts/run-bubbles). DURATION=N stops it after N seconds.
run: build
	BUILD=$(BUILD) scripts/run-bubbles

# The suites again in a build with ASan and UBSan (see scripts/test-asan for what runs).
test-asan: build
	BUILD=$(BUILD) BUILD_ASAN=$(BUILD)-asan scripts/test-asan

# SOAK_MINUTES (30) of operations and SOAK_CLIENTS (500) client lifetimes; memory and
# descriptors must stay flat (not in CI).
soak: build
	BUILD=$(BUILD) scripts/soak --json

# Every fuzz target for FUZZ_SECONDS (default 600) under libFuzzer, ASan and UBSan, in its own
# clang build; the seeds in fuzz/corpus are replayed by `make test` as well.
fuzz:
	BUILD_FUZZ=$(BUILD)-fuzz scripts/fuzz --json

viz: build
	$(BUILD)/warp/tools/warp-viz --demo kidney --out out/warp-viz

test: build
	meson test -C $(BUILD) --print-errorlogs --no-suite apps

# The apps probe (docs/apps.md): ordinary apps of Debian 12 started from bubbles, installed
# first.
test-apps: build
	@scripts/install-deps apps
	meson test -C $(BUILD) --print-errorlogs --suite apps

bench: build
	$(BUILD)/warp/tools/warp-bench --json

# The compositor's costs: the CPU painter alone, then the real compositor against sway.
bench-layout: build
	$(BUILD)/bench/layout-bench --json

bench-compositor: build
	$(BUILD)/bench/render-bench --json
	$(BUILD)/bench/render-bench --json --transform flipped-180
	BUILD=$(BUILD) scripts/bench-compositor --json

# The surface scanner and laser tracking on one core, a camera frame's way to the layout
# engine, and to an injected laser pointer event in the compositor.
bench-sensing: build
	$(BUILD)/bench/sensing-bench tests/sensing/scenes/clutter.json --lasers tests/sensing/scenes/laser-two.json --json
	BUILD=$(BUILD) scripts/bench-lasers --json

# A 1920x1080 remote desktop in a bubble: latency from the VNC server to the repaint.
bench-vnc: build
	BUILD=$(BUILD) scripts/bench-vnc --json

clean:
	rm -rf $(BUILD) out

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')
