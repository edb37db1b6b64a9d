# Thin wrappers around CMake. `make run` and `make test` work on a fresh
# Debian machine: both install the packages dexcube needs first (in the
# recipe rather than as prerequisites, so that `make -j` keeps the order).
BUILD_DIR ?= build
JOBS ?= 2

.PHONY: all deps build run test test-asan fuzz clean

all: build

deps:
	scripts/install-deps

build:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD_DIR) -j$(JOBS)

# The default scenario: the Orthoglide's largest certified cube, with the
# result also written as JSON. Only the dexcube command is built, so that a
# fresh machine gives its first answer without compiling the tests.
run:
	scripts/install-deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD_DIR) -j$(JOBS) --target dexcube
	./$(BUILD_DIR)/dexcube solve scenarios/orthoglide.toml --json $(BUILD_DIR)/orthoglide.json

test:
	scripts/install-deps
	$(MAKE) --no-print-directory build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j$(JOBS)

# The whole suite under AddressSanitizer and UndefinedBehaviorSanitizer
# (with float-cast-overflow, which -fsanitize=undefined leaves out), in its
# own build directory; any report fails the test that caused it.
ASAN_BUILD_DIR ?= build-asan
SANITIZE = -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer
test-asan:
	scripts/install-deps
	cmake -S . -B $(ASAN_BUILD_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS=$(SANITIZE)" \
	    "-DCMAKE_EXE_LINKER_FLAGS=$(SANITIZE)" "-DCMAKE_SHARED_LINKER_FLAGS=$(SANITIZE)"
	cmake --build $(ASAN_BUILD_DIR) -j$(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	    ctest --test-dir $(ASAN_BUILD_DIR) --output-on-failure -j$(JOBS)

# The scenario loader under libFuzzer with ASan and UBSan (clang; not part
# of make test): FUZZ_SECONDS of fuzzing from the shipped and test
# scenarios; findings are written to $(FUZZ_BUILD_DIR)/findings/.
FUZZ_BUILD_DIR ?= build-fuzz
FUZZ_SECONDS ?= 120
FUZZ_FLAGS = -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1
.PHONY: fuzz
fuzz:
	scripts/install-deps --fuzz
	cmake -S . -B $(FUZZ_BUILD_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	    -DBUILD_TESTING=OFF -DDEXCUBE_FUZZ=ON "-DCMAKE_CXX_FLAGS=$(FUZZ_FLAGS)" \
	    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
	cmake --build $(FUZZ_BUILD_DIR) -j$(JOBS) --target scenario_fuzz
	rm -rf $(FUZZ_BUILD_DIR)/corpus && mkdir -p $(FUZZ_BUILD_DIR)/corpus $(FUZZ_BUILD_DIR)/findings
	cp scenarios/*.toml tests/scenarios/data/*.toml $(FUZZ_BUILD_DIR)/corpus/
	cd $(FUZZ_BUILD_DIR) && ./scenario_fuzz -max_total_time=$(FUZZ_SECONDS) -artifact_prefix=findings/ \
	    -max_len=4096 corpus

# The paving and cube figures in docs/figures/, regenerated from the shipped
# scenarios by the dexcube command, each as SVG and as the PNG the docs show
# (--png, rendered in-process; README.md, "Figures", says what each one
# shows). docs/figures/certifier_vs_sampling.svg is the bench's:
# build/bench/certifier_vs_sampling writes it with its page, and --replot
# redraws it and its PNG from its committed points without measuring.
FIGURES_DIR ?= docs/figures
.PHONY: figures
figures:
	$(MAKE) --no-print-directory build
	mkdir -p $(FIGURES_DIR)
	./$(BUILD_DIR)/dexcube solve scenarios/uranesx.toml --figure-accuracy 0.01 \
	    --svg $(FIGURES_DIR)/uranesx-paving.svg --png $(FIGURES_DIR)/uranesx-paving.png
	./$(BUILD_DIR)/dexcube solve scenarios/orthoglide.toml --figure-accuracy 0.02 \
	    --svg $(FIGURES_DIR)/orthoglide-sections.svg --png $(FIGURES_DIR)/orthoglide-sections.png
	./$(BUILD_DIR)/dexcube solve scenarios/uranesx-sweep.toml \
	    --svg $(FIGURES_DIR)/uranesx-sweep.svg --png $(FIGURES_DIR)/uranesx-sweep.png
	./$(BUILD_DIR)/dexcube solve scenarios/uranesx-map.toml \
	    --svg $(FIGURES_DIR)/uranesx-map.svg --png $(FIGURES_DIR)/uranesx-map.png
	./$(BUILD_DIR)/dexcube solve scenarios/delta.toml --figure-accuracy 0.02 \
	    --svg $(FIGURES_DIR)/delta-sections.svg --png $(FIGURES_DIR)/delta-sections.png
	./$(BUILD_DIR)/dexcube solve scenarios/orthoglide-kappa.toml --figure-accuracy 0.02 \
	    --svg $(FIGURES_DIR)/orthoglide-kappa.svg --png $(FIGURES_DIR)/orthoglide-kappa.png
	./$(BUILD_DIR)/dexcube solve scenarios/tsai-3upu.toml --figure-accuracy 0.005 \
	    --svg $(FIGURES_DIR)/tsai-3upu.svg --png $(FIGURES_DIR)/tsai-3upu.png
	./$(BUILD_DIR)/dexcube solve scenarios/paper-comparison.toml \
	    --svg $(FIGURES_DIR)/paper-comparison.svg --png $(FIGURES_DIR)/paper-comparison.png
	./$(BUILD_DIR)/dexcube solve scenarios/paper-comparison-sweep.toml \
	    --svg $(FIGURES_DIR)/paper-comparison-sweep.svg --png $(FIGURES_DIR)/paper-comparison-sweep.png
	./$(BUILD_DIR)/bench/certifier_vs_sampling --replot $(FIGURES_DIR)/certifier_vs_sampling.csv \
	    --out $(FIGURES_DIR)/..

# Every SVG in docs/figures/ rendered to PNG in $(BUILD_DIR)/figures-png/
# by rsvg-convert, the bench's certifier_vs_sampling.svg included, which
# `make figures` does not draw (librsvg, the renderer GNOME uses;
# install-deps --figures installs it).
.PHONY: figures-png
figures-png:
	scripts/install-deps --figures
	mkdir -p $(BUILD_DIR)/figures-png
	for f in $(FIGURES_DIR)/*.svg; do \
	    rsvg-convert -b white -o $(BUILD_DIR)/figures-png/$$(basename $$f .svg).png $$f || exit 1; \
	done

clean:
	rm -rf $(BUILD_DIR)
