#!/usr/bin/env bash
# Regenerates every measured figure the docs link to, under docs/report/:
#
#   scripts/docs-figures.sh            (all of it: several minutes)
#
# - report.md, run-*.json, pareto-*.svg, amplitude.svg: `umirope report`
# - ops.md: `cargo bench --bench ops` (operations counted by running the code)
# - instructions.md: `scripts/instructions.sh` (callgrind, load-proof)
# - instructions-compact.md: the same with the core's `compact` feature
# - wrap-instructions.md: `scripts/wrap-instructions.sh` (callgrind, the wrap bench's cases)
# - criterion.md: `cargo bench --bench step --bench wrap`, summarised
# - interleaved.md: the same run's single-rope steps timed interleaved
# - c-abi.md: `scripts/c-figures.sh` (the C ABI against the Rust API: callgrind and interleaved time)
# - peers.md: `cargo bench --features peers --bench peers` (builds rapier2d), summarised
#
# Nothing in docs/ is typed by hand: rerun this and commit what it writes.
set -euo pipefail
cd "$(dirname "$0")/.."
out=docs/report
target_dir="${CARGO_TARGET_DIR:-target}"
mkdir -p "$out"
rm -f "$out"/run-*.json
cargo run --release -- report --out "$out"
cargo bench --bench ops > "$out/ops.md"
bash scripts/instructions.sh > "$out/instructions.md"
INSTRUCTIONS_FEATURES=compact bash scripts/instructions.sh > "$out/instructions-compact.md"
bash scripts/wrap-instructions.sh > "$out/wrap-instructions.md"
bash scripts/c-figures.sh > "$out/c-abi.md"
UMIROPE_INTERLEAVED_MD="$out/interleaved.md" cargo bench --bench step --bench wrap -- --warm-up-time 1 --measurement-time 3
python3 scripts/criterion-summary.py "$target_dir/criterion" --skip peers/ > "$out/criterion.md"
cargo bench --features peers --bench peers -- --warm-up-time 1 --measurement-time 3
python3 scripts/criterion-summary.py "$target_dir/criterion" --only peers/ \
  --ratio-to "peers/plain f64" --ratio-to "peers/16.16 rsqrt256 folded" > "$out/peers.md"
echo "docs-figures: wrote $out"
