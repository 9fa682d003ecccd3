#!/usr/bin/env python3
"""Plot bench_hybrid_chain's Google Benchmark JSON: ns per forward-dynamics call against the
number k of lambda modules, log-log, one line per method; prints the table and the crossovers.

    build/native/bench/bench_hybrid_chain --benchmark_format=json > fd_chain.json
    scripts/plot_fd_chain.py fd_chain.json [-o docs/img/fd_chain.png] [--time cpu|real]
"""
import argparse
import json
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SCALE_TO_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def load(path, which):
    with open(path) as f:
        data = json.load(f)
    series = defaultdict(dict)  # method -> {k: ns}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])  # fd_chain/<method>/<k>
        parts = name.split("/")
        if len(parts) < 3 or parts[0] != "fd_chain":
            continue
        ns = b[which + "_time"] * SCALE_TO_NS[b.get("time_unit", "ns")]
        series[parts[1]][int(parts[2])] = ns
    return data.get("context", {}), series


def crossover(series, a, b):
    """(last k where a is at least as fast, first k from which b is faster at every larger k)."""
    ks = sorted(set(series[a]) & set(series[b]))
    before = None
    for k in ks:
        if series[b][k] >= series[a][k]:
            before = k
    after = next((k for k in ks if before is None or k > before), None)
    return before, after


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("json")
    ap.add_argument("-o", "--output", default="docs/img/fd_chain.png")
    ap.add_argument("--time", choices=["cpu", "real"], default="cpu")
    args = ap.parse_args()
    context, series = load(args.json, args.time)
    if not series:
        sys.exit(f"{args.json}: no fd_chain benchmarks")
    methods = sorted(series)
    ks = sorted(set().union(*(series[m].keys() for m in methods)))

    print("k".rjust(5) + "".join(m.rjust(14) for m in methods) + f"   [{args.time} ns per call]")
    for k in ks:
        print(str(k).rjust(5) + "".join((f"{series[m][k]:.0f}" if k in series[m] else "-").rjust(14) for m in methods))
    if "direct" in series:
        for m in methods:
            if m == "direct":
                continue
            before, after = crossover(series, "direct", m)
            if after is None:
                print(f"{m}: not faster than direct for all k up to {ks[-1]}")
            elif before is None:
                print(f"{m}: faster than direct for every k >= {after}")
            else:
                print(f"{m}: faster than direct for every k >= {after} (last k where direct is as fast: {before})")

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for m in methods:
        k = sorted(series[m])
        ax.loglog(k, [series[m][x] for x in k], "o-", label=m)
    ax.set_xscale("log", base=2)
    ax.set_xlabel("lambda modules in series k  (n = 3k, m = k)")
    ax.set_ylabel(f"{args.time} time per forward-dynamics call [ns]")
    cpus = context.get("num_cpus", "?")
    mhz = context.get("mhz_per_cpu", "?")
    ax.set_title(f"Forward dynamics of a lambda chain ({cpus} CPUs @ {mhz} MHz, shared)", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
