# Builds the C engine against the umirope static library and runs it.
#   make -C examples/c run            # 600 frames of the seed grid
#   make -C examples/c run FRAMES=60
#   make -C examples/c wrap           # three ropes wrapping round a level
#   make -C examples/c play           # throw, hook on, pump, let go, miss
#   make -C examples/c bench          # ns a rope-step, C ABI beside the Rust API
#   make -C examples/c instructions   # the same, in instructions (callgrind)
#   make -C examples/c bench-interleaved  # the C ABI and the Rust API timed
#                                     # alternately in one process
#   make -C examples/c installed PREFIX=/usr/local
#                                     # the engines against an installed umirope
#                                     # (scripts/c-install.sh PREFIX), via pkg-config
# The library is the C build: no std, its own panic handler, panic = "abort",
# one codegen unit (one copy of each table: several units each keep their own),
# in its own target directory (target/ffi-c) so it never clobbers the
# workspace build.

ROOT := $(abspath ../..)
CARGO ?= cargo
CC ?= cc
CFLAGS ?= -std=c11 -O2 -Wall -Wextra -Wpedantic -Werror
FRAMES ?= 600
TARGET_DIR ?= $(ROOT)/target/ffi-c
LIB := $(TARGET_DIR)/release/libumirope_ffi.a
EXE := $(TARGET_DIR)/c-engine
WRAP_EXE := $(TARGET_DIR)/c-wrap
PLAY_EXE := $(TARGET_DIR)/c-play
BENCH := $(TARGET_DIR)/c-bench
INCLUDE := $(ROOT)/crates/umirope-ffi/include

.PHONY: all run wrap play lib bench bench-exe rust-bench bench-interleaved instructions installed clean

all: $(EXE) $(WRAP_EXE) $(PLAY_EXE)

lib:
	cd $(ROOT) && CARGO_TARGET_DIR=$(TARGET_DIR) $(CARGO) build -p umirope-ffi --release \
		--features panic-handler --config 'profile.release.panic="abort"' \
		--config profile.release.codegen-units=1

$(EXE): main.c example.h $(INCLUDE)/umirope.h lib
	$(CC) $(CFLAGS) -I$(INCLUDE) main.c $(LIB) -o $@

run: $(EXE)
	$(EXE) $(FRAMES)

$(WRAP_EXE): wrap.c example.h $(INCLUDE)/umirope.h lib
	$(CC) $(CFLAGS) -I$(INCLUDE) wrap.c $(LIB) -o $@

wrap: $(WRAP_EXE)
	$(WRAP_EXE) $(FRAMES)

$(PLAY_EXE): play.c example.h $(INCLUDE)/umirope.h lib
	$(CC) $(CFLAGS) -I$(INCLUDE) play.c $(LIB) -o $@

play: $(PLAY_EXE)
	$(PLAY_EXE) $(FRAMES)

bench-exe: lib
	$(CC) $(CFLAGS) -I$(INCLUDE) bench.c $(LIB) -o $(BENCH)

# The Rust API's figure for the same ropes, built in the same target
# directory (release, the workspace's profile).
rust-bench:
	cd $(ROOT) && CARGO_TARGET_DIR=$(TARGET_DIR) $(CARGO) build -p umirope-ffi --release --example step_bench

bench: bench-exe rust-bench
	$(BENCH)
	$(TARGET_DIR)/release/examples/step_bench

# The C ABI (umirope_step_all, called from Rust on storages set up through
# the C ABI) and the Rust API, alternating runs in one process.
bench-interleaved: rust-bench
	$(TARGET_DIR)/release/examples/step_bench interleaved

instructions: bench-exe rust-bench
	C_BENCH=$(BENCH) RUST_BENCH=$(TARGET_DIR)/release/examples/step_bench ./instructions.sh

# The three engines built against an installed umirope, as a C project
# outside this repository builds them: the header and the library found by
# pkg-config (its Libs pick the shared library; the static one is
# PREFIX/lib/libumirope.a), into INSTALLED_DIR.
PREFIX ?= /usr/local
INSTALLED_DIR ?= $(TARGET_DIR)/installed
PKG := PKG_CONFIG_PATH=$(PREFIX)/lib/pkgconfig pkg-config

installed:
	mkdir -p $(INSTALLED_DIR)
	for s in main wrap play; do \
		$(CC) $(CFLAGS) $$($(PKG) --cflags umirope) $$s.c $$($(PKG) --libs umirope) -o $(INSTALLED_DIR)/c-$$s || exit 1; \
	done

clean:
	rm -f $(EXE) $(WRAP_EXE) $(PLAY_EXE) $(BENCH)
