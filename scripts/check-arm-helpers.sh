#!/usr/bin/env bash
# Checks the core's machine code on the ARM targets without a divide, a
# long multiply or CLZ: builds crates/umirope-nostd-check (the core and its
# wrap layer in a no_std static library with exported entry functions) for
#   thumbv6m-none-eabi  (Cortex-M0; stable toolchain, `rustup target add`)
#   thumbv4t-none-eabi  (GBA, Thumb state; nightly, -Zbuild-std=core)
#   armv4t-none-eabi    (GBA, ARM state; nightly, -Zbuild-std=core)
# and walks each archive from its umirope_nostd_* functions
# (`scripts/arm-helpers.py archive`: calls, tail calls and the addresses in
# literal pools and jump tables, by relocation). Fails if any entry reaches
# a divide helper (__aeabi_idiv, __aeabi_uidiv, __aeabi_ldivmod,
# __udivsi3, ...), or if a step entry (umirope_nostd_rope_step: Rope::step,
# umirope_nostd_wrap_step: WrapRope::step, every variant) reaches
# __aeabi_lmul, __muldi3, __multi3, __clzsi2 or __clzdi2. Prints each
# entry's helper call sites (64-bit shifts and memory functions included).
#
# Needs arm-none-eabi-objdump (Debian binutils-arm-none-eabi: installed
# here with apt-get if missing), python3, and the toolchains above
# (rustup target add thumbv6m-none-eabi; rustup component add rust-src
# --toolchain nightly).
#
# TARGETS="thumbv6m-none-eabi" scripts/check-arm-helpers.sh   one target only
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v arm-none-eabi-objdump >/dev/null 2>&1; then
  apt-get install -y binutils-arm-none-eabi >/dev/null
fi

crate=crates/umirope-nostd-check
# cargo runs in the crate's folder: a relative CARGO_TARGET_DIR is taken from there
case "${CARGO_TARGET_DIR:-}" in
  "") out="$crate/target" ;;
  /*) out="$CARGO_TARGET_DIR" ;;
  *) out="$crate/$CARGO_TARGET_DIR" ;;
esac
status=0
for target in ${TARGETS:-thumbv6m-none-eabi thumbv4t-none-eabi armv4t-none-eabi}; do
  case "$target" in
    thumbv6m-none-eabi) build=(cargo build) ;;
    *) build=(cargo +nightly build -Zbuild-std=core) ;;
  esac
  (cd "$crate" && "${build[@]}" -q --release --target "$target")
  python3 scripts/arm-helpers.py archive "$out/$target/release/libumirope_nostd_check.a" \
    --entries umirope_nostd_ --step umirope_nostd_rope_step --step umirope_nostd_wrap_step \
    --label "${target%-none-eabi}" || status=1
done
if [ "$status" != 0 ]; then
  echo "check-arm-helpers: a refused helper is reachable (above)" >&2
fi
exit "$status"
