#!/usr/bin/env bash
# The C library as packaged (scripts/c-install.sh), checked as a C project
# outside this repository would use it:
#
#   scripts/c-package-test.sh
#
# - installs it under a temporary PREFIX;
# - the shared library's SONAME is libumirope.so.MAJOR.MINOR, and it
#   exports the C ABI alone (every defined dynamic symbol starts with
#   umirope_);
# - pkg-config reports the package's version;
# - examples/c builds against the installed files both ways: its Makefile
#   (`make installed`, pkg-config, the shared library) and CMake
#   (find_package(umirope): the static and the shared library);
# - every build of the plain engine prints the same trace, bit for bit, as
#   the in-tree build (`make -C examples/c run`), which
#   crates/umirope-ffi/tests/c_engine.rs holds to the Rust core's trace.
#
# Installs pkg-config and cmake when run as root with apt-get and they are
# missing. Exits non-zero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."

need=()
command -v pkg-config >/dev/null 2>&1 || need+=(pkg-config)
command -v cmake >/dev/null 2>&1 || need+=(cmake)
if [ "${#need[@]}" -gt 0 ]; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    apt-get update -qq >/dev/null
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
  else
    echo "c-package-test: missing ${need[*]}" >&2
    exit 1
  fi
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
fail() {
  echo "c-package-test: $*" >&2
  exit 1
}

bash scripts/c-install.sh "$prefix"
version="$(sed -n 's/^version = "\(.*\)"$/\1/p' Cargo.toml | head -n 1)"
soversion="$(echo "$version" | cut -d. -f1,2)"
so="$prefix/lib/libumirope.so.$soversion"

soname="$(readelf -d "$so" | sed -n 's/.*Library soname: \[\(.*\)\]/\1/p')"
[ "$soname" = "libumirope.so.$soversion" ] || fail "SONAME is '$soname', not libumirope.so.$soversion"
exported="$(nm -D --defined-only "$so" | awk '{print $3}')"
[ -n "$exported" ] || fail "the shared library exports nothing"
foreign="$(echo "$exported" | grep -v '^umirope_' || true)"
[ -z "$foreign" ] || fail "the shared library exports symbols outside the C ABI: $foreign"
# every function the header declares is exported
for f in $(grep -o 'umirope_[a-z0-9_]*(' "$prefix/include/umirope.h" | tr -d '(' | sort -u); do
  echo "$exported" | grep -qx "$f" || fail "$f is declared in the header but not exported"
done
pcv="$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --modversion umirope)"
[ "$pcv" = "$version" ] || fail "pkg-config says $pcv, the workspace $version"

# the in-tree engine's trace, the reference
frames=60
make -s -C examples/c run FRAMES=$frames >"$work/tree.txt"
[ "$(grep -c . "$work/tree.txt")" -ge $frames ] || fail "the in-tree engine printed less than $frames lines"

# the Makefile, against the installed files
make -s -C examples/c installed PREFIX="$prefix" INSTALLED_DIR="$work/make"
LD_LIBRARY_PATH="$prefix/lib" "$work/make/c-main" $frames >"$work/make.txt"
cmp -s "$work/tree.txt" "$work/make.txt" || fail "the Makefile build on the installed library prints another trace"
readelf -d "$work/make/c-main" | grep -q "NEEDED.*libumirope.so.$soversion" \
  || fail "the Makefile build does not link libumirope.so.$soversion"

# CMake, against the installed files
cmake -S examples/c -B "$work/cmake" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/cmake" >/dev/null
"$work/cmake/c-engine" $frames >"$work/cmake-static.txt"
cmp -s "$work/tree.txt" "$work/cmake-static.txt" || fail "the CMake static build prints another trace"
LD_LIBRARY_PATH="$prefix/lib" "$work/cmake/c-engine-shared" $frames >"$work/cmake-shared.txt"
cmp -s "$work/tree.txt" "$work/cmake-shared.txt" || fail "the CMake shared build prints another trace"
"$work/cmake/c-wrap" $frames >/dev/null
"$work/cmake/c-play" $frames >/dev/null

echo "c-package-test: umirope $version installed, SONAME $soname, $(echo "$exported" | wc -l) symbols exported (all umirope_*), examples/c built with make and cmake, traces equal"
