#!/usr/bin/env bash
# The GBA cycle report: builds the cycle bench (examples/gba/src/bin/bench.rs)
# in three placements, runs each ELF headless in mGBA, and writes
# docs/report/gba.md from what the bench printed (mGBA's hardware timers,
# TM0 cascaded into TM1) and what the ELFs hold.
#
# The placements:
#   thumb-rom   the default build (thumbv4t-none-eabi, agb's gba.ld): Thumb
#               code, run from ROM;
#   arm-rom     armv4t-none-eabi with examples/gba/gba-iwram.ld and an empty
#               IWRAM list: ARM code, run from ROM;
#   arm-iwram   the same build linked again with the measured steps' code
#               and tables in IWRAM: scripts/arm-helpers.py walks each step
#               from its frame function in the arm-rom ELF and lists the
#               input sections it reaches (as many steps as fit).
# The ARM builds take RUSTFLAGS, which replaces the config's
# target.armv4t-none-eabi.rustflags (a CARGO_TARGET_..._RUSTFLAGS variable
# would be joined to them, and two -T scripts do not link).
#
# scripts/gba-report.sh        writes docs/report/gba.md (honours CARGO_TARGET_DIR)
set -euo pipefail
start=$PWD
cd "$(dirname "$0")/.."
repo=$PWD
gba=$repo/examples/gba
target=${CARGO_TARGET_DIR:-$gba/target}
case $target in /*) ;; *) target=$start/$target ;; esac
export CARGO_TARGET_DIR=$target
mgba=/usr/games/mgba

[ -x "$mgba" ] || apt-get install -y mgba-sdl
command -v arm-none-eabi-objdump >/dev/null 2>&1 || apt-get install -y binutils-arm-none-eabi
rustup component add rust-src --toolchain nightly >/dev/null

work=$target/gba-report
mkdir -p "$work"

# runs an ELF in mGBA until the bench prints `done` (or 60 s pass)
run() {
  : >"$2"
  # stdbuf: mGBA writes its log through stdio, fully buffered into a file
  SDL_VIDEODRIVER=dummy SDL_AUDIODRIVER=dummy timeout 60 stdbuf -oL -eL "$mgba" -l 255 "$1" >"$2" 2>&1 &
  local pid=$!
  while kill -0 "$pid" 2>/dev/null && ! grep -aq "GBA Debug: done" "$2"; do
    sleep 0.5
  done
  kill "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  grep -aq "GBA Debug: done" "$2" || { echo "gba-report: $1 did not finish (log: $2)" >&2; exit 1; }
}

echo "gba-report: thumb-rom" >&2
(cd "$gba" && cargo build --release -q --bin bench)
thumb=$target/thumbv4t-none-eabi/release/bench
run "$thumb" "$work/thumb-rom.log"

arm=$target/armv4t-none-eabi/release/bench
arm_build() {
  (cd "$gba" && RUSTFLAGS="-Clink-arg=-T$gba/gba-iwram.ld -Clink-arg=-L$work -Clink-arg=-Map=$work/bench.map \
    -Ctarget-cpu=arm7tdmi -Cforce-frame-pointers=yes" cargo build --release -q --bin bench --target armv4t-none-eabi)
}

echo "gba-report: arm-rom" >&2
: >"$work/gba-iwram-hot.ld"
arm_build
cp "$arm" "$work/bench-arm-rom.elf"
cp "$work/bench.map" "$work/bench-arm-rom.map"
run "$work/bench-arm-rom.elf" "$work/arm-rom.log"

# the measured steps' roots, by demangled name, from the types the bench printed
python3 - "$work/thumb-rom.log" >"$work/roots" <<'EOF'
import re, sys
for line in open(sys.argv[1]):
    m = re.search(r"GBA Debug: types metric=(\S+(?: \S+)*?) recip=(\S+(?: \S+)*?) variant=(.*)$", line)
    if not m:
        continue
    metric, recip, name = m.groups()
    # a mangled name leaves out trailing default generic arguments
    args = ["umirope::fx::Fx", metric, recip]
    if recip == "umirope::recip::Lut<256, 1>":
        args.pop()
        if metric == "umirope::metric::Magnitude":
            args.pop()
    rope = f"<umirope::rope::Rope<{', '.join(args)}>>"
    print(f"taut\t{name}\t{rope}::plain::<true, false, true, false, true>")
    print(f"wrap\t{name}\tbench::wrap_step::<{metric}, {recip}>")
    # the plan's advance and solve, which the wrapping frame calls through
    # the core's tables (the walk does not follow a call through a
    # register): B free with gravity, Rigid, with points and without
    print(f"wrapplan\t{name}\t{rope}::advance_plain::<false, true, true>")
    print(f"wrapplan\t{name}\t{rope}::constrain_plain::<false, false, true, true>")
    print(f"wrapplan\t{name}\t{rope}::constrain_plain::<false, false, true, false>")
EOF

# IWRAM left for the list: to 0x03006700 (gba-iwram.ld's stack guard) after agb's own
agb_iwram=$(arm-none-eabi-size -A "$arm" | awk '$1 == ".iwram" { print $2 }')
# less 512 B for the interworking veneers the linker adds to the placed code
budget=$((0x6700 - agb_iwram - 512))
# the goals' two variants first, then the rest of the table (the wrapping
# frames get links of their own, below)
mapfile -t patterns < <(awk -F'\t' '$1 == "taut" && ($2 == "rsqrt256 folded" || $2 == "manhattan+lut256+0")' "$work/roots"
  awk -F'\t' '$1 == "taut" && $2 != "rsqrt256 folded" && $2 != "manhattan+lut256+0"' "$work/roots")
# an anchored regex for each line of roots given (its third field)
anchored() {
  local p
  for p in "$@"; do
    printf '^%s$\n' "$(printf '%s' "${p#*$'\t'*$'\t'}" | sed 's/[][\.*^$(){}+?|]/\\&/g')"
  done
}
mapfile -t regexes < <(anchored "${patterns[@]}")
# the cold paths (LLVM's .text.unlikely: a frame clamped at the domain's edge,
# the solve of ends 32768 px apart) stay in ROM
python3 scripts/arm-helpers.py sections "$arm" "$work/bench.map" "$budget" --cold '::(plain_clamped|solve_long)(::|$)' "${regexes[@]}" \
  >"$work/gba-iwram-hot.ld" 2>"$work/iwram-placement.txt"

echo "gba-report: arm-iwram" >&2
touch "$gba/src/bin/bench.rs" # the list changed, not the flags: relink
arm_build
cp "$arm" "$work/bench-arm-iwram.elf"
run "$work/bench-arm-iwram.elf" "$work/arm-iwram.log"

# A game that wraps places its one variant's wrapping frame: one link per
# wrapping variant, with that frame (and the plan's advance and solve) alone
# in IWRAM. Left in ROM: the paths the measured rope never takes (the core's
# full frame, the layer's `full_frame` of a rope that is not quiet, end collision, the play verbs, the reset of a rope whose points
# were changed behind the layer's back) and the check an unwrap makes of a
# pivot on a wall (`through_pivot`, cold: run on unwrap frames only).
wrap_cold='::(plain_clamped|solve_long|advance_full_dispatch|constrain_full_dispatch|full_frame|resolve_end|keep_out|settle|play_rules|follow_hand|through_pivot|arc_pull|new)(::|$)'
# (the variants the bench ran a wrapping case for)
mapfile -t wrap_names < <(grep -ao 'case=wrap-100 .* variant=.*$' "$work/thumb-rom.log" | sed 's/^.* variant=//')
: >"$work/iwram-placement-wrap.txt"
for k in "${!wrap_names[@]}"; do
  v=${wrap_names[$k]}
  echo "gba-report: arm-iwram-wrap-$k ($v)" >&2
  mapfile -t wp < <(awk -F'\t' -v v="$v" '($1 == "wrap" || $1 == "wrapplan") && $2 == v' "$work/roots")
  mapfile -t wr < <(anchored "${wp[@]}")
  echo "$v:" >>"$work/iwram-placement-wrap.txt"
  python3 scripts/arm-helpers.py sections "$work/bench-arm-rom.elf" "$work/bench-arm-rom.map" "$budget" --cold "$wrap_cold" "${wr[@]}" \
    >"$work/gba-iwram-hot.ld" 2>>"$work/iwram-placement-wrap.txt"
  touch "$gba/src/bin/bench.rs"
  arm_build
  cp "$arm" "$work/bench-arm-iwram-wrap-$k.elf"
  run "$work/bench-arm-iwram-wrap-$k.elf" "$work/arm-iwram-wrap-$k.log"
  arm-none-eabi-nm -C "$work/bench-arm-iwram-wrap-$k.elf" >"$work/nm-arm-iwram-wrap-$k.txt"
  arm-none-eabi-size -A "$work/bench-arm-iwram-wrap-$k.elf" >"$work/size-arm-iwram-wrap-$k.txt"
done

echo "gba-report: helpers" >&2
python3 scripts/arm-helpers.py helpers "$thumb" "${regexes[@]}" >"$work/helpers-thumb-rom.txt"
python3 scripts/arm-helpers.py helpers "$work/bench-arm-iwram.elf" "${regexes[@]}" >"$work/helpers-arm-iwram.txt"
for p in thumb-rom arm-rom arm-iwram; do
  case $p in thumb-rom) elf=$thumb ;; *) elf=$work/bench-$p.elf ;; esac
  arm-none-eabi-size -A "$elf" >"$work/size-$p.txt"
  arm-none-eabi-nm -C "$elf" >"$work/nm-$p.txt"
done

commit=$(git rev-parse --short HEAD)
git diff --quiet HEAD -- crates/umirope examples/gba || commit="$commit (with uncommitted changes to crates/umirope or examples/gba)"
python3 - "$work" "$commit" "$("$mgba" --version | sed 's|^.*mgba ||')" "$(rustc +nightly --version)" \
  "$repo/docs/report/ops.md" >"$repo/docs/report/gba.md" <<'EOF'
import datetime, re, sys

work, commit, emulator, rustc, ops = sys.argv[1:]
FRAME = 280_896
PLACEMENTS = [("thumb-rom", "Thumb, ROM"), ("arm-rom", "ARM, ROM"), ("arm-iwram", "ARM, IWRAM")]

cycles = {}  # (placement, case, variant) -> dict
order = []
for p, _ in PLACEMENTS:
    for line in open(f"{work}/{p}.log"):
        m = re.search(r"GBA Debug: cycles isa=(\w+) case=(\S+) (.*?) variant=(.*)$", line)
        if m:
            isa, case, fields, v = m.groups()
            cycles[p, case, v] = {k: int(x) for k, x in re.findall(r"(\w+)=(\d+)", fields)} | {"isa": isa}
            if v not in order:
                order.append(v)
        m = re.search(r"GBA Debug: error (.*)$", line)
        if m:
            sys.exit(f"gba-report: {p}: {m.group(1)}")

# the SNES cost model's taut step, from the ops report's Arc table
snes, arc = {}, False
for line in open(ops):
    if line.startswith("Solve Arc"):
        arc = True
    elif line.startswith("Solve "):
        arc = False
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if arc and len(cells) == 13 and cells[0].startswith("16.16 "):
        snes[cells[0][6:]] = int(cells[11])

roots = [l.rstrip("\n").split("\t") for l in open(f"{work}/roots")]

def read_nm(path):
    nm = {}
    for line in open(path):
        parts = line.rstrip("\n").split(" ", 2)
        if len(parts) == 3:
            nm.setdefault(parts[2], int(parts[0], 16))
    return nm

nm = read_nm(f"{work}/nm-arm-iwram.txt")
# the wrapping frames' ARM, IWRAM figures come from their own links, one a variant
wrap_links = [v for v in order if ("thumb-rom", "wrap-100", v) in cycles]
wrap_nm = {}
for k, v in enumerate(wrap_links):
    wrap_nm[v] = read_nm(f"{work}/nm-arm-iwram-wrap-{k}.txt")
    cycles.pop(("arm-iwram", "wrap-100", v), None)
    for line in open(f"{work}/arm-iwram-wrap-{k}.log"):
        m = re.search(r"GBA Debug: cycles isa=(\w+) case=wrap-100 (.*?) variant=(.*)$", line)
        if m and m.group(3) == v:
            cycles["arm-iwram", "wrap-100", v] = {a: int(x) for a, x in re.findall(r"(\w+)=(\d+)", m.group(2))} | {"isa": m.group(1)}

def where(case, v):
    table = wrap_nm.get(v, {}) if case == "wrap" else nm
    for c, name, sym in roots:
        if c == case and name == v:
            a = table.get(sym)
            return "IWRAM" if a is not None and a >> 24 == 3 else "ROM"
    return "?"

def cell(p, case, v, stat="mean"):
    c = cycles.get((p, case, v))
    return f"{c[stat]:,}" if c else "–"

def share(n):
    return f"{100 * n / FRAME:.2f}%"

out = []
w = out.append
w("# Rope steps on the GBA, in mGBA cycles\n")
w(f"Generated {datetime.date.today().isoformat()} by `scripts/gba-report.sh` at commit {commit}, with {rustc}.")
w(f"Emulator: mGBA {emulator}, headless (`SDL_VIDEODRIVER=dummy SDL_AUDIODRIVER=dummy mgba -l 255 <elf>`).")
w("Every figure is a count of mGBA's hardware timers (TM0 at the CPU clock cascaded into TM1) around one")
w("`step()` call, less the count of an empty interval, as `examples/gba/src/bin/bench.rs` prints it; a 60 Hz")
w(f"frame is {FRAME:,} cycles. It is the emulator's cycle model of the ARM7TDMI, the cartridge's wait states")
w("(agb sets WS0 3,1 with the prefetch buffer on) and IWRAM's single cycle, not a run on hardware.\n")
w("Placements: **Thumb, ROM** is the default build (`thumbv4t-none-eabi`); **ARM, ROM** is")
w("`armv4t-none-eabi` with nothing moved; **ARM, IWRAM** is that build linked again with each measured")
w("step's reachable code and tables (the frame function, the solve, the helpers, the tables its literal")
w("pools point at; not the cold paths LLVM puts in .text.unlikely) in IWRAM by `examples/gba/gba-iwram.ld`,")
w("as many steps as fit (the list:")
w("`scripts/arm-helpers.py sections`). The timed interval also holds the call through the frame table,")
w("which stays in ROM.\n")
w("Cases: **taut Arc**, a 30° pendulum (L = 100 px, g = 0.25 px/frame², hand locked), only steps that")
w("solved; **slack**, a rope that never reaches its length (the slack test ends the frame). Each figure")
w("is the mean of 64 timed steps (median, least and most in the last table).\n")
w("## Taut Arc step and slack step, every variant\n")
w("| variant | taut: Thumb, ROM | ARM, ROM | ARM, IWRAM | IWRAM: share of a frame | ropes in 10% of a frame | SNES model | slack: Thumb, ROM | ARM, ROM | ARM, IWRAM |")
w("|---|---|---|---|---|---|---|---|---|---|")
for v in order:
    c = cycles.get(("arm-iwram", "taut-arc", v))
    if not c:
        continue
    loc = where("taut", v)
    iw = cell("arm-iwram", "taut-arc", v) + ("" if loc == "IWRAM" else f" ({loc})")
    model = f"{snes[v]:,}" if v in snes else "–"
    w(f"| {v} | {cell('thumb-rom', 'taut-arc', v)} | {cell('arm-rom', 'taut-arc', v)} | {iw} | {share(c['mean'])} | "
      f"{FRAME // 10 // max(c['mean'], 1)} | {model} | {cell('thumb-rom', 'slack', v)} | "
      f"{cell('arm-rom', 'slack', v)} | {cell('arm-iwram', 'slack', v)} |")
w("\nSNES model: the workspace's operation-count cost model (`umirope_harness::measure::opcount`), its")
w("taut Arc step in estimated SNES cycles, read from `docs/report/ops.md` (generated by")
w("`cargo bench --bench ops`) as committed.\n")

w("## Wrapping step, 100 corners\n")
w("`umirope::wrap::WrapRope` over an `ArrayScenery` of 25 boxes (100 corners; the field of")
w("`benches/wrap.rs`), the Rigid 30° swing's first 64 frames from rest, every frame timed. Its")
w("**ARM, IWRAM** figure is from a link of its own for each variant, with that variant's wrapping frame")
w("(`bench::wrap_step`, what a game calls a frame) and the plan's advance and solve alone in IWRAM; the")
w("paths this rope never takes (the core's full frame; `WrapRope::full_frame`, the frame of a rope that")
w("is not quiet: end collision on, a play verb in force) and two that run only on")
w("event frames (`through_pivot`, an unwrap's check of a pivot on a wall, and `arc_pull`, Arc's step on a")
w("frame whose wraps moved a pivot) stay in ROM.\n")
w("| variant | Thumb, ROM: mean (most) | ARM, ROM | ARM, IWRAM | IWRAM: share of a frame (most) | code |")
w("|---|---|---|---|---|---|")
for v in order:
    c = cycles.get(("arm-iwram", "wrap-100", v))
    if not c:
        continue
    cols = [f"{cell(p, 'wrap-100', v)} ({cell(p, 'wrap-100', v, 'max')})" for p, _ in PLACEMENTS]
    w(f"| {v} | {' | '.join(cols)} | {share(c['mean'])} ({share(c['max'])}) | {where('wrap', v)} |")

w("\n## Goals (ARM, IWRAM)\n")
goals = [("taut-arc", "rsqrt256 folded", 600), ("taut-arc", "manhattan+lut256+0", 350)]
goals += [("wrap-100", v, 2500) for v in order if ("arm-iwram", "wrap-100", v) in cycles]
w("| case | variant | goal | measured (mean) | ratio |")
w("|---|---|---|---|---|")
for case, v, goal in goals:
    c = cycles.get(("arm-iwram", case, v))
    if c:
        w(f"| {case} | {v} | ≤ {goal:,} | {c['mean']:,} | {c['mean'] / goal:.2f}× |")

w("\n## Memory\n")
w("From `arm-none-eabi-size -A` (bytes; the bench links every variant, so ROM holds all of them).\n")
w("| placement | .text (ROM) | .rodata (ROM) | .iwram |")
w("|---|---|---|---|")
for p, label in PLACEMENTS:
    size = {}
    for line in open(f"{work}/size-{p}.txt"):
        parts = line.split()
        if len(parts) == 3 and parts[1].isdigit():
            size[parts[0]] = int(parts[1])
    w(f"| {label} | {size.get('.text', 0):,} | {size.get('.rodata', 0):,} | {size.get('.iwram', 0):,} |")
for k, v in enumerate(wrap_links):
    size = {}
    for line in open(f"{work}/size-arm-iwram-wrap-{k}.txt"):
        parts = line.split()
        if len(parts) == 3 and parts[1].isdigit():
            size[parts[0]] = int(parts[1])
    w(f"| ARM, IWRAM: the wrapping frame of {v} | {size.get('.text', 0):,} | {size.get('.rodata', 0):,} | {size.get('.iwram', 0):,} |")
w("\nWhat went to IWRAM, step by step (`scripts/arm-helpers.py sections`; bytes of code and tables each")
w("step added beyond those already placed):\n")
w("```text")
w(open(f"{work}/iwram-placement.txt").read().rstrip())
w("```\n")
w("And in each wrapping frame's link:\n")
w("```text")
w(open(f"{work}/iwram-placement-wrap.txt").read().rstrip())
w("```\n")

w("## Software helpers each step can reach\n")
w("By `scripts/arm-helpers.py helpers`: a walk of the disassembly from each step's frame function (taut")
w("and slack share it) and from the wrap case's function, through direct calls and tail calls, not into")
w("panic paths.\n")
for p, label in [("thumb-rom", "Thumb, ROM"), ("arm-iwram", "ARM, IWRAM")]:
    w(f"### {label}\n")
    w("| step | helpers |")
    w("|---|---|")
    cur, hs = None, []
    rows = []
    for line in open(f"{work}/helpers-{p}.txt"):
        m = re.match(r"root (.*) @ 0x[0-9a-f]+:", line)
        if m:
            if cur:
                rows.append((cur, hs))
            cur, hs = m.group(1), []
        m = re.match(r"  helper (\S+) @", line)
        if m:
            hs.append(m.group(1))
    if cur:
        rows.append((cur, hs))
    names = {sym: (c, v) for c, v, sym in roots}
    for sym, hs in rows:
        c, v = names.get(sym, ("?", sym))
        w(f"| {v} ({c}) | {', '.join(f'`{h}`' for h in hs) or 'none'} |")
    w("")

w("## Every reading\n")
w("| placement | case | variant | median | mean | least | most | frames run |")
w("|---|---|---|---|---|---|---|---|")
for p, label in PLACEMENTS:
    for case in ["taut-arc", "slack", "wrap-100"]:
        for v in order:
            c = cycles.get((p, case, v))
            if c:
                w(f"| {label} | {case} | {v} | {c['median']:,} | {c['mean']:,} | {c['min']:,} | {c['max']:,} | {c['frames']} |")
print("\n".join(out))
EOF
echo "gba-report: wrote docs/report/gba.md" >&2
