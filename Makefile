# TaskAnim: `make demo` and `make test` work on a fresh Debian machine (as root, or with sudo).
# Each target first installs the Debian packages that are missing (only then apt-get runs).

BUILD      ?= build
SAN_BUILD  ?= build-sanitize
BENCH_BUILD ?= build-bench
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_ARGS ?=

DEB_PACKAGES := g++ cmake make pkg-config \
  libeigen3-dev liburdfdom-dev libfcl-dev libsimbody-dev libassimp-dev libyaml-cpp-dev \
  libgtest-dev libbenchmark-dev \
  libosmesa6-dev libavcodec-dev libavformat-dev libavutil-dev libfreetype-dev libpng-dev libjpeg-dev fonts-dejavu-core \
  ffmpeg libglpk-dev gnuplot-nox nlohmann-json3-dev libcli11-dev
# Only for `make bench`: the peer planner of the transit comparison.
BENCH_PACKAGES := libompl-dev

.PHONY: all deps build test test-unit test-sanitize demo bench sweep variants elbow-variants format clean

all: build

deps:
	@missing=""; \
	for p in $(DEB_PACKAGES) $(EXTRA_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  if [ "$$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi; \
	  $$SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -q --no-install-recommends $$missing; \
	fi

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# The whole suite: the Release build, then once more under AddressSanitizer + UBSan (the unit
# tests; the end-to-end planning tests, suites named *EndToEnd, run in the Release build only).
test: test-unit test-sanitize

test-unit: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

test-sanitize: deps
	cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTASKANIM_SANITIZE=ON $(CMAKE_ARGS)
	cmake --build $(SAN_BUILD) -j $(JOBS)
	cd $(SAN_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS) -E 'EndToEnd\.'

# The main job that exists today: plan the two-SCARA manipulation of thesis section 3.9 with
# regrasp minimisation, validate it and render it (top-view video and contact sheet); check the
# three-PUMA workcell and render it (still, orbit video, contact sheet); time the closed chain.
# (The task-script issue replaces this with a script rendered to renders/.)
DEMO_SCENE := assets/scenes/three_puma_box.yaml
demo: build
	@mkdir -p renders
	$(BUILD)/taskanim plan2d assets/scenes/scara_2d.yaml --min-regrasps -o renders/scara_2d.json --video renders/scara_2d.mp4 --sheet renders/scara_2d_sheet.png
	$(BUILD)/taskanim validate renders/scara_2d.json
	$(BUILD)/taskanim plan $(DEMO_SCENE) -o renders/three_puma_box_plan.json --seed 1 --video renders/three_puma_box_plan.mp4 --sheet renders/three_puma_box_plan_sheet.png
	$(BUILD)/taskanim validate renders/three_puma_box_plan.json
	$(BUILD)/taskanim check $(DEMO_SCENE)
	$(BUILD)/taskanim render $(DEMO_SCENE) -o renders/three_puma_box.png --size 1280x720
	$(BUILD)/taskanim render $(DEMO_SCENE) -o renders/three_puma_box_orbit.mp4 --orbit 10 --fps 30 --size 1280x720
	$(BUILD)/taskanim render $(DEMO_SCENE) -o renders/three_puma_box_sheet.png --orbit 10 --sheet 8 --columns 4
	$(BUILD)/taskanim topp assets/timing/closed_chain.yaml -o renders/closed_chain_timing.csv --plot renders/closed_chain_timing
	$(BUILD)/taskanim check assets/scenes/human_glasses.yaml
	$(BUILD)/taskanim plan assets/scenes/human_glasses.yaml -o renders/human_glasses_plan.json --seed 2 --video renders/human_glasses_plan.mp4 --sheet renders/human_glasses_plan_sheet.png
	$(BUILD)/taskanim validate renders/human_glasses_plan.json
	$(BUILD)/taskanim plan assets/scenes/human_chess_box.yaml -o renders/human_chess_box_plan.json --seed 1 --video renders/human_chess_box_plan.mp4 --sheet renders/human_chess_box_plan_sheet.png
	$(BUILD)/taskanim validate renders/human_chess_box_plan.json
	$(BUILD)/taskanim render assets/scenes/human_glasses.yaml -o renders/human_glasses.png --size 1280x720
	$(BUILD)/taskanim render assets/scenes/human_glasses.yaml --state goal -o renders/human_glasses_goal.png --size 1280x720
	$(BUILD)/taskanim render assets/scenes/human_robot_chess.yaml --state goal -o renders/human_robot_chess.png --size 1280x720
	$(BUILD)/taskanim reach --figure assets/figures/seated_human.urdf --arm right -o renders/reach_right.png
	$(BUILD)/taskanim hands --figure assets/figures/seated_human.urdf -o renders/hands.png
	$(BUILD)/taskanim grasps tests/data/scenes/human_mug.yaml --hand person.right -o renders/mug_grasps_right.png
	$(BUILD)/taskanim info assets/robots/ur5_description/urdf/ur5_gripper.urdf
	$(BUILD)/taskanim render assets/scenes/ur5_gripper.yaml -o renders/ur5_gripper_open.png --size 1280x720
	$(BUILD)/taskanim render assets/scenes/ur5_gripper.yaml --state goal --show both -o renders/ur5_gripper_closed.png --size 1280x720
	@echo "demo: renders/scara_2d.mp4, renders/scara_2d_sheet.png, renders/three_puma_box_plan.mp4, renders/three_puma_box_plan_sheet.png, renders/three_puma_box.png, renders/three_puma_box_orbit.mp4, renders/three_puma_box_sheet.png, renders/closed_chain_timing/, renders/human_glasses_plan.mp4, renders/human_chess_box_plan.mp4, renders/human_glasses.png, renders/human_glasses_goal.png, renders/human_robot_chess.png, renders/reach_right.png, renders/hands.png, renders/mug_grasps_right.png, renders/ur5_gripper_open.png, renders/ur5_gripper_closed.png"

bench:
	$(MAKE) deps EXTRA_PACKAGES="$(BENCH_PACKAGES)"
	cmake -S . -B $(BENCH_BUILD) -DCMAKE_BUILD_TYPE=Release -DBUILD_BENCHMARKS=ON -DBUILD_TESTING=OFF $(CMAKE_ARGS)
	cmake --build $(BENCH_BUILD) -j $(JOBS) --target taskanim_bench taskanim_topp_study taskanim_plan2d_study taskanim_plan3d_study
	-cmake --build $(BENCH_BUILD) -j $(JOBS) --target taskanim_transit_vs_ompl 2>/dev/null || echo "bench: OMPL (libompl-dev) not installed: no transit comparison"
	$(BENCH_BUILD)/benchmarks/taskanim_bench

# Every 3D example, seeds 1-10, planned and validated as a user would, without and with timing
# (a few minutes; not part of make test).
sweep: build
	scripts/plan3d_sweep.sh -b $(BUILD)/taskanim
	scripts/plan3d_sweep.sh -b $(BUILD)/taskanim -- --timing

# The planner on generated scenes (docs/benchmarks.md, "Generated variants"): 40 variants of
# each family (one hand, two hands, the Panda), seed 2, planned and validated as a user would
# (a person's scenes once, the robot's on seeds 1-3), tabulated (some tens of minutes; not part
# of make test). VARIANTS_N / VARIANTS_SEED / VARIANTS_DIR change the family size, seed, place.
VARIANTS_N    ?= 40
VARIANTS_SEED ?= 2
VARIANTS_DIR  ?= $(BUILD)/variants
variants: build
	scripts/make_variants.py $(VARIANTS_DIR) -n $(VARIANTS_N) --seed $(VARIANTS_SEED)
	scripts/variants_sweep.py $(VARIANTS_DIR) -b $(BUILD)/taskanim --table $(VARIANTS_DIR)/table.md

# Reaching into a box and between uprights (docs/benchmarks.md): the toy robot out of the open
# box and the mug onto the shelf, 10 seeded poses each, planned, validated and tabulated.
ELBOWS_DIR ?= $(BUILD)/elbow_variants
elbow-variants: build
	scripts/make_elbow_variants.py $(ELBOWS_DIR) -n 10 --seed 1
	scripts/variants_sweep.py $(ELBOWS_DIR) -b $(BUILD)/taskanim --table $(ELBOWS_DIR)/table.md

format:
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD) $(SAN_BUILD) $(BENCH_BUILD)
