# M-DART: the two commands a newcomer needs are `make run` and `make test`.
#
#   make run     install what is missing, build (release), render render.png
#   make test    install what is missing, build (checked), run every test
#                and the mutation run (MUTATIONS=N inputs, tests/fuzz/)
#                (SLURM_TEST=1: also the real Slurm test, tests/slurm/run.sh)
#   make build   build the library, the tool and the examples (release)
#   make examples  run the chapter examples in build/
#   make images  remake the pictures of docs/images with the tool and examples
#   make fuzz    AFL++ on every reader, FUZZ_MINUTES=N per input kind
#   make bench   time mdart against POV-Ray and Mitsuba 3 (bench/README.md)
#   make validate  the path tracer against Mitsuba 3 on the Cornell box
#   make clean   remove build/ and the pictures `make run` wrote
#
# GPRFLAGS adds gprbuild switches, e.g. `make test GPRFLAGS=-j1`.

JOBS     ?= 0
# Mutated inputs of the mutation run of `make test` (tests/fuzz/mutate.py).
MUTATIONS ?= 1000
GPRBUILD := gprbuild -p -q -j$(JOBS) $(GPRFLAGS)
RELEASE  := -XM_DART_MODE=release
CHECKED  := -XM_DART_MODE=checked
BIN      := build/bin
# The tool with the GtkAda preview window when GtkAda is installed, else
# without it (`--preview` then says so); looked at when a recipe runs, that
# is after `setup` installed it.
MDART_GPR = $(shell test -f /usr/share/gpr/gtkada.gpr && echo app/mdart_gtk.gpr || echo app/mdart.gpr)

.PHONY: all setup build build-checked run test examples images clean

all: build

setup:
	@tools/setup.sh

build: setup
	$(GPRBUILD) $(RELEASE) -P $(MDART_GPR)
	$(GPRBUILD) $(RELEASE) -P examples/examples.gpr

build-checked: setup
	$(GPRBUILD) $(CHECKED) -P $(MDART_GPR)
	$(GPRBUILD) $(CHECKED) -P tests/tests.gpr

run: build
	$(BIN)/release/mdart render -o render.png
	@echo "wrote render.png"

test: build-checked
	$(GPRBUILD) -P examples/book_names/book_names.gpr
	$(BIN)/book_names > build/book_names.txt || { cat build/book_names.txt; exit 1; }
	M_DART_BIN=$(BIN)/checked/mdart $(BIN)/checked/test_main
	python3 tests/fuzz/mutate.py $(BIN)/checked/mdart --count $(MUTATIONS)
	@if [ "$${SLURM_TEST:-0}" = 1 ]; then tests/slurm/run.sh $(BIN)/checked/mdart; fi

examples: build
	cd build && ../$(BIN)/release/ch07_sphere_tracer && ../$(BIN)/release/ch09_sampling
	$(BIN)/release/ch16_radiosity scenes/cornell_radiosity.mdart 256
	cd build && ../$(BIN)/release/ch15_blobs 1000 320

SCENES := ch07_spheres preview sphere box cylinder cone torus plane disk rectangle triangle csg mesh tour spheres glass_mirror dof panorama fisheye soft_shadows ao spot hdr_sky textures planet bumps textured_mesh cornell glass_hdr cornell_radiosity room_radiosity room_curved_radiosity drops blob_dent blob_csg gyroid cluster_tiles

# The HDR sky of scenes/hdr_sky.mdart (committed; remade when the script
# changes).
scenes/textures/sky.hdr: tools/make_sky.py
	python3 tools/make_sky.py $@

# The picture of scenes/textures.mdart's image texture (committed; remade
# when the script changes).
scenes/textures/tiles.png: tools/make_texture.py tools/png_file.py
	python3 tools/make_texture.py $@

# The maps of scenes/planet.mdart and the die of scenes/textured_mesh.mdart
# (committed; remade when the scripts change).
scenes/textures/planet.png scenes/textures/planet_height.png: tools/make_planet.py tools/png_file.py
	python3 tools/make_planet.py scenes/textures 512
scenes/meshes/die.obj scenes/meshes/die.mtl scenes/meshes/die.png scenes/meshes/die_bump.png: tools/make_die.py tools/png_file.py
	python3 tools/make_die.py scenes/meshes

# The sampler comparison: the checkerboard of scenes/fence.mdart at 4 spp.
FENCE_SAMPLERS := regular random jittered nrooks multijittered hammersley sobol

# The pictures of docs/images, made by the tool and the examples themselves.
images: build scenes/textures/sky.hdr scenes/textures/tiles.png scenes/textures/planet.png scenes/meshes/die.obj
	$(BIN)/release/mdart render -q -o docs/images/default.png
	cd docs/images && ../../$(BIN)/release/ch07_sphere_tracer && ../../$(BIN)/release/ch09_sampling
	for s in $(SCENES); do \
	  $(BIN)/release/mdart render scenes/$$s.mdart -o docs/images/scene_$$s.png || exit 1; \
	done
	$(BIN)/release/mdart render scenes/fence.mdart -q --spp 1 -o docs/images/fence_1spp.png
	$(BIN)/release/mdart render scenes/bounce.mdart -q --frames 0..7 --resolution 160x120 -o build/bounce_%02d.png
	if command -v montage >/dev/null; then montage build/bounce_0*.png -tile 8x1 -geometry +0+0 docs/images/bounce_strip.png; fi
	$(BIN)/release/mdart render scenes/drip.mdart -q --frames 0..11 --resolution 150x200 -o build/drip_%02d.png
	if command -v montage >/dev/null; then montage build/drip_*.png -tile 12x1 -geometry +0+0 docs/images/drip_strip.png; fi
	for k in 0 1 2 3; do $(BIN)/release/mdart render scenes/cluster_tiles.mdart -q --tile $$k/4 -o build/cluster_tile_$$k.mdpart || exit 1; done
	$(BIN)/release/mdart merge -o build/cluster_tiles.ppm build/cluster_tile_*.mdpart
	cd tools && python3 tile_bands.py ../build/cluster_tiles.ppm ../build/cluster_tile_*.mdpart ../docs/images/cluster_tiles.png
	for s in cornell_radiosity room_radiosity room_curved_radiosity; do \
	  $(BIN)/release/mdart render scenes/$$s.mdart -q --integrator path --spp 64 -o docs/images/scene_$${s}_path.png || exit 1; \
	done
	for s in $(FENCE_SAMPLERS); do \
	  $(BIN)/release/mdart render scenes/fence.mdart -q --sampler $$s -o docs/images/fence_$$s.png || exit 1; \
	done

# AFL++ runs of the readers, FUZZ_MINUTES per input kind (tests/fuzz/).
FUZZ_MINUTES ?= 10
.PHONY: fuzz
fuzz: setup
	tests/fuzz/run_afl.sh $(FUZZ_MINUTES)

# The scenes are written into build/bench/, the results beside them.
.PHONY: bench
bench: build
	python3 bench/generate.py && python3 bench/run.py

# The Cornell box in M-DART and Mitsuba 3 (bench/validate; tens of minutes
# at its default 4096-sample reference; VALIDATE_FLAGS="--ref-spp 1024").
.PHONY: validate
validate: build
	python3 bench/validate $(VALIDATE_FLAGS)

clean:
	rm -rf build render.png
