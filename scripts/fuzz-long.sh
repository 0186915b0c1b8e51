#!/usr/bin/env bash
# The long fuzz runs, and their figures for the docs:
#
#   scripts/fuzz-long.sh [SECONDS] [TARGET ...]     run each target SECONDS (default 600)
#   scripts/fuzz-long.sh --summary                  only rewrite the table from the logs
#
# Each run's libFuzzer output goes to fuzz-logs/<target>.log under
# $CARGO_TARGET_DIR (default target/); the
# table in docs/report/fuzz.md is libFuzzer's own final line for each log
# (runs, coverage, corpus, exec/s) and the crash count (files in
# fuzz/artifacts/<target>/). Needs a nightly toolchain and cargo-fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."
logs="${CARGO_TARGET_DIR:-target}/fuzz-logs"
mkdir -p "$logs" docs/report

run() {
  local t="$1" secs="$2" name="$1" extra=()
  if [ "$t" = scene_parser_pictures ]; then t=scene_parser; extra=(--features pictures); fi
  local corpus=(corpus/"$t")
  [ -d fuzz/seeds/"$t" ] && corpus+=(seeds/"$t")
  mkdir -p fuzz/corpus/"$t"
  (cd fuzz && cargo +nightly fuzz run "$t" "${extra[@]}" "${corpus[@]}" -- -max_total_time="$secs") \
    > "$logs/$name.log" 2>&1 || echo "fuzz-long: $name stopped with a finding: see $logs/$name.log" >&2
}

summary() {
  {
    echo "Long fuzz runs, written by \`scripts/fuzz-long.sh\` from libFuzzer's logs ($(date -u +%Y-%m-%d))."
    echo "Each row is libFuzzer's final line for the run and the findings left in \`fuzz/artifacts/\`."
    echo
    echo "| target | seconds | libFuzzer's last line | findings |"
    echo "|---|---:|---|---:|"
    for log in "$logs"/*.log; do
      local name t secs last found
      name="$(basename "$log" .log)"
      t="${name%_pictures}"
      secs="$(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | grep -o 'in [0-9]*' | grep -o '[0-9]*' || echo '?')"
      last="$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -n 1 | tr -s ' \t' ' ' || true)"
      found="$(find fuzz/artifacts/"$t" -type f 2>/dev/null | wc -l | tr -d ' ')"
      echo "| \`$name\` | ${secs:-?} | \`${last:-no final line: the run stopped early}\` | $found |"
    done
  } > docs/report/fuzz.md
  echo "fuzz-long: wrote docs/report/fuzz.md"
}

if [ "${1:-}" = --summary ]; then
  summary
  exit 0
fi
secs="${1:-600}"
shift || true
targets=("$@")
[ "${#targets[@]}" -gt 0 ] || targets=(scene_parser scene_parser_pictures rope_api wrap_invariant)
for t in "${targets[@]}"; do
  run "$t" "$secs"
done
summary
