#!/usr/bin/env bash
# Checks the machine code of the release static library, built the way a C
# engine links it (crates/umirope-ffi, --features panic-handler,
# panic = "abort"): every function reachable from an exported umirope_*
# symbol -- and so everything they inline -- must contain no divide
# (div, idiv), no floating-point instruction (x87, SSE/AVX scalar or packed
# float arithmetic, conversions, compares), no path to a panic, and no call
# out of the library but memcpy/memmove/memset/memcmp/bcmp. Every function
# the header declares is among those scanned: the rope calls, the scenery's
# (umirope_scenery_*), the wrapping calls (umirope_wrap_step,
# umirope_wrap_advance, umirope_wrap_sweep, umirope_wrap_constrain, ...) and the
# play verbs (umirope_push, umirope_pump, umirope_release, umirope_throw,
# umirope_is_limp, umirope_get_play_state).
#
# The check itself is the Rust test crates/umirope-ffi/tests/machine_code.rs
# (so `cargo test --workspace` runs it too); this script runs it on its own
# and prints its report. Needs objdump (binutils) on an x86-64 host.
#
# Then scripts/check-arm-helpers.sh does the same for the ARM targets
# without a divide, a long multiply or CLZ (thumbv6m, thumbv4t, armv4t):
# no divide helper from any entry of the no_std check library, and no
# long-multiply or leading-zero helper from its step entries.
# NO_ARM=1 skips it.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v "${OBJDUMP:-objdump}" >/dev/null 2>&1; then
  echo "check-no-div: objdump not found (apt-get install -y binutils)" >&2
  exit 1
fi
if [ "$(uname -m)" != "x86_64" ]; then
  echo "check-no-div: the check reads x86-64 mnemonics; this host is $(uname -m)" >&2
  exit 1
fi

cargo test -p umirope-ffi --test machine_code -- --nocapture

if [ "${NO_ARM:-0}" != 1 ]; then
  bash scripts/check-arm-helpers.sh
fi
