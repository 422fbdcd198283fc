#!/usr/bin/env python3
"""Turns crspline_bench's JSON output into the Markdown tables of bench/README.md.

    python3 bench/make_table.py results.json > table.md

Takes the median of the repetitions of every benchmark and divides it by the
store-only kernel and by GLM's per-segment loop of the same run (same vector
type, and same N for GLM).
"""
import json
import sys
from collections import defaultdict


def medians(path):
    with open(path) as f:
        data = json.load(f)
    rates = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        # name: kind/vector/N
        rates[name] = b["items_per_second"]
    return data.get("context", {}), rates


def main():
    context, rates = medians(sys.argv[1])
    table = defaultdict(dict)  # vector -> kind -> N -> rate
    for name, rate in rates.items():
        kind, vector, n = name.split("/")
        table[vector].setdefault(kind, {})[int(n)] = rate
    print(f"Machine: {context.get('num_cpus', '?')} CPUs at {context.get('mhz_per_cpu', '?')} MHz, "
          f"library build type {context.get('library_build_type', '?')}; "
          f"{context.get('date', '')}\n")
    order = ["store_only", "plain_loop", "glm_catmull_rom", "boost_sequential", "boost_random",
             "sample_uniform", "sample_centripetal", "sample_derivative_uniform",
             "evaluate_sorted_centripetal", "evaluate_random_centripetal",
             "single_point_uniform", "single_point_random_centripetal", "construct_centripetal"]
    for vector in ["vec3", "dvec3", "vec2", "dvec2", "vec4", "dvec4"]:
        if vector not in table:
            continue
        rows = table[vector]
        store = rows.get("store_only", {}).get(0)
        print(f"### {vector}\n")
        print("| benchmark | N | M items/s | ÷ store-only | ÷ GLM loop |")
        print("| --- | ---: | ---: | ---: | ---: |")
        for kind in order:
            for n in sorted(rows.get(kind, {})):
                rate = rows[kind][n]
                glm = rows.get("glm_catmull_rom", {}).get(n)
                construct = kind.startswith("construct")
                vs_store = "" if construct or not store else f"{rate / store:.2f}"
                vs_glm = "" if construct or not glm else f"{rate / glm:.2f}"
                shown_n = "" if kind == "store_only" else str(n)
                print(f"| {kind} | {shown_n} | {rate / 1e6:,.1f} | {vs_store} | {vs_glm} |")
        print()


if __name__ == "__main__":
    main()
