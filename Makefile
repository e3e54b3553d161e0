# Thin wrapper around CMake/CTest. The two commands a newcomer needs: `make demo`, `make test`.
BUILD   ?= build
JOBS    ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: setup configure build demo test check asan fuzz fuzz-smoke clean assets goldens screenshots deb

setup:
	@tools/setup.sh

$(BUILD)/CMakeCache.txt:
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null

configure: $(BUILD)/CMakeCache.txt

# Incremental build into build/ (binary: build/bin/feedsim).
build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# Set-up, Release build, the default scene's summary, then the default headless meal
# (scripts/scenarios/default_meal.lua: 350 mL, about 10 minutes) with its summary; its report and
# key log go to build/ (`feedsim replay build/default_meal.keys --trace FILE` gives its trace).
demo: setup
	@$(MAKE) --no-print-directory build
	@$(BUILD)/bin/feedsim demo
	@echo
	@$(BUILD)/bin/feedsim run scripts/scenarios/default_meal.lua --report $(BUILD)/default_meal.json --keys-out $(BUILD)/default_meal.keys

# Set-up, build, every test through CTest.
test: setup
	@$(MAKE) --no-print-directory build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The fast tiers only (CTest labels unit and scenario, docs/testing.md): about 2 minutes after
# the build, without the default meal, the long cases, the viewer's and the install test.
check: setup
	@$(MAKE) --no-print-directory build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -L '^(unit|scenario)$$'

# A Debian package of what `cmake --install` installs, under /usr: $(BUILD)/feedsim_VERSION_ARCH.deb
# (`apt install ./$(BUILD)/feedsim_*.deb`; cmake/FeedsimPackage.cmake).
deb: build
	@cd $(BUILD) && cpack -G DEB
	@ls $(BUILD)/feedsim_*.deb

# The fast tiers (unit and scenario, as `make check`) under AddressSanitizer +
# UndefinedBehaviorSanitizer, in build-asan/ (docs/reliability.md §5; the meal tier would take hours).
asan: setup
	@$(MAKE) --no-print-directory build BUILD=build-asan CMAKE_FLAGS="-DFEEDSIM_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo"
	@cd build-asan && LSAN_OPTIONS=suppressions=$(CURDIR)/tests/fuzz/lsan.supp ctest --output-on-failure -j $(JOBS) -L '^(unit|scenario)$$'

# libFuzzer targets (clang, ASan + UBSan) in build-fuzz/, each run for FUZZ_TIME seconds from its
# seed corpus (tests/fuzz/corpus/TARGET/ and the project's own URDFs, scenes and scripts; new
# inputs kept in build-fuzz/corpus/TARGET/); a crash
# stops it and leaves build-fuzz/crash-TARGET-*: copy it into tests/fuzz/regressions/TARGET/,
# where fuzz_regressions_test replays it (docs/reliability.md).
FUZZ_TIME ?= 600
FUZZ_TARGETS ?= urdf scene keys lua
fuzz:
	@command -v clang++ >/dev/null || { echo "make fuzz: needs clang and libclang-rt-14-dev (apt-get install clang libclang-rt-14-dev)" >&2; exit 1; }
	@test -f build-fuzz/CMakeCache.txt || cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DFEEDSIM_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
	@cmake --build build-fuzz -j $(JOBS)
	@for t in $(FUZZ_TARGETS); do \
	  mkdir -p build-fuzz/corpus/$$t; \
	  case $$t in urdf) seeds=assets/jaco;; scene) seeds=assets/scenes;; lua) seeds="scripts/scenarios scripts/feeding";; *) seeds=;; esac; \
	  echo "fuzz_$$t: $(FUZZ_TIME) s"; \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/fuzz/lsan.supp build-fuzz/bin/fuzz_$$t -max_total_time=$(FUZZ_TIME) -timeout=10 -max_len=65536 -rss_limit_mb=2048 \
	    -artifact_prefix=build-fuzz/crash-$$t- build-fuzz/corpus/$$t tests/fuzz/corpus/$$t $$seeds \
	    2>build-fuzz/fuzz_$$t.log || \
	    { tail -40 build-fuzz/fuzz_$$t.log; exit 1; }; \
	  grep -E "^(#[0-9]+|Done)" build-fuzz/fuzz_$$t.log | tail -1; \
	done

# Each fuzz target for 60 s.
fuzz-smoke:
	@$(MAKE) --no-print-directory fuzz FUZZ_TIME=60

# Regenerate the generated assets (URDF, meshes, plates) into assets/.
assets: build
	@$(BUILD)/bin/feedsim-assetgen assets

# Regenerate the golden contact summaries of the collision regression scenarios
# (tests/collisions/golden/) and the golden trace hashes (tests/goldens/trace_hashes.txt);
# review the diff before committing it.
goldens: build
	@for s in tests/collisions/*.lua; do \
	  n=$$(basename $$s .lua); \
	  $(BUILD)/bin/feedsim run $$s --quiet --write-golden tests/collisions/golden/$$n.golden || exit 1; \
	  echo "tests/collisions/golden/$$n.golden"; \
	done
	@cmake -DFEEDSIM=$(BUILD)/bin/feedsim -DWORK=$(BUILD)/trace_hashes -P tests/goldens/trace_hashes.cmake
	@echo "tests/goldens/trace_hashes.txt"

# Regenerate the viewer's pictures in docs/images/ (docs/viewer.md): the default meal with 120 mL
# of food, seen mid-scoop of the first bite (52.3 s) from each named camera, drawn off screen
# under Xvfb; the scenario runs once headless and its key log drives the three pictures.
SHOT_FRAMES = 523
screenshots: build
	@$(BUILD)/bin/feedsim run scripts/scenarios/lunch.lua --set food.volume_ml=120 --keys-out $(BUILD)/screenshots.keys --quiet >/dev/null
	@for c in side top user; do \
	  xvfb-run -a -s '-screen 0 1024x640x24' $(BUILD)/bin/feedsim view $(BUILD)/screenshots.keys --frames $(SHOT_FRAMES) \
	    --ticks-per-frame 10 --camera $$c --size 1024x640 --screenshot docs/images/viewer-$$c.png --quiet || exit 1; \
	  echo "docs/images/viewer-$$c.png"; \
	done

clean:
	rm -rf $(BUILD) build-asan build-fuzz
