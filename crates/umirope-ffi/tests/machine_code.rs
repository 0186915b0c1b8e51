//! The release static library's machine code, as a C engine links it, holds
//! no divide, no floating-point instruction and no path to a panic in any
//! exported `umirope_*` function or anything it calls.
//!
//! `objdump -dr` disassembles the archive with its relocations; every
//! function reachable from an `umirope_*` symbol through a call, jump or
//! address relocation is scanned (what was inlined is in the caller's own
//! code; what was not is followed). This runs on x86-64 hosts, where the
//! mnemonics below are the ones that matter: `scripts/check-no-div.sh`
//! runs it with its report printed.

mod common;

use std::collections::{BTreeMap, BTreeSet, VecDeque};
use std::process::Command;

/// Calls out of the archive that are allowed: the C library's memory
/// primitives (Rust lowers large copies to them).
const EXTERNAL_OK: [&str; 5] = ["memcpy", "memmove", "memset", "memcmp", "bcmp"];

#[derive(Default)]
struct Func {
    /// `(mnemonic, full instruction text)`.
    insns: Vec<(String, String)>,
    /// Symbols this function's relocations name, with whether the
    /// instruction was a call or jump.
    refs: BTreeSet<(String, bool)>,
}

const PREFIXES: [&str; 12] =
    ["lock", "rep", "repz", "repe", "repnz", "repne", "notrack", "bnd", "data16", "addr32", "cs", "ds"];

/// Parses `objdump -drw --no-show-raw-insn` output into functions.
fn parse(dis: &str) -> BTreeMap<String, Func> {
    let mut funcs: BTreeMap<String, Func> = BTreeMap::new();
    let mut cur: Option<String> = None;
    for line in dis.lines() {
        // "0000000000000000 <name>:"
        if let Some(rest) = line.strip_suffix(">:")
            && let Some((addr, name)) = rest.split_once(" <")
            && addr.chars().all(|c| c.is_ascii_hexdigit())
        {
            cur = Some(name.to_string());
            funcs.entry(name.to_string()).or_default();
            continue;
        }
        let Some(name) = &cur else { continue };
        // "  75:\tdiv    %r8w" (and, with -w, "\t76: R_X86_64_PLT32\tsym-0x4")
        let Some((addr, body)) = line.split_once(":\t") else { continue };
        if !addr.trim().chars().all(|c| c.is_ascii_hexdigit()) || addr.trim().is_empty() {
            continue;
        }
        let f = funcs.get_mut(name).expect("current function");
        let (insn, reloc) = match body.find("R_X86_64_") {
            Some(i) => (&body[..i], Some(&body[i..])),
            None => (body, None),
        };
        let insn = insn.split('#').next().unwrap_or("").trim();
        let mut words = insn.split_whitespace().skip_while(|w| PREFIXES.contains(w));
        let mnemonic = words.next().unwrap_or("").to_string();
        let is_branch = mnemonic.starts_with("call") || mnemonic.starts_with('j');
        if !mnemonic.is_empty() && !mnemonic.starts_with("R_X86_64_") {
            f.insns.push((mnemonic, insn.to_string()));
        }
        if let Some(r) = reloc {
            // "R_X86_64_PLT32\tsym-0x4"
            if let Some(sym) = r.split_whitespace().nth(1) {
                let sym = sym.rsplit_once(['+', '-']).map_or(sym, |(s, _)| s);
                let sym = sym.strip_prefix(".text.").unwrap_or(sym);
                // a cold function's section: `.text.unlikely.<name>`
                let sym = sym.strip_prefix("unlikely.").unwrap_or(sym);
                f.refs.insert((sym.to_string(), is_branch || r.starts_with("R_X86_64_PLT32")));
            }
        }
    }
    funcs
}

/// Function symbols that share an address, from `objdump -t`: LLVM merges
/// identical functions (the monomorphs of a generic that does not use its
/// type parameter's code) and the disassembly labels only one name of
/// each address. Maps every such name to all names at its address.
fn aliases(table: &str) -> BTreeMap<String, Vec<String>> {
    let mut at: BTreeMap<(String, String, String), Vec<String>> = BTreeMap::new();
    let mut member = String::new();
    for line in table.lines() {
        if let Some((m, _)) = line.split_once(":     file format") {
            member = m.to_string();
            continue;
        }
        // "0000000000000000 g     F .text._ZN…E\t00000000000000d5 .hidden _ZN…E"
        let words: Vec<&str> = line.split_whitespace().collect();
        let (Some(value), Some(name)) = (words.first(), words.last()) else { continue };
        let Some(section) = words.iter().find(|w| w.starts_with(".text")) else { continue };
        if value.len() == 16 && value.chars().all(|c| c.is_ascii_hexdigit()) && words.contains(&"F") {
            at.entry((member.clone(), section.to_string(), value.to_string())).or_default().push(name.to_string());
        }
    }
    let mut out = BTreeMap::new();
    for names in at.into_values().filter(|n| n.len() > 1) {
        for n in &names {
            out.insert(n.clone(), names.clone());
        }
    }
    out
}

fn is_divide(m: &str) -> bool {
    matches!(m, "div" | "divb" | "divw" | "divl" | "divq" | "idiv" | "idivb" | "idivw" | "idivl" | "idivq")
}

/// x87 and SSE/AVX floating-point arithmetic, comparisons and conversions
/// (moves and bitwise ops on vector registers are not arithmetic).
fn is_float(m: &str) -> bool {
    let m = m.strip_prefix('v').unwrap_or(m);
    if m.starts_with('f') && !m.starts_with("fmadd") {
        return true; // x87: fld, fstp, fadd, fmul, fdiv, fsqrt, fild, …
    }
    if m.starts_with("cvt") || m.starts_with("comis") || m.starts_with("ucomis") {
        return true;
    }
    let Some(op) = ["ss", "sd", "ps", "pd"].iter().find_map(|s| m.strip_suffix(s)) else { return false };
    let fma = ["fmadd", "fmsub", "fnmadd", "fnmsub"].iter().any(|p| op.starts_with(p));
    fma || op.starts_with("cmp")
        || matches!(op, "add" | "sub" | "mul" | "div" | "sqrt" | "rsqrt" | "rcp" | "min" | "max" | "hadd" | "hsub")
        || matches!(op, "addsub" | "dp" | "round")
}

/// `root -> … -> n` through the BFS parents.
fn call_path<'a>(parent: &BTreeMap<&'a str, &'a str>, mut n: &'a str) -> String {
    let mut p = vec![n.to_string()];
    while let Some(&up) = parent.get(n) {
        p.push(up.to_string());
        n = up;
    }
    p.reverse();
    p.join(" -> ")
}

fn is_panic(name: &str) -> bool {
    name.contains("panic") || name.contains("rust_begin_unwind")
}

#[test]
fn mnemonic_classes() {
    for m in ["div", "divl", "idivq", "idiv"] {
        assert!(is_divide(m), "{m}");
    }
    for m in ["addss", "mulsd", "divsd", "sqrtss", "vsqrtsd", "cvtsi2sd", "cvttsd2si", "fld", "fstp", "fdivp"] {
        assert!(is_float(m), "{m}");
    }
    for m in ["ucomisd", "vfmadd231sd", "cmpltsd", "minsd", "vaddps", "fild", "fmul"] {
        assert!(is_float(m), "{m}");
    }
    for m in ["imul", "mul", "shr", "movsd", "movss", "xorps", "pxor", "movups", "movaps", "andps", "cmp", "add"] {
        assert!(!is_float(m) && !is_divide(m), "{m}");
    }
    let table = "lib.a(x.o):     file format elf64-x86-64\n\nSYMBOL TABLE:\n\
        0000000000000000 g     F .text._ZN1fE\t0000000000000010 _ZN1fE\n\
        0000000000000000 g     F .text._ZN1fE\t0000000000000010 .hidden _ZN1gE\n\
        0000000000000000 l    d  .text._ZN1fE\t0000000000000000 .text._ZN1fE\n\
        0000000000000000 g     F .text._ZN1hE\t0000000000000010 _ZN1hE\n";
    let a = aliases(table);
    assert_eq!(a["_ZN1gE"], ["_ZN1fE", "_ZN1gE"]);
    assert!(!a.contains_key("_ZN1hE"));
    let sample = "0000000000000000 <umirope_step>:\n   0:\tpush   %rbx\n   1:\tcall   6 <umirope_step+0x6>\t2: R_X86_64_PLT32\t_ZN3foo17hE-0x4\n  75:\tdiv    %r8w\n\n0000000000000000 <_ZN3foo17hE>:\n   0:\tret\n";
    let f = parse(sample);
    assert_eq!(f["umirope_step"].insns.len(), 3);
    assert!(f["umirope_step"].refs.contains(&("_ZN3foo17hE".to_string(), true)));
    assert_eq!(f["umirope_step"].insns[2].0, "div");
    // a call into a cold function's section names the function
    let cold = "0000000000000000 <umirope_wrap_sweep>:\n   0:\tcall   5 <umirope_wrap_sweep+0x5>\t1: R_X86_64_PLT32\t.text.unlikely._ZN3bar17hE-0x4\n";
    assert!(parse(cold)["umirope_wrap_sweep"].refs.contains(&("_ZN3bar17hE".to_string(), true)));
}

#[test]
fn exported_functions_have_no_divide_no_float_and_no_panic() {
    let lib = common::staticlib();
    let objdump = std::env::var_os("OBJDUMP").unwrap_or_else(|| "objdump".into());
    let out = Command::new(&objdump)
        .args(["-drw", "--no-show-raw-insn"])
        .arg(&lib)
        .output()
        .unwrap_or_else(|e| panic!("could not run {objdump:?}: {e}"));
    assert!(out.status.success(), "objdump failed: {}", String::from_utf8_lossy(&out.stderr));
    let dis = String::from_utf8_lossy(&out.stdout);
    assert!(dis.contains("x86-64"), "this check reads x86-64 mnemonics; objdump says:\n{}", &dis[..dis.len().min(400)]);
    let funcs = parse(&dis);
    let table = Command::new(&objdump).arg("-t").arg(&lib).output().expect("objdump -t");
    assert!(table.status.success(), "objdump -t failed: {}", String::from_utf8_lossy(&table.stderr));
    let aliases = aliases(&String::from_utf8_lossy(&table.stdout));
    // a symbol as the disassembly names it (itself, or an alias at its address)
    let labelled = |sym: &str| -> Option<&String> {
        funcs
            .get_key_value(sym)
            .map(|(k, _)| k)
            .or_else(|| aliases.get(sym)?.iter().find_map(|n| funcs.get_key_value(n.as_str()).map(|(k, _)| k)))
    };

    // every function reachable from an exported symbol, with how it was reached
    let roots: Vec<&String> = funcs.keys().filter(|n| n.starts_with("umirope_")).collect();
    assert!(roots.len() >= 30, "only {} umirope_* symbols: {roots:?}", roots.len());
    // every function the header declares is scanned (the wrapping calls,
    // the scenery's and the play verbs among them)
    let header =
        std::fs::read_to_string(common::workspace().join("crates/umirope-ffi/include/umirope.h")).expect("the header");
    // `umirope_name(` anywhere: a declaration (or a call in a comment, of a
    // declared function)
    let declared: BTreeSet<&str> = header
        .match_indices("umirope_")
        .filter_map(|(at, _)| {
            let rest = &header[at..];
            let end = rest.find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))?;
            let before = header[..at].chars().next_back();
            let starts = !before.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_');
            (starts && rest[end..].starts_with('(')).then(|| &rest[..end])
        })
        .collect();
    let missing: Vec<&&str> = declared.iter().filter(|d| !roots.iter().any(|r| r.as_str() == **d)).collect();
    assert!(missing.is_empty(), "declared in the header, not in the library's exports: {missing:?}");
    for f in [
        "umirope_scenery_init",
        "umirope_wrap_step",
        "umirope_wrap_sweep",
        "umirope_wrap_constrain",
        "umirope_push",
        "umirope_pump",
        "umirope_release",
        "umirope_throw",
        "umirope_is_limp",
        "umirope_get_play_state",
    ] {
        assert!(declared.contains(f), "{f} is not declared in the header");
    }
    let mut parent: BTreeMap<&str, &str> = BTreeMap::new();
    let mut queue: VecDeque<&str> = roots.iter().map(|s| s.as_str()).collect();
    let mut seen: BTreeSet<&str> = queue.iter().copied().collect();
    let mut external: BTreeMap<&str, &str> = BTreeMap::new();
    while let Some(name) = queue.pop_front() {
        for (sym, branch) in &funcs[name].refs {
            if let Some(sym) = labelled(sym) {
                if seen.insert(sym) {
                    parent.insert(sym, name);
                    queue.push_back(sym);
                }
            } else if *branch {
                external.entry(sym).or_insert(name);
            }
        }
    }
    let path = |n: &str| call_path(&parent, n);

    let mut bad = Vec::new();
    let (mut insns, mut muls) = (0, 0);
    for &name in &seen {
        if is_panic(name) {
            bad.push(format!("panic path: {}", path(name)));
        }
        for (m, text) in &funcs[name].insns {
            insns += 1;
            if m.starts_with("imul") || m.starts_with("mul") && !m.starts_with("mulx") {
                muls += 1;
            }
            if is_divide(m) {
                bad.push(format!("divide `{text}` in {}", path(name)));
            } else if is_float(m) {
                bad.push(format!("floating point `{text}` in {}", path(name)));
            }
        }
    }
    for (sym, from) in &external {
        if !EXTERNAL_OK.contains(sym) {
            bad.push(format!("call out of the library to `{sym}` from {}", path(from)));
        }
    }
    eprintln!(
        "machine code of {}: {} exported umirope_* functions ({} declared in the header), {} functions \
         reachable, {} instructions scanned, {} integer multiplies, external calls {:?}; {} findings",
        lib.display(),
        roots.len(),
        declared.len(),
        seen.len(),
        insns,
        muls,
        external.keys().collect::<Vec<_>>(),
        bad.len()
    );
    for b in &bad {
        eprintln!("  {b}");
    }
    assert!(bad.is_empty(), "{} findings (divide, float, panic or foreign call):\n{}", bad.len(), bad.join("\n"));
}
