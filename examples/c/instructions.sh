#!/usr/bin/env bash
# Instructions a rope-step, C ABI (umirope_step_all, and
# umirope_step_all_unchecked) and Rust API (Rope::step), counted by callgrind: each side runs F and 2F frames of the
# bench's ropes, and the difference over F x ropes is the cost of a
# rope-step with start-up and set-up cancelled out. Instruction counts do not
# move with the machine's load; nanoseconds do.
#   make -C examples/c instructions          (builds both benches first)
#   FRAMES=4000 ./instructions.sh            (with C_BENCH and RUST_BENCH set)
set -euo pipefail
: "${C_BENCH:?path of the C bench}" "${RUST_BENCH:?path of the Rust bench}"
F=${FRAMES:-2000}
variants=($("$C_BENCH" variants))

ir() { # total instructions of one run: ir EXE VARIANT ROPES FRAMES [unchecked]
  local out
  out=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$1" count "$2" "$3" "$4" ${5:-} 2>&1 >/dev/null)
  sed -n 's/.*Collected : \([0-9]*\).*/\1/p' <<<"$out"
}

echo "# variant ropes c_checked c_unchecked rust checked/rust unchecked/rust (instructions a rope-step)"
for m in "${variants[@]}"; do
  name=$("$C_BENCH" name "$m")
  for n in 1 4 64; do
    c1=$(ir "$C_BENCH" $m $n $F); c2=$(ir "$C_BENCH" $m $n $((2 * F)))
    u1=$(ir "$C_BENCH" $m $n $F unchecked); u2=$(ir "$C_BENCH" $m $n $((2 * F)) unchecked)
    r1=$(ir "$RUST_BENCH" $m $n $F); r2=$(ir "$RUST_BENCH" $m $n $((2 * F)))
    awk -v name="$name" -v n=$n -v f=$F -v c1=$c1 -v c2=$c2 -v u1=$u1 -v u2=$u2 -v r1=$r1 -v r2=$r2 'BEGIN {
      c = (c2 - c1) / (f * n); u = (u2 - u1) / (f * n); r = (r2 - r1) / (f * n);
      printf "%s %d %.1f %.1f %.1f %.3f %.3f\n", name, n, c, u, r, c / r, u / r }'
  done
done
