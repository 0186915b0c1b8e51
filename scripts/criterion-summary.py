#!/usr/bin/env python3
"""Prints criterion's latest estimates as a Markdown table.

    scripts/criterion-summary.py [target/criterion] > docs/report/criterion.md
    scripts/criterion-summary.py target/criterion --only peers/ \
        --ratio-to "peers/plain f64" > docs/report/peers.md

`--only PREFIX` keeps the benchmarks whose id starts with it, `--skip
PREFIX` leaves them out; each
`--ratio-to ID` adds a column: the mean divided by that benchmark's mean.

Each row is one benchmark (group/name) with criterion's point estimate of
the mean and its 95% confidence interval, from `new/estimates.json` of the
last `cargo bench` run. Times are per iteration as the bench defines it.
"""
import json
import os
import platform
import sys
import time


def fmt(ns):
    if ns >= 1e6:
        return f"{ns / 1e6:.2f} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.2f} µs"
    return f"{ns:.2f} ns"


def main():
    args = sys.argv[1:]
    only, skip, ratio_to, root = "", [], [], "target/criterion"
    while args:
        a = args.pop(0)
        if a == "--only":
            only = args.pop(0)
        elif a == "--skip":
            skip.append(args.pop(0))
        elif a == "--ratio-to":
            ratio_to.append(args.pop(0))
        else:
            root = a
    rows = []
    for dirpath, _dirs, files in os.walk(root):
        if os.path.basename(dirpath) != "new" or "estimates.json" not in files:
            continue
        with open(os.path.join(dirpath, "benchmark.json")) as f:
            bench = json.load(f)
        with open(os.path.join(dirpath, "estimates.json")) as f:
            est = json.load(f)
        mean = est["mean"]
        rows.append((bench.get("full_id", dirpath), mean["point_estimate"],
                     mean["confidence_interval"]["lower_bound"], mean["confidence_interval"]["upper_bound"]))
    rows = sorted(r for r in rows if r[0].startswith(only) and not any(r[0].startswith(k) for k in skip))
    base = {n: m for n, m, _lo, _hi in rows}
    missing = [b for b in ratio_to if b not in base]
    if missing:
        sys.exit(f"criterion-summary: no estimate for {missing} under {root}")
    cpu = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next((l.split(":", 1)[1].strip() for l in f if l.startswith("model name")), cpu)
    except OSError:
        pass
    print(f"Criterion estimates of the last `cargo bench` run, summarised by `scripts/criterion-summary.py` "
          f"on {time.strftime('%Y-%m-%d', time.gmtime())}, {cpu} ({os.cpu_count()} cores), {platform.system()}.")
    print("Mean time per iteration with its 95% confidence interval (an iteration is what the bench says: "
          "`step` benches step a rope 100 frames).\n")
    print("| benchmark | mean | 95% CI |" + "".join(f" × {b} |" for b in ratio_to))
    print("|---|---:|---|" + "---:|" * len(ratio_to))
    for name, m, lo, hi in rows:
        ratios = "".join(f" {m / base[b]:.2f} |" for b in ratio_to)
        print(f"| {name} | {fmt(m)} | {fmt(lo)} – {fmt(hi)} |{ratios}")


if __name__ == "__main__":
    main()
