#!/usr/bin/env bash
# The C ABI's measured figures, as Markdown the docs link to
# (docs/report/c-abi.md):
#
#   scripts/c-figures.sh > docs/report/c-abi.md
#
# - instructions a rope-step, C ABI (`umirope_step_all`, every rope
#   checked whole, and `umirope_step_all_unchecked`, the frame loop's call)
#   against the Rust API (`Rope::step`), every benched variant at 1, 4 and
#   64 ropes:
#   `make -C examples/c instructions` (callgrind; examples/c/instructions.sh)
# - instructions a wrapping frame of examples/c/wrap.c's first rope, C ABI
#   (`umirope_wrap_step`, `umirope_wrap_step_cached` with a
#   `UmiropeWrapCache` beside the rope, and `umirope_wrap_step_unchecked`
#   with one, the frame loop's call) against the core's `WrapRope::step`:
#   the difference of a 1200-frame and a 600-frame run of `step_bench wrap`
#   under callgrind
# - nanoseconds a rope-step, the two timed alternately in one process:
#   `make -C examples/c bench-interleaved`
#
# Instruction counts do not move with the machine's load; nanoseconds do.
# Needs valgrind and a C compiler.
set -euo pipefail
cd "$(dirname "$0")/.."
for tool in valgrind make; do
  command -v "$tool" >/dev/null 2>&1 || { echo "c-figures: $tool not found" >&2; exit 1; }
done

# the Makefile's own target folder, ffi-c, under CARGO_TARGET_DIR (default target/)
ffi_dir="$(realpath -m "${CARGO_TARGET_DIR:-target}")/ffi-c"
make -s -C examples/c TARGET_DIR="$ffi_dir" bench-exe rust-bench >/dev/null
bench="$ffi_dir/release/examples/step_bench"
steps=$(make -s -C examples/c TARGET_DIR="$ffi_dir" instructions | grep -v '^#')

commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
rustc=$(rustc --version | cut -d' ' -f2)
echo "The C ABI against the Rust API, measured by \`scripts/c-figures.sh\` at commit $commit (rustc $rustc, x86-64, release)."
echo
echo "## Instructions a rope-step"
echo
echo "\`make -C examples/c instructions\` (callgrind): the bench's pendulum (Arc solve, no points), F and 2F frames, the difference over F × ropes. \`umirope_step_all\` checks every rope whole; \`umirope_step_all_unchecked\` checks the rope tag, the variant, the \`locked\` bytes and that no rope is in play (the frame loop's call, for ropes only the library writes)."
echo
echo "| variant | ropes | \`step_all\` | \`step_all_unchecked\` | Rust | checked × Rust | unchecked × Rust |"
echo "|---|---:|---:|---:|---:|---:|---:|"
awk '{ printf "| %s | %s | %s | %s | %s | %.2f | %.2f |\n", $1, $2, $3, $4, $5, $6, $7 }' <<<"$steps"

ir() { # instructions of `step_bench wrap SIDE FRAMES`
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bench" wrap "$1" "$2" 2>&1 >/dev/null \
    | sed -n 's/.*Collected : \([0-9]*\).*/\1/p' | sort -n | tail -n 1
}
c1=$(ir c 600); c2=$(ir c 1200); k1=$(ir cached 600); k2=$(ir cached 1200)
u1=$(ir unchecked 600); u2=$(ir unchecked 1200); r1=$(ir rust 600); r2=$(ir rust 1200)
echo
echo "## Instructions a wrapping frame"
echo
echo "\`step_bench wrap c|cached|unchecked|rust FRAMES\` under callgrind: examples/c/wrap.c's first rope, frames 601–1200, the difference of a 1200-frame and a 600-frame run over 600. \`umirope_wrap_step\` and \`umirope_wrap_step_cached\` check the rope whole, as every checked call does; \`umirope_wrap_step\` starts every frame with no wedge (it queries the corners whenever the lure turns about its pivot); \`umirope_wrap_step_cached\` keeps the wedges and the held lengths in a \`UmiropeWrapCache\` beside the rope, its check word verified. \`umirope_wrap_step_unchecked\` (the frame loop's call, for ropes and caches only the library writes) checks the rope tag, the variant, the \`locked\` bytes, no substeps and that the rope is at rest, and trusts the cache; each call checks the scenery's check word."
echo
echo "| call | C ABI | Rust \`WrapRope::step\` | × Rust |"
echo "|---|---:|---:|---:|"
awk -v c1="$c1" -v c2="$c2" -v k1="$k1" -v k2="$k2" -v u1="$u1" -v u2="$u2" -v r1="$r1" -v r2="$r2" 'BEGIN {
  c = (c2 - c1) / 600; k = (k2 - k1) / 600; u = (u2 - u1) / 600; r = (r2 - r1) / 600
  printf "| `umirope_wrap_step` | %.1f | %.1f | %.2f |\n", c, r, c / r
  printf "| `umirope_wrap_step_cached` | %.1f | %.1f | %.2f |\n", k, r, k / r
  printf "| `umirope_wrap_step_unchecked` | %.1f | %.1f | %.2f |\n", u, r, u / r }'

echo
echo "## Time a rope-step"
echo
echo "\`make -C examples/c bench-interleaved\`: the C ABI's \`umirope_step_all\` and \`umirope_step_all_unchecked\` and the Rust API on the same ropes in one process, in turn, best of 7 each (nanoseconds move with the machine's load; the ratios within a row are the figure)."
echo
echo "| variant | ropes | \`step_all\`, ns | \`step_all_unchecked\`, ns | Rust, ns | checked × Rust | unchecked × Rust |"
echo "|---|---:|---:|---:|---:|---:|---:|"
make -s -C examples/c TARGET_DIR="$ffi_dir" bench-interleaved | grep -v '^#' \
  | awk '{ printf "| %s | %s | %s | %s | %s | %.2f | %.2f |\n", $1, $2, $3, $4, $5, $6, $7 }'
