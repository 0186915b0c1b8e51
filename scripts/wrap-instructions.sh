#!/usr/bin/env bash
# Instructions per wrapping step, counted by valgrind's callgrind, for the
# cases of `cargo bench --bench wrap` (the 30° pendulum of
# pendulum_wide.ron swinging through a field of 6×6 px boxes): the core's
# plain step, and the wrapping step on the array scenery and on the parry
# scenery with 0, 100, 1,000 and 10,000 corners. Prints a Markdown table
# the docs include verbatim. Needs valgrind (apt-get install -y valgrind).
#
# Each case runs its 100 frames 100 times inside the bench's `counted`
# function (UMIROPE_WRAP_CASE, the bench's module doc); callgrind counts
# only inside it, so the figure is the step and the per-100-frames reset.
# A second table counts the bench's two long swings (steady: rigid 30°;
# dense: Arc 60°) over frames 200..2200, against the plain step of the
# same swing, beside the goals they are held to.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v valgrind >/dev/null 2>&1; then
  echo "wrap-instructions: valgrind not found (apt-get install -y valgrind)" >&2
  exit 1
fi

bin=$(cargo bench --bench wrap --no-run --message-format=json 2>/dev/null \
  | python3 -c 'import json,sys
for l in sys.stdin:
    m = json.loads(l)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == "wrap" and m.get("executable"):
        print(m["executable"])')
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

count() {
  UMIROPE_WRAP_CASE="$1" valgrind --tool=callgrind --callgrind-out-file="$out/cg" --toggle-collect='*counted*' \
    "$bin" >/dev/null 2>"$out/log"
  grep -o 'Collected : [0-9]*' "$out/log" | grep -o '[0-9]*$' | sort -n | tail -n 1
}

# the long swing's events in the counted frames, as the bench prints them
events() {
  UMIROPE_WRAP_CASE="$1" "$bin" 2>&1 >/dev/null | grep -o '[0-9]* events' | grep -o '^[0-9]*'
}

steps=10000
plain=$(count plain)
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
rustc=$(rustc --version | cut -d' ' -f2)
echo "Instructions per step of the wrap bench's swing (callgrind, x86-64, release; $steps steps, the 100-frame resets included). \`scripts/wrap-instructions.sh\`, commit $commit, rustc $rustc."
echo
echo "| scenery | corners | instructions / step | × the plain step | × the same scenery at 100 corners |"
echo "|---|---:|---:|---:|---:|"
awk -v p="$plain" -v n="$steps" 'BEGIN { printf "| none (the core'"'"'s plain step) | – | %.0f | 1.00 | – |\n", p / n }'
for s in array parry; do
  at100=""
  for c in 0 100 1000 10000; do
    i=$(count "$s/$c corners")
    [ "$c" = 100 ] && at100=$i
    awk -v i="$i" -v p="$plain" -v n="$steps" -v s="$s" -v c="$c" -v h="$at100" 'BEGIN {
      r = (h != "" && c >= 100) ? sprintf("%.2f", i / h) : "–"
      printf "| %s | %d | %.0f | %.2f | %s |\n", s, c, i / n, i / p, r }'
  done
done

echo
echo "Instructions per step of the bench's long swings over frames 200..2200 (2,000 steps, set-up excluded), the same build; the goal is the step's ceiling."
echo
echo "| swing | scenery | corners | events | instructions / step | × the plain step of the swing | goal |"
echo "|---|---|---:|---:|---:|---:|---:|"
for w in steady dense; do
  p=$(count "$w/plain")
  awk -v p="$p" -v w="$w" 'BEGIN { printf "| %s | none (plain step) | – | – | %.0f | 1.00 | – |\n", w, p / 2000 }'
  for s in array parry; do
    for c in 100 10000; do
      i=$(count "$w/$s/$c corners")
      ev=$(events "$w/$s/$c corners")
      goal="–"
      if [ "$s" = array ] && [ "$c" = 100 ]; then goal=$([ "$w" = steady ] && echo 650 || echo 1000); fi
      awk -v i="$i" -v p="$p" -v w="$w" -v s="$s" -v c="$c" -v e="$ev" -v g="$goal" 'BEGIN {
        printf "| %s | %s | %d | %s | %.0f | %.2f | %s |\n", w, s, c, e, i / 2000, i / p, g }'
    done
  done
done
