#!/usr/bin/env bash
# Instructions per rope step for every core variant, counted by valgrind's
# callgrind (instruction counts do not move with the machine's load; ns
# do). Prints a Markdown table that the docs can include verbatim.
#
# The program is crates/umirope-harness/examples/instructions.rs: each
# case (a row of the core's variant table, labelled by its name, in one
# setting) runs N and 2N steps from the same start, each run between two calls of `mark`,
# where callgrind dumps its counts. A step costs (I(2N) - I(N)) / N, minus
# the same figure for an empty function called through the same loop (the
# loop and the indirect call). Needs valgrind (apt-get install -y valgrind).
#
# scripts/instructions.sh            the table on stdout, then a second
#                                   one: for each case with a minimal
#                                   hand-written step (the program's
#                                   `minimal: <variant>` cases), the
#                                   core's count, the minimal step's and
#                                   their ratio, computed here
# INSTRUCTIONS_FEATURES=compact scripts/instructions.sh
#                                   the same with the core's cargo
#                                   features given (the heading names
#                                   them): the compact build's cost
# N=200 is set in the program; the figures are the mean over steps N..2N.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v valgrind >/dev/null 2>&1; then
  echo "instructions: valgrind not found (apt-get install -y valgrind)" >&2
  exit 1
fi

# the core's features, given to it through the harness
core_features=$(printf '%s' "${INSTRUCTIONS_FEATURES:-}" | sed -E 's/([^, ]+)/umirope\/\1/g')
cargo build --release -q -p umirope-harness --example instructions ${core_features:+--features "$core_features"}
target_dir="${CARGO_TARGET_DIR:-target}"
bin="$target_dir/release/examples/instructions"
n=200

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

"$bin" --list >"$out/cases"
valgrind --tool=callgrind --callgrind-out-file="$out/cg.out" --dump-before='*instructions::mark*' \
  --dump-instr=no --compress-strings=no "$bin" >/dev/null 2>"$out/valgrind.log" || {
  cat "$out/valgrind.log" >&2
  exit 1
}

# one total a dump, in dump order (dump 1 is the start-up)
parts=$(ls "$out" | grep -c '^cg\.out\.[0-9]*$')
for i in $(seq 1 "$parts"); do
  awk '/^(summary|totals):/ { print $2; exit }' "$out/cg.out.$i"
done >"$out/totals"

commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
rustc=$(rustc --version | cut -d' ' -f2)
awk -F'\t' -v n="$n" -v commit="$commit" -v rustc="$rustc" -v features="${INSTRUCTIONS_FEATURES:-}" '
  FNR == NR { tot[FNR] = $1; next }
  {
    k = FNR - 1
    # dumps of case k: 2 + 3k (N steps), 3 + 3k (2N steps)
    per = (tot[3 + 3 * k] - tot[2 + 3 * k]) / n
    if ($1 == "loop") { overhead = per; next }
    if ($1 ~ /^minimal: /) {
      v = substr($1, 10)
      mins[++nmins] = v SUBSEP $2
      mcell[v, $2] = per - overhead
      next
    }
    if (!($1 in seen)) { seen[$1] = 1; rows[++nrows] = $1 }
    if (!($2 in cseen)) { cseen[$2] = 1; cols[++ncols] = $2 }
    cell[$1, $2] = per - overhead
  }
  END {
    built = features == "" ? "release" : "release, features `" features "`"
    printf "Instructions per `Rope<Fx, M, R>::step` (callgrind, x86-64, %s; mean of steps %d..%d of the 30° pendulum; loop and call overhead of %.1f subtracted). `%sscripts/instructions.sh`, commit %s, rustc %s.\n\n", built, n, 2 * n, overhead, features == "" ? "" : "INSTRUCTIONS_FEATURES=" features " ", commit, rustc
    printf "| variant |"
    for (c = 1; c <= ncols; c++) printf " %s |", cols[c]
    printf "\n|---|"
    for (c = 1; c <= ncols; c++) printf "---:|"
    printf "\n"
    for (r = 1; r <= nrows; r++) {
      printf "| %s |", rows[r]
      for (c = 1; c <= ncols; c++) printf " %.0f |", cell[rows[r], cols[c]]
      printf "\n"
    }
    if (nmins > 0) {
      printf "\nMinimal forms: for each case below, a minimal hand-written 16.16 step of the same rope (taut or slack pendulum, end A locked, no points; plain integers, no generics, the core'"'"'s rounding; each trajectory checked bit for bit against the core'"'"'s over 600 frames before it is measured), and the core'"'"'s step over it.\n\n"
      printf "| variant | setting | core | minimal | core / minimal |\n|---|---|---:|---:|---:|\n"
      for (i = 1; i <= nmins; i++) {
        split(mins[i], key, SUBSEP)
        c = cell[key[1], key[2]]
        m = mcell[key[1], key[2]]
        printf "| %s | %s | %.0f | %.0f | %.2f× |\n", key[1], key[2], c, m, c / m
      }
    }
  }' "$out/totals" "$out/cases"
