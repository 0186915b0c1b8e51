#!/usr/bin/env bash
# Builds the C library the way a C engine links it (no std, its own panic
# handler, panic = "abort", one codegen unit) and installs it under PREFIX:
#
#   scripts/c-install.sh PREFIX
#
#   PREFIX/include/umirope.h
#   PREFIX/lib/libumirope.a                       the static library
#   PREFIX/lib/libumirope.so.MAJOR.MINOR          the shared library (its SONAME)
#   PREFIX/lib/libumirope.so -> libumirope.so.MAJOR.MINOR
#   PREFIX/lib/pkgconfig/umirope.pc               pkg-config --cflags --libs umirope
#   PREFIX/lib/cmake/umirope/umirope-config.cmake find_package(umirope): umirope::umirope
#                                                 (static) and umirope::umirope_shared
#
# A 0.x minor release may break the ABI, so the SONAME carries the minor.
# The shared library is linked here from the static one by the C compiler
# (`cc -shared`, whole archive, unused sections dropped) with a version
# script, crates/umirope-ffi/pkg/umirope.map, that exports the C ABI alone:
# every symbol the header declares starts with umirope_, and none of
# Rust's own (such as the unwinder's personality routine the no_std build
# defines) leaves the library. The crate builds no cdylib of its own. The build goes to
# $CARGO_TARGET_DIR/ffi-c (default target/ffi-c), as examples/c/Makefile's
# does. CC picks the compiler (default cc).
set -euo pipefail
cd "$(dirname "$0")/.."

prefix="${1:?usage: scripts/c-install.sh PREFIX}"
mkdir -p "$prefix"
prefix="$(cd "$prefix" && pwd)"
target_dir="${CARGO_TARGET_DIR:-target}/ffi-c"

version="$(sed -n 's/^version = "\(.*\)"$/\1/p' Cargo.toml | head -n 1)"
major="${version%%.*}"
rest="${version#*.}"
minor="${rest%%.*}"
soversion="${major}.${minor}"

CARGO_TARGET_DIR="$target_dir" cargo build -p umirope-ffi --release \
  --features panic-handler --config 'profile.release.panic="abort"' \
  --config profile.release.codegen-units=1

mkdir -p "$prefix/include" "$prefix/lib/pkgconfig" "$prefix/lib/cmake/umirope"
install -m 644 crates/umirope-ffi/include/umirope.h "$prefix/include/umirope.h"
install -m 644 "$target_dir/release/libumirope_ffi.a" "$prefix/lib/libumirope.a"
"${CC:-cc}" -shared -o "$prefix/lib/libumirope.so.$soversion" \
  -Wl,--whole-archive "$target_dir/release/libumirope_ffi.a" -Wl,--no-whole-archive \
  -Wl,-soname,"libumirope.so.$soversion" -Wl,--version-script=crates/umirope-ffi/pkg/umirope.map \
  -Wl,--gc-sections -Wl,--strip-all
chmod 755 "$prefix/lib/libumirope.so.$soversion"
ln -sf "libumirope.so.$soversion" "$prefix/lib/libumirope.so"
fill() {
  sed -e "s|@PREFIX@|$prefix|g" -e "s|@VERSION@|$version|g" -e "s|@SOVERSION@|$soversion|g" \
    -e "s|@MAJOR@|$major|g" -e "s|@MINOR@|$minor|g" "$1"
}
fill crates/umirope-ffi/pkg/umirope.pc.in >"$prefix/lib/pkgconfig/umirope.pc"
fill crates/umirope-ffi/pkg/umirope-config.cmake.in >"$prefix/lib/cmake/umirope/umirope-config.cmake"
fill crates/umirope-ffi/pkg/umirope-config-version.cmake.in >"$prefix/lib/cmake/umirope/umirope-config-version.cmake"
echo "installed umirope $version (SONAME libumirope.so.$soversion) under $prefix"
