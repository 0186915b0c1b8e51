#!/usr/bin/env bash
# The code an engine links from the C library, by target and by variant
# selection, as Markdown (docs/report/sizes.md):
#
#   scripts/sizes.sh                 # writes docs/report/sizes.md
#   scripts/sizes.sh OUT.md          # writes OUT.md instead
#   SIZES_TARGETS="thumbv4t-none-eabi" SIZES_VARIANTS="variant-rsqrt256-folded" scripts/sizes.sh out.md
#   scripts/sizes.sh --check         # only the goal below, no file (CI)
#
# For each target the C build of crates/umirope-ffi (no std, its panic
# handler, panic = "abort", one codegen unit, release) is made as a static
# library, once with the default features (every variant) and once for each
# variant alone (`--no-default-features --features variant-X`), and each of
# those again with the `compact` feature (each frame one copy that reads
# the rope's plan at run time, instead of a copy per plan). Each is then
# linked the way an engine links it, keeping only what the entry points
# reach (`ld --gc-sections`), and the figures are the linked program's:
#
# - "init, step, length": an engine that calls `umirope_rope_init`,
#   `umirope_step` and `umirope_measured_length`;
# - "every function": an engine that calls every exported `umirope_*`
#   function (the whole C ABI, wrapping and play included).
#
# ARM targets: `arm-none-eabi-ld -e umirope_step -u <entry>...` over the
# archive (memcpy and memset come from the archive's compiler_builtins and
# count). x86-64: `cc -nostartfiles` with the same entries (no C start-up
# code; memcpy and memset are the C library's, outside the figure).
#
# Last, the largest functions of one such link ("init, step, length" of
# $SIZES_DETAIL, default variant-rsqrt256-folded, on thumbv4t-none-eabi,
# without and with `compact`): where the bytes go.
#
# The goal it checks: one variant with `compact`, "init, step, length" on
# thumbv4t-none-eabi (the GBA), is at most 65,536 bytes of .text. The
# script fails (after writing the table) if a variant's link is larger;
# `--check` builds and links only those (thumbv4t, each variant alone with
# `compact`), prints their sizes and fails the same way, and writes
# nothing.
#
# Targets: x86_64-unknown-linux-gnu (stable), thumbv4t-none-eabi (the GBA;
# nightly with rust-src, `-Zbuild-std=core`), thumbv6m-none-eabi (Cortex-M0,
# stable). Installs the nightly toolchain, rust-src, the thumbv6m target
# and binutils-arm-none-eabi when they are missing. Builds go to
# $CARGO_TARGET_DIR (default target/sizes), one folder a target.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
check_only=0
if [ "${1:-}" = --check ]; then
  check_only=1
  shift
fi
out=${1:-docs/report/sizes.md}
base=${CARGO_TARGET_DIR:-$root/target/sizes}
targets=${SIZES_TARGETS:-x86_64-unknown-linux-gnu thumbv4t-none-eabi thumbv6m-none-eabi}
# the goal: .text of one variant with `compact`, init/step/length, thumbv4t
goal_target=thumbv4t-none-eabi
goal_bytes=65536
[ "$check_only" -eq 1 ] && targets=$goal_target
# every variant feature, in table order (the core's `all-variants` list)
all_variants=$(sed -n '/^all-variants = \[/,/^\]/s/^ *"\(variant-[a-z0-9-]*\)",*$/\1/p' crates/umirope/Cargo.toml)
variants=${SIZES_VARIANTS:-$all_variants}
detail=${SIZES_DETAIL:-variant-rsqrt256-folded}
[ -n "$variants" ] || { echo "sizes: no variant features found in crates/umirope/Cargo.toml" >&2; exit 1; }

log() { echo "sizes: $*" >&2; }

need_apt() { # package, for a missing command
  log "installing $1"
  if [ "$(id -u)" -eq 0 ]; then apt-get install -y "$1" >&2 || { apt-get update >&2 && apt-get install -y "$1" >&2; }
  else sudo apt-get install -y "$1" >&2 || { sudo apt-get update >&2 && sudo apt-get install -y "$1" >&2; }
  fi
}

for t in $targets; do
  case $t in
    thumbv4t-none-eabi)
      rustup run nightly rustc --version >/dev/null 2>&1 || rustup toolchain install nightly --profile minimal >&2
      rustup component list --toolchain nightly --installed | grep -q '^rust-src' \
        || rustup component add rust-src --toolchain nightly >&2 ;;
    thumbv6m-none-eabi)
      rustup target list --installed | grep -qx thumbv6m-none-eabi || rustup target add thumbv6m-none-eabi >&2 ;;
    x86_64-unknown-linux-gnu)
      command -v cc >/dev/null 2>&1 || need_apt gcc ;;
    *) echo "sizes: unknown target $t" >&2; exit 1 ;;
  esac
  case $t in
    thumb*) for tool in ld size nm; do
              command -v arm-none-eabi-$tool >/dev/null 2>&1 || need_apt binutils-arm-none-eabi
            done ;;
    *) command -v size >/dev/null 2>&1 || need_apt binutils ;;
  esac
done

# Builds the static library for target $1 with cargo features $2 (empty:
# the defaults; a list that names no variant-* feature: the defaults and
# those); prints the archive's path.
build() {
  local t=$1 features=$2 dir="$base/$1"
  local -a cmd=(cargo)
  local -a extra=()
  if [ "$t" = thumbv4t-none-eabi ]; then
    cmd=(cargo +nightly)
    extra=(-Zbuild-std=core -Zbuild-std-features=compiler-builtins-mem)
  fi
  case $features in
    *variant-*) extra+=(--no-default-features --features "$features,panic-handler") ;;
    "") extra+=(--features panic-handler) ;;
    *) extra+=(--features "$features,panic-handler") ;;
  esac
  CARGO_TARGET_DIR=$dir "${cmd[@]}" rustc -q -p umirope-ffi --lib --release --crate-type staticlib \
    --target "$t" "${extra[@]}" \
    --config 'profile.release.panic="abort"' --config profile.release.codegen-units=1 >&2
  echo "$dir/$t/release/libumirope_ffi.a"
}

# Links archive $2 for target $1 into $3 with the entry symbols $4...;
# prints ".text .rodata" of the result, bytes.
link() {
  local t=$1 lib=$2 elf=$3
  shift 3
  local -a keep=()
  case $t in
    thumb*)
      for s in "$@"; do keep+=(-u "$s"); done
      arm-none-eabi-ld --gc-sections -e umirope_step "${keep[@]}" -o "$elf" "$lib"
      arm-none-eabi-size -A "$elf" ;;
    *)
      for s in "$@"; do keep+=("-Wl,-u,$s"); done
      cc -nostartfiles -Wl,-e,umirope_step -Wl,--gc-sections "${keep[@]}" -o "$elf" "$lib"
      size -A "$elf" ;;
  esac | awk '$1 == ".text" { t = $2 } $1 == ".rodata" { r = $2 } END { print t + 0, r + 0 }'
}

# The largest functions of ARM program $1, their share of its .text $2,
# as Markdown rows; then the sum of the core's plain frame's copies.
largest() {
  arm-none-eabi-nm -C -S --size-sort --radix=d "$1" | awk -v text="$2" '
    $3 ~ /^[tTwW]$/ { n = $2 + 0; $1 = $2 = $3 = ""; sub(/^ +/, ""); sub(/^<umirope::rope::Rope<.*>>::/, "Rope::"); gsub(/umirope::rope::/, ""); name[++k] = $0; size[k] = n
                      if ($0 ~ /^Rope::plain(_clamped|_any)?(::<|$)/) { steps += n; copies++ } }
    END {
      for (i = k; i > k - 12 && i > 0; i--) printf "| `%s` | %d | %.1f%% |\n", substr(name[i], 1, 110), size[i], 100 * size[i] / text
      printf "\nThe plain frame (`Rope::plain`, `Rope::plain_clamped`, `Rope::plain_any`: a copy for each combination of effects and locked ends, or with `compact` one for all): %d copies, %d bytes, %.1f%% of the .text.\n", copies, steps, 100 * steps / text
    }'
}

# the exported functions (the archive's defined `umirope_*` text symbols)
exports() {
  case $1 in thumb*) nm=arm-none-eabi-nm ;; *) nm=nm ;; esac
  $nm --defined-only "$2" 2>/dev/null | awk '$2 == "T" && $3 ~ /^umirope_/ { print $3 }' | sort -u
}

kib() { awk -v b="$1" 'BEGIN { printf "%.1f", b / 1024 }'; }

# The one-variant links of the goal over its limit, a line each (one file
# a target, as the targets' tables are made in parallel jobs).
over() { echo "$base/$1/over.txt"; }

# The Markdown section of target $1: for every variant and each alone, a
# row without and a row with `compact`. Notes a `compact` one-variant link
# of the goal's target over the limit in $(over $1).
table() {
  local t=$1 lib sel compact features elf text_min rodata_min text_all rodata_all
  : >"$(over "$t")"
  echo
  echo "## $t"
  echo
  echo "| variants | init, step, length: .text | .rodata | every function: .text | .rodata | archive |"
  echo "|---|---:|---:|---:|---:|---:|"
  for sel in all $variants; do
    for compact in "" compact; do
      features=$sel
      [ "$sel" = all ] && features=""
      features=${features:+$features${compact:+,}}$compact
      log "$t: ${sel/#all/every variant}${compact:+, compact}"
      lib=$(build "$t" "$features")
      elf="$base/$t/engine.elf"
      read -r text_min rodata_min < <(link "$t" "$lib" "$elf" umirope_rope_init umirope_step umirope_measured_length)
      if [ "$t" = thumbv4t-none-eabi ] && [ "$sel" = "$detail" ]; then
        largest "$elf" "$text_min" >"$base/$t/detail${compact:+-compact}.md"
      fi
      if [ "$t" = "$goal_target" ] && [ -n "$compact" ] && [ "$sel" != all ] && [ "$text_min" -gt "$goal_bytes" ]; then
        echo "$t: $sel with compact: init, step, length is $text_min bytes of .text, over $goal_bytes" >>"$(over "$t")"
      fi
      # shellcheck disable=SC2046 # one symbol a word
      read -r text_all rodata_all < <(link "$t" "$lib" "$elf" $(exports "$t" "$lib"))
      local name
      if [ "$sel" = all ] && [ -z "$compact" ]; then name="every variant (default)"
      elif [ "$sel" = all ]; then name="every variant, \`compact\`"
      else name="\`$sel\`${compact:+, \`compact\`}"; fi
      printf '| %s | %s (%s KiB) | %s | %s (%s KiB) | %s | %s |\n' "$name" \
        "$text_min" "$(kib "$text_min")" "$rodata_min" "$text_all" "$(kib "$text_all")" "$rodata_all" "$(stat -c %s "$lib")"
    done
  done
}

if [ "$check_only" -eq 1 ]; then
  failed=0
  for sel in $variants; do
    lib=$(build "$goal_target" "$sel,compact")
    read -r text_min _ < <(link "$goal_target" "$lib" "$base/$goal_target/engine.elf" \
      umirope_rope_init umirope_step umirope_measured_length)
    status=ok
    [ "$text_min" -gt "$goal_bytes" ] && { status="OVER $goal_bytes"; failed=1; }
    echo "sizes: $goal_target, $sel with compact: init, step, length .text $text_min bytes ($status)"
  done
  [ "$failed" -eq 0 ] || { echo "sizes: the goal is $goal_bytes bytes of .text" >&2; exit 1; }
  exit 0
fi

tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
{
  commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
  if [ -n "$(git status --porcelain -- crates/umirope crates/umirope-ffi 2>/dev/null)" ]; then
    commit="$commit (with uncommitted changes in crates/umirope or crates/umirope-ffi)"
  fi
  echo "# Code size of the C library"
  echo
  echo "Measured by \`scripts/sizes.sh\` on $(date -u +%Y-%m-%d) at commit $commit"
  echo "($(rustc --version | cut -d' ' -f1-2); thumbv4t: $(rustup run nightly rustc --version 2>/dev/null | cut -d' ' -f1-2 || echo nightly))."
  echo
  echo "The C build of \`umirope-ffi\` (release, \`panic = \"abort\"\`, one codegen unit, feature \`panic-handler\`)"
  echo "as a static library, once with every variant (the default features) and once for each variant alone"
  echo "(\`cargo rustc -p umirope-ffi --lib --release --crate-type staticlib --no-default-features --features variant-X,panic-handler\`)."
  echo "Each is linked as an engine links it, keeping what its calls reach (\`ld --gc-sections\`):"
  echo "\"init, step, length\" calls \`umirope_rope_init\`, \`umirope_step\` and \`umirope_measured_length\`;"
  echo "\"every function\" calls every exported \`umirope_*\` function. Bytes (KiB) of the linked"
  echo "program's \`.text\` (code) and \`.rodata\` (the tables, the names); \"archive\" is the \`.a\` file, for scale."
  echo "ARM: \`arm-none-eabi-ld\` over the archive alone (memcpy/memset from its compiler_builtins count);"
  echo "x86-64: \`cc -nostartfiles\` (the C library's memcpy/memset do not)."
  echo
  echo "Each build is made twice: with the default features and with \`compact\` as well (\`--features compact\`:"
  echo "the plain frame, its two halves and the full frame are each one copy that reads the rope's plan at run time,"
  echo "instead of a copy per plan; the same results, a slower step: \`docs/report/instructions-compact.md\`)."
  echo "The goal the script checks: one variant with \`compact\`, \"init, step, length\" on $goal_target,"
  echo "at most $goal_bytes bytes of \`.text\` (it fails otherwise; \`scripts/sizes.sh --check\` checks only that)."
} >"$tmp"
# one job a target (each its own target folder, so no job waits on
# another's lock), their sections in the order of $targets
declare -A part pid
for t in $targets; do
  part[$t]=$(mktemp)
  table "$t" >"${part[$t]}" &
  pid[$t]=$!
done
failed=0
for t in $targets; do wait "${pid[$t]}" || { log "$t failed"; failed=1; }; done
for t in $targets; do cat "${part[$t]}" >>"$tmp"; rm -f "${part[$t]}"; done
[ "$failed" -eq 0 ] || exit 1
for build in "" compact; do
  f="$base/thumbv4t-none-eabi/detail${build:+-$build}.md"
  [ -s "$f" ] || continue
  {
    echo
    echo "## Where the bytes go: \`$detail\`${build:+ with \`$build\`} on thumbv4t-none-eabi"
    echo
    echo "The twelve largest functions of its \"init, step, length\" link (\`arm-none-eabi-nm -C -S --size-sort\`; \`Rope::\` is the core's \`Rope<Fx, M, R, 16>\` of the variant)."
    echo
    echo "| function | bytes | of .text |"
    echo "|---|---:|---:|"
    cat "$f"
  } >>"$tmp"
  rm -f "$f"
done
mkdir -p "$(dirname "$out")"
mv "$tmp" "$out"
trap - EXIT
log "wrote $out"
# the goal
over_all=$(for t in $targets; do cat "$(over "$t")"; rm -f "$(over "$t")"; done)
if [ -n "$over_all" ]; then
  echo "$over_all" | sed 's/^/sizes: /' >&2
  exit 1
fi
