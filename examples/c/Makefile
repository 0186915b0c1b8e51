# Builds the C engine against the umirope static library and runs it.
#   make -C examples/c run            # 600 frames of the seed grid
#   make -C examples/c run FRAMES=60
# The library is the C build: no std, its own panic handler, panic = "abort",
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
INCLUDE := $(ROOT)/crates/umirope-ffi/include

.PHONY: all run lib clean

all: $(EXE)

lib:
	cd $(ROOT) && CARGO_TARGET_DIR=$(TARGET_DIR) $(CARGO) build -p umirope-ffi --release \
		--features panic-handler --config 'profile.release.panic="abort"'

$(EXE): main.c $(INCLUDE)/umirope.h lib
	$(CC) $(CFLAGS) -I$(INCLUDE) main.c $(LIB) -o $@

run: $(EXE)
	$(EXE) $(FRAMES)

clean:
	rm -f $(EXE)
