#!/usr/bin/env python3
"""Call graph of an ARM/Thumb ELF, walked from root functions by disassembly.

What it owns: reading `arm-none-eabi-objdump -d` and `arm-none-eabi-nm`
output into functions and their direct call edges, and the two questions
the GBA figures ask of that graph.

    scripts/arm-helpers.py helpers ELF ROOT_REGEX...
        For each function whose demangled name matches a ROOT_REGEX (Python
        `re.search`), the software helpers it can reach (`__aeabi_*`,
        `__clzsi2`, `__udivsi3`, ...: compiler-rt / compiler_builtins
        routines the CPU lacks instructions for), each with the shortest
        call chain, and how many calls through a register the walk could not follow.

    scripts/arm-helpers.py sections ELF MAP BUDGET [--cold REGEX] ROOT_REGEX...
        Linker-script lines (`*(<input section>)`) placing the code and the
        read-only data reachable from the roots, root by root while they fit
        in BUDGET bytes, for an output section in IWRAM. MAP is the linker's
        map file (`-Map`), which names each input section and its address.
        A root whose reachable set no longer fits is reported on stderr and
        left out. Data is what the functions' literal pools point at inside
        `.rodata` (the tables). Functions whose demangled name matches
        --cold (paths a step takes only in rare states) stay where they are
        and are not walked into.

    scripts/arm-helpers.py archive LIB.a --entries PREFIX [--step NAME]... [--label T]
        A static library (unlinked objects, so no addresses to disassemble
        by): walked from every global function named PREFIX... by its
        relocations -- each `bl`/`b`/`blx` call or tail call, and each
        address in a literal pool or a `.rodata` jump table, is an edge to
        the section defining the symbol it names (Rust and LLVM give every
        function and constant its own section). Counts each helper's call
        sites in what an entry reaches, and exits 1 if an entry reaches a
        divide (`__aeabi_idiv`, `__aeabi_uidivmod`, `__aeabi_ldivmod`,
        `__udivsi3`, `__divdi3`, ...) or a --step entry reaches a long
        multiply or a leading-zero count (`__aeabi_lmul`, `__muldi3`,
        `__multi3`, `__clzsi2`, `__clzdi2`), printing the chain to it.
        64-bit shifts (`__aeabi_llsl`, `__aeabi_llsr`, `__aeabi_lasr`) and
        the memory functions are counted, not refused.

The `helpers` and `sections` walk follows `bl`, and `b`/`b<cond>` to
another function (tail calls), each landing on a function's first
instruction, and the targets of linker thunks (`__*Thunk*`, `*veneer*`: a
`.word` they load into pc). It does not enter panic and formatting paths
(`core::panicking`, `core::fmt`, `*_failed`): a step goes there only to
abort, and formatting's integer division would otherwise show up as the
step's. A call through a register (ARMv4T writes `mov lr, pc` before its
`bx rN` / `ldr pc`) is counted, not followed.
"""

import bisect
import collections
import re
import subprocess
import sys

HELPER = re.compile(
    r"^(__aeabi_\w+|__(u|)(div|mod|divmod)[sdt]i\d|__(clz|ctz|ffs|popcount|parity)[sdt]i2"
    r"|__(ash|lsh)[lr][sdt]i3|__mul[sdt]i3|__udivmoddi4|__divmoddi4|__call_via_\w+)$"
)
THUNK = re.compile(r"Thunk|veneer")
STOP = re.compile(r"^(core::panicking::|core::fmt::|<core::fmt::|core::result::unwrap_failed|core::option::\w+_failed|core::slice::index::\w+_fail)")

FUNC_HEAD = re.compile(r"^([0-9a-f]{8}) <(.+)>:$")
INSN = re.compile(r"^\s+([0-9a-f]+):\s+(\S+)\s*(.*)$")
DIRECT = re.compile(r"^b(l|eq|ne|cs|cc|mi|pl|vs|vc|hi|ls|ge|lt|gt|le|al|hs|lo)?(\.[nw])?$")
TARGET = re.compile(r"^([0-9a-f]+) <")
WORD = re.compile(r"^0x([0-9a-f]{8})")


class Graph:
    """Functions (by start address), their names, sizes, call edges, literal-pool words."""

    def __init__(self, elf):
        self.elf = elf
        self.start = []  # sorted function starts
        self.info = {}  # start -> (mangled, demangled, size)
        self.edges = collections.defaultdict(set)
        self.indirect = collections.Counter()
        self.words = collections.defaultdict(set)
        self._symbols()
        self._disassemble()

    def _nm(self, demangle):
        args = ["arm-none-eabi-nm", "-S", "-n", "--defined-only"] + (["-C"] if demangle else []) + [self.elf]
        out = subprocess.run(args, capture_output=True, text=True, check=True).stdout.splitlines()
        rows = []
        for line in out:
            parts = line.split(" ", 3)
            if len(parts) == 4 and parts[2] in "tTwW":
                rows.append((int(parts[0], 16), int(parts[1], 16), parts[3]))
        return rows

    def _symbols(self):
        for (addr, size, mangled), (_, _, demangled) in zip(self._nm(False), self._nm(True)):
            if size and addr not in self.info:
                self.info[addr] = (mangled, demangled, size)
        self.start = sorted(self.info)

    def owner(self, addr):
        """The function whose body holds `addr` (the Thumb bit ignored), if any."""
        addr &= ~1
        k = bisect.bisect_right(self.start, addr) - 1
        if k >= 0:
            s = self.start[k]
            if addr < s + self.info[s][2]:
                return s
        return None

    def _disassemble(self):
        cmd = ["arm-none-eabi-objdump", "-d", "--no-show-raw-insn", self.elf]
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True, bufsize=1 << 20)
        current = None
        for line in proc.stdout:
            m = FUNC_HEAD.match(line)
            if m:
                current = self.owner(int(m.group(1), 16))
                continue
            if current is None:
                continue
            m = INSN.match(line)
            if not m:
                continue
            op, rest = m.group(2), m.group(3)
            if op == ".word":
                w = WORD.match(rest)
                if w:
                    self.words[current].add(int(w.group(1), 16))
                continue
            if DIRECT.match(op):
                # a call or a tail call lands on a function's first
                # instruction; a branch into another body is padding read
                # as code
                t = TARGET.match(rest)
                if t:
                    addr = int(t.group(1), 16)
                    if addr in self.info and addr != current:
                        self.edges[current].add(addr)
                continue
            if op == "mov" and rest.replace(" ", "").startswith("lr,pc"):
                # `mov lr, pc` then `bx rN` / `ldr pc, ...`: a call through a register
                self.indirect[current] += 1
        proc.wait()
        # a thunk's only exit is the address it loads into pc
        for s, (_, name, _) in self.info.items():
            if THUNK.search(name):
                self.indirect.pop(s, None)
                for w in self.words[s]:
                    dst = self.owner(w)
                    if dst is not None and dst != s:
                        self.edges[s].add(dst)

    def name(self, s):
        return self.info[s][1]

    def roots(self, patterns):
        """The functions matching each pattern, in the patterns' order."""
        out = []
        for r in (re.compile(p) for p in patterns):
            out += [s for s in self.start if r.search(self.name(s)) and s not in out]
        return out

    def walk(self, root, cold=None):
        """Reachable functions from `root`, each with its parent in a shortest
        chain; a function matching `cold` is neither entered nor listed."""
        parent = {root: None}
        queue = collections.deque([root])
        while queue:
            f = queue.popleft()
            if STOP.search(self.name(f)):
                continue
            if cold is not None and f != root and cold.search(self.name(f)):
                del parent[f]
                continue
            for g in sorted(self.edges[f]):
                if g not in parent:
                    parent[g] = f
                    queue.append(g)
        return parent

    def chain(self, parent, f):
        out = []
        while f is not None:
            if not THUNK.search(self.name(f)):
                out.append(self.name(f))
            f = parent[f]
        return list(reversed(out))


def helpers(elf, patterns):
    g = Graph(elf)
    roots = g.roots(patterns)
    if not roots:
        print(f"no function matches {patterns}", file=sys.stderr)
        return 1
    for r in roots:
        parent = g.walk(r)
        reached = [f for f in parent if HELPER.match(g.name(f))]
        live = [f for f in parent if not STOP.search(g.name(f))]
        indirect = sum(g.indirect[f] for f in live)
        print(f"root {g.name(r)} @ {r:#010x}: {len(live)} functions, {indirect} calls through a register not followed")
        if not reached:
            print("  helpers: none")
        for f in sorted(reached, key=g.name):
            print(f"  helper {g.name(f)} @ {f:#010x}: " + " -> ".join(g.chain(parent, f)))
    return 0


MAP_LINE = re.compile(r"^\s*([0-9a-f]+)\s+([0-9a-f]+)\s+([0-9a-f]+)\s+\d+\s+.*:\((\S+)\)\s*$")


def map_sections(path):
    """Input sections from an lld map file: sorted (vma, size, name)."""
    rows = []
    with open(path) as f:
        for line in f:
            m = MAP_LINE.match(line)
            if m and int(m.group(3), 16):
                rows.append((int(m.group(1), 16), int(m.group(3), 16), m.group(4)))
    rows.sort()
    return rows


def sections(elf, map_path, budget, patterns, cold=None):
    g = Graph(elf)
    rows = map_sections(map_path)
    starts = [r[0] for r in rows]

    def section_of(addr):
        k = bisect.bisect_right(starts, addr & ~1) - 1
        if k >= 0 and addr & ~1 < rows[k][0] + rows[k][1]:
            return rows[k]
        return None

    rodata = [r for r in rows if r[2].startswith(".rodata")]
    placed, used, out = set(), 0, []
    for root in g.roots(patterns):
        code = [f for f in g.walk(root, cold) if not STOP.search(g.name(f))]
        want = []
        for f in code:
            sec = section_of(f)
            if sec and sec[2].startswith(".text") and sec not in placed and sec not in want:
                want.append(sec)
        for f in code:
            for w in g.words[f]:
                sec = section_of(w)
                if sec and sec in rodata and sec not in placed and sec not in want:
                    want.append(sec)
        size = sum((s[1] + 3) & ~3 for s in want)
        if used + size > budget:
            print(f"left in ROM (would take {size} B, {used} B used of {budget}): {g.name(root)}", file=sys.stderr)
            continue
        used += size
        placed.update(want)
        out.extend(want)
        print(f"{size:6d} B  {g.name(root)}", file=sys.stderr)
    # code first, then the tables (the linker keeps each input section's alignment)
    for s in sorted(out, key=lambda s: (not s[2].startswith(".text"), out.index(s))):
        print(f"*({s[2]})")
    print(f"total {used} B of {budget}", file=sys.stderr)
    return 0


# --- `archive`: a static library, walked by its relocations -----------------

ARCHIVE_DIVIDE = re.compile(r"^__(aeabi_u?[il]div(mod)?|u?(div|mod)[sdt]i3|u?divmod[sdt]i4)$")
ARCHIVE_WIDE = {"__aeabi_lmul", "__muldi3", "__multi3", "__clzsi2", "__clzdi2"}
ARCHIVE_REPORTED = re.compile(
    r"^__(aeabi_l(lsl|lsr|asr)|(ash[lr]|lshr)[dt]i3|(aeabi_)?mem(cpy|move|set|clr|cmp)\w*)$|^(mem(cpy|move|set|cmp)|bcmp)$"
)
MEMBER = re.compile(r"^(\S.*):\s+file format \S+$")
RECORDS = re.compile(r"^RELOCATION RECORDS FOR \[(.*)\]:$")


def _objdump(flag, lib):
    return subprocess.run(["arm-none-eabi-objdump", flag, "-w", lib], check=True, capture_output=True, text=True).stdout


def archive_symbols(lib):
    """(object, section) of each defined symbol: globals by name, locals and
    section symbols by (object, name); and the global functions."""
    glob, local, funcs = {}, {}, []
    obj = None
    for line in _objdump("-t", lib).splitlines():
        m = MEMBER.match(line)
        if m:
            obj = m.group(1)
            continue
        # "00000000 g     F .text.name\t0000007c name" (or "... .hidden name")
        if obj is None or "\t" not in line or len(line) < 17:
            continue
        head, tail = line.split("\t", 1)
        flags, section = head[9:16], head[17:].strip()
        name = tail.split()[-1] if len(tail.split()) >= 2 else ""
        if not name or section in ("*UND*", "*ABS*"):
            continue
        if "g" in flags or "w" in flags:
            glob.setdefault(name, (obj, section))
            if "F" in flags:
                funcs.append(name)
        else:
            local[(obj, name)] = (obj, section)
        local.setdefault((obj, section), (obj, section))
    return glob, local, funcs


def archive_relocations(lib):
    """{(object, section): [symbol]}, without unwind and debug tables."""
    rel = collections.defaultdict(list)
    obj = sec = None
    for line in _objdump("-r", lib).splitlines():
        m = MEMBER.match(line)
        if m:
            obj, sec = m.group(1), None
            continue
        m = RECORDS.match(line)
        if m:
            sec = None if m.group(1).startswith((".ARM.exidx", ".ARM.extab", ".debug")) else m.group(1)
            continue
        parts = line.split()
        if sec is not None and len(parts) == 3 and re.fullmatch(r"[0-9a-f]+", parts[0]):
            rel[(obj, sec)].append(re.sub(r"[+-]0x[0-9a-f]+$", "", parts[2]))
    return rel


def archive_walk(entry, glob, local, rel, refused):
    """Sections reached from `entry`, the helper call sites in them, and a
    chain of sections to each refused helper. Helpers are leaves."""
    start = glob[entry]
    parent = {start: None}
    sites = collections.Counter()
    first = {}
    queue = collections.deque([start])
    while queue:
        node = queue.popleft()
        for sym in rel.get(node, ()):
            if ARCHIVE_REPORTED.match(sym) or ARCHIVE_DIVIDE.match(sym) or sym in ARCHIVE_WIDE:
                sites[sym] += 1
                if refused(sym):
                    first.setdefault(sym, node)
                continue
            target = local.get((node[0], sym)) or glob.get(sym)
            if target is not None and target not in parent:
                parent[target] = node
                queue.append(target)

    def chain(node):
        out = []
        while node is not None:
            out.append(node[1].removeprefix(".text."))
            node = parent[node]
        return list(reversed(out))

    return parent, sites, {h: chain(n) for h, n in first.items()}


def _demangle(names):
    try:
        return subprocess.run(["arm-none-eabi-c++filt"], input="\n".join(names), check=True, capture_output=True, text=True).stdout.splitlines()
    except (OSError, subprocess.CalledProcessError):
        return names


def archive(argv):
    import argparse

    ap = argparse.ArgumentParser(prog="arm-helpers.py archive", description="the `archive` command (see the module doc)")
    ap.add_argument("lib")
    ap.add_argument("--entries", required=True, help="prefix of the exported entry functions")
    ap.add_argument("--step", action="append", default=[], help="an entry that must reach no long multiply or leading-zero helper")
    ap.add_argument("--label", default="", help="a name for the report (the target)")
    args = ap.parse_args(argv)
    glob, local, funcs = archive_symbols(args.lib)
    rel = archive_relocations(args.lib)
    entries = sorted(f for f in funcs if f.startswith(args.entries))
    missing = [s for s in args.step if s not in entries]
    if not entries or missing:
        print(f"{args.label}: no entry {missing or args.entries} in {args.lib}", file=sys.stderr)
        return 1
    failed = False
    for e in entries:
        step = e in args.step

        def refused(s, step=step):
            return bool(ARCHIVE_DIVIDE.match(s)) or (step and s in ARCHIVE_WIDE)

        reached, sites, chains = archive_walk(e, glob, local, rel, refused)
        calls = ", ".join(f"{h} {n}" for h, n in sorted(sites.items())) or "no helper"
        print(f"{args.label}: {e}{' (step)' if step else ''}: {len(reached)} sections; {calls}")
        for h, c in sorted(chains.items()):
            failed = True
            print(f"  REFUSED {h}, reached by: " + " -> ".join(_demangle(c)), file=sys.stderr)
    return 1 if failed else 0


def main(argv):
    if len(argv) >= 3 and argv[0] == "helpers":
        return helpers(argv[1], argv[2:])
    if argv and argv[0] == "archive":
        return archive(argv[1:])
    if len(argv) >= 5 and argv[0] == "sections":
        cold = None
        if argv[4] == "--cold" and len(argv) >= 7:
            cold, argv = re.compile(argv[5]), argv[:4] + argv[6:]
        return sections(argv[1], argv[2], int(argv[3]), argv[4:], cold)
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
