#!/usr/bin/env python3
"""Turns crspline_bench's JSON output into the Markdown of bench/README.md.

    python3 bench/make_table.py bench/results/latest.json
    python3 bench/make_table.py --construction bench/results/construction.json
    python3 bench/make_table.py --core bench/results/latest.json bench/results/construction.json
    python3 bench/make_table.py --sample bench/results/sample_2026-12-23.json

Uses the median of the repetitions of every benchmark and divides it by the
store-only kernel, by GLM's per-segment loop and by Boost.Math's catmull_rom
of the same run (same vector type; same N for GLM and Boost; GLM's and
Boost's random parameters for crspline's random ones). Then checks the
targets of the throughput and scale issues, and for construction those of
the lean-core issue.
"""
import json
import sys
from collections import defaultdict

ORDER = ["store_only", "sample_read_floor", "random_read_floor", "plain_loop", "glm_catmull_rom", "glm_catmull_rom_random",
         "boost_sequential", "boost_random",
         "sample_uniform", "sample_centripetal", "sample_derivative_uniform",
         "evaluate_sorted_centripetal", "evaluate_random_uniform", "evaluate_random_centripetal",
         "single_point_uniform", "single_point_random_uniform", "single_point_random_centripetal"]
VECTORS = ["vec3", "dvec3", "vec2", "dvec2", "vec4", "dvec4"]


def load(path):
    with open(path) as f:
        data = json.load(f)
    table = defaultdict(lambda: defaultdict(dict))  # vector -> kind -> N -> rate
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        parts = b.get("run_name", b["name"]).split("/")
        kind, vector, n = parts if len(parts) == 3 else (parts[0], "", "0")
        if vector not in VECTORS:  # the layout and prefetch-distance families: --core
            vector = "core"
            kind = parts[0] + "/" + parts[1]
        table[vector][kind][int(n)] = b["items_per_second"]
    return data.get("context", {}), table


def boost_for(rows, kind, n):
    if not kind.startswith(("sample", "evaluate", "single_point")):
        return None
    return rows["boost_random" if "random" in kind else "boost_sequential"].get(n)


def print_tables(table):
    for vector in VECTORS:
        if vector not in table:
            continue
        rows = table[vector]
        store = rows["store_only"].get(0)
        print(f"### {vector}\n")
        print("| benchmark | N | M items/s | ÷ store-only | ÷ GLM loop | ÷ Boost |")
        print("| --- | ---: | ---: | ---: | ---: | ---: |")
        for kind in ORDER:
            for n in sorted(rows.get(kind, {})):
                rate = rows[kind][n]
                construct = kind.startswith("construct")
                glm = rows["glm_catmull_rom_random" if "random" in kind
                           else "glm_catmull_rom"].get(n)
                boost = boost_for(rows, kind, n)
                cells = [
                    "" if construct or not store else f"{rate / store:.2f}",
                    "" if construct or not glm else f"{rate / glm:.2f}",
                    "" if not boost else f"{rate / boost:.1f}",
                ]
                shown_n = "" if kind == "store_only" else str(n)
                print(f"| {kind} | {shown_n} | {rate / 1e6:,.1f} | " + " | ".join(cells) + " |")
        print()


def print_targets(table):
    print("### Targets (N = 1,024 unless stated)\n")
    print("| target | vec3 | dvec3 |")
    print("| --- | --- | --- |")

    def row(label, check):
        cells = []
        for vector in ["vec3", "dvec3"]:
            rows = table[vector]
            value, goal = check(rows)
            mark = "met" if value >= goal else "**not met**"
            cells.append(f"{value:.2f} (goal {goal:g}): {mark}")
        print(f"| {label} | " + " | ".join(cells) + " |")

    store = lambda r: r["store_only"][0]
    row("sample ÷ store-only", lambda r: (r["sample_uniform"][1024] / store(r), 0.40))
    row("sample ÷ GLM loop", lambda r: (r["sample_uniform"][1024] / r["glm_catmull_rom"][1024], 5))
    row("sample ÷ Boost", lambda r: (r["sample_uniform"][1024] / r["boost_sequential"][1024], 15))
    row("sorted centripetal evaluate ÷ store-only",
        lambda r: (r["evaluate_sorted_centripetal"][1024] / store(r), 0.25))
    row("random single point, centripetal, N = 65,536, ÷ Boost random",
        lambda r: (r["single_point_random_centripetal"][65536] / r["boost_random"][65536], 10))
    row("first derivative rate ÷ position rate (goal: cost within 1.25x)",
        lambda r: (r["sample_derivative_uniform"][1024] / r["sample_uniform"][1024], 0.8))
    row("single point ÷ GLM per-segment call",
        lambda r: (r["single_point_uniform"][1024] / r["glm_catmull_rom"][1024], 0.95))
    print()


def print_scale_targets(table):
    """The scale issue's targets, vec3 float (and double to its own store-only loop)."""
    rows = table["vec3"]
    store = rows["store_only"][0]
    glm_random = rows["glm_catmull_rom_random"]
    checks = []
    for n, goal in [(65536, 0.5), (1048576, 0.2)]:
        for kind in ["sample_uniform", "sample_centripetal"]:
            checks.append((f"`{kind}` ÷ store-only, N = {n:,}", rows[kind][n] / store, goal))
    for n in [65536, 1048576]:
        checks.append((f"random `position`, uniform, ÷ GLM random loop, N = {n:,}",
                       rows["single_point_random_uniform"][n] / glm_random[n], 1.0))
        checks.append((f"random `position`, centripetal, ÷ GLM random loop, N = {n:,}",
                       rows["single_point_random_centripetal"][n] / glm_random[n], 0.7))
        checks.append((f"random `evaluate`, centripetal, ÷ GLM random loop, N = {n:,}",
                       rows["evaluate_random_centripetal"][n] / glm_random[n], 2.0))
    for n in sorted(rows["evaluate_sorted_centripetal"]):
        checks.append((f"sorted `evaluate` ÷ store-only, N = {n:,}",
                       rows["evaluate_sorted_centripetal"][n] / store, 0.25))
    for n in sorted(rows["sample_derivative_uniform"]):
        checks.append((f"first derivative ÷ position (`sample`), N = {n:,}",
                       rows["sample_derivative_uniform"][n] / rows["sample_uniform"][n], 0.8))
    double = table.get("dvec3", {})
    if double:
        store_double = double["store_only"][0]
        for n, goal in [(65536, 0.5), (1048576, 0.2)]:
            for kind in ["sample_uniform", "sample_centripetal"]:
                checks.append((f"dvec3 `{kind}` ÷ its store-only, N = {n:,}",
                               double[kind][n] / store_double, goal))
        for n in sorted(double["evaluate_sorted_centripetal"]):
            checks.append((f"dvec3 sorted `evaluate` ÷ its store-only, N = {n:,}",
                           double["evaluate_sorted_centripetal"][n] / store_double, 0.25))
    print("### Scale targets (vec3 float, and dvec3 to its own store-only kernel)\n")
    print("| target | measured | goal | |")
    print("| --- | ---: | ---: | --- |")
    for label, value, goal in checks:
        mark = "met" if value >= goal else "**not met**"
        print(f"| {label} | {value:.2f} | {goal:g} | {mark} |")
    print()
    if "random_read_floor" in rows:
        print("### What the curve's bytes allow (vec3 float)\n")
        print("| floor | N = 65,536 | N = 1,048,576 |")
        print("| --- | ---: | ---: |")
        cells = [f"{rows['random_read_floor'][n] / glm_random[n]:.2f}" for n in [65536, 1048576]]
        print("| reading a random segment's point and coefficients ÷ GLM random loop | "
              + " | ".join(cells) + " |")
        cells = [f"{rows['sample_read_floor'][n] / store:.2f}" for n in [65536, 1048576]]
        print("| reading every segment once and writing the samples ÷ store-only | "
              + " | ".join(cells) + " |")
        print()


def print_construction(path):
    """crspline_construction_bench: build rates beside Boost.Math's, heap per segment, and
    how the cost per point grows from the smallest N to the largest."""
    rate, heap = construction_rates(path)
    for suffix, kinds in [("", ["fresh_memory", "store_floor", "boost_build", "crspline_build",
                                "measured_build"]),
                          ("_double", ["boost_build", "crspline_build", "measured_build"])]:
        base = "boost_build" + suffix
        if base not in rate:
            continue
        sizes = sorted(rate[base])
        print("| build | N | M points/s | ÷ Boost.Math | heap bytes per segment |")
        print("| --- | ---: | ---: | ---: | ---: |")
        for kind in kinds:
            name = kind if kind in ("fresh_memory", "store_floor") else kind + suffix
            if name not in rate:
                continue
            for n in sizes:
                ratio = rate[name][n] / rate[base][n]
                print(f"| {name} | {n:,} | {rate[name][n] / 1e6:,.2f} | {ratio:.3f} | "
                      f"{heap[name][n]:.1f} |")
        print()
        print("| cost per point, N = {:,} ÷ N = {:,} | growth |".format(sizes[-1], sizes[0]))
        print("| --- | ---: |")
        for kind in ["boost_build", "crspline_build", "measured_build"]:
            name = kind + suffix
            print(f"| {name} | {rate[name][sizes[0]] / rate[name][sizes[-1]]:.2f}x |")
        print()
        if suffix == "_double" and 1048576 in sizes and sizes[-1] != 1048576:
            print("| cost per point, N = 1,048,576 ÷ N = 1,024 | growth |")
            print("| --- | ---: |")
            for kind in ["boost_build", "crspline_build", "measured_build"]:
                name = kind + suffix
                print(f"| {name} | {rate[name][1024] / rate[name][1048576]:.2f}x |")
            print()
    sizes = sorted(rate["boost_pchip_build"]) if "boost_pchip_build" in rate else []
    # Animation channels (double scalars): each rule beside the Boost.Math
    # constructor closest to it (Boost has no C2 spline on uneven knots).
    pairs = [("pchip_build", "boost_pchip_build"), ("akima_build", "boost_makima_build"),
             ("cubic_spline_build", "boost_pchip_build")]
    if all(a in rate and b in rate for a, b in pairs):
        print("| channel build | N | M points/s | baseline | ÷ baseline | heap bytes per segment |")
        print("| --- | ---: | ---: | --- | ---: | ---: |")
        for kind, base in pairs + [("boost_pchip_build", None), ("boost_makima_build", None)]:
            for n in sizes:
                ratio = f"{rate[kind][n] / rate[base][n]:.3f}" if base else ""
                print(f"| {kind} | {n:,} | {rate[kind][n] / 1e6:,.2f} | {base or ''} | {ratio} | "
                      f"{heap[kind][n]:.1f} |")
        print()


def construction_rates(path):
    with open(path) as f:
        data = json.load(f)
    rate = defaultdict(dict)
    heap = defaultdict(dict)
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        kind, n = b.get("run_name", b["name"]).split("/")
        rate[kind][int(n)] = b["items_per_second"]
        heap[kind][int(n)] = b.get("heap_bytes_per_segment", 0)
    return rate, heap


def print_core(results, construction):
    """The targets of the core issue (#22), vec3 float, from one evaluation run and one
    construction run, and the two layouts and the prefetch distances beside them."""
    _, table = load(results)
    rows = table["vec3"]
    rate, heap = construction_rates(construction)
    glm = rows["glm_catmull_rom_random"]

    def line(label, value, goal, met):
        print(f"| {label} | {value} | {goal} | {'met' if met else '**not met**'} |")

    print("| target (vec3 float) | measured | goal | |")
    print("| --- | ---: | ---: | --- |")
    for n in sorted(rate.get("crspline_build", {})):
        per_point = heap["crspline_build"][n] * (n - 1) / n
        goal = 32 if n >= 65536 else 80
        line(f"bytes held per control point, centripetal, N = {n:,}", f"{per_point:.1f}",
             f"≤ {goal}", per_point <= goal)
    for kind, goals in [("evaluate_random_uniform", {65536: 1.0, 1048576: 2.0}),
                        ("evaluate_random_centripetal", {65536: 0.8, 1048576: 1.2})]:
        for n, goal in goals.items():
            r = rows[kind][n] / glm[n]
            line(f"`{kind}` ÷ GLM's random loop, N = {n:,}", f"{r:.2f}", f"≥ {goal}", r >= goal)
    for batch, single in [("evaluate_random_uniform", "single_point_random_uniform"),
                          ("evaluate_random_centripetal", "single_point_random_centripetal")]:
        for n in sorted(rows[batch]):
            r = rows[batch][n] / rows[single][n]
            line(f"`{batch}` ÷ a loop of `position`, N = {n:,}", f"{r:.2f}", "≥ 1.0", r >= 1.0)
    for kind, goal in [("single_point_random_uniform", 0.8), ("single_point_random_centripetal", 0.5)]:
        for n in sorted(rows[kind]):
            r = rows[kind][n] / glm[n]
            g = 1.2 if kind.endswith("uniform") and n <= 1024 else goal
            line(f"`{kind}` ÷ GLM's random loop, N = {n:,}", f"{r:.2f}", f"≥ {g}", r >= g)
    for kind in ["sample_uniform", "sample_centripetal"]:
        for n in sorted(rows[kind]):
            r = rows[kind][n] / rows["sample_read_floor"][n]
            line(f"`{kind}` ÷ its layout's read floor, N = {n:,}", f"{r:.2f}", "≥ 0.67",
                 r >= 1 / 1.5)
    if "boost_build" in rate:
        for n in sorted(rate["boost_build"]):
            r = rate["crspline_build"][n] / rate["boost_build"][n]
            line(f"`crspline_build` ÷ Boost.Math's constructor, N = {n:,}", f"{r:.2f}", "≥ 0.5",
                 r >= 0.5)
        sizes = sorted(rate["crspline_build"])
        growth = rate["crspline_build"][sizes[0]] / rate["crspline_build"][sizes[-1]]
        line(f"build cost per point, N = {sizes[-1]:,} ÷ N = {sizes[0]:,}", f"{growth:.2f}x",
             "≤ 1.5x", growth <= 1.5)
    print()
    core = table.get("core", {})
    floors = sorted(k for k in core if k.startswith("centripetal_read_floor"))
    if floors and "glm_catmull_rom_random_prefetched" in rows:
        # The floors under the targets, and the measured rows they bound.
        sizes = sorted(core[floors[0]])
        print("| ÷ GLM's random loop | " + " | ".join(f"{n:,}" for n in sizes) + " |")
        print("| --- |" + " ---: |" * len(sizes))
        named = [(k, core[k]) for k in floors] + [
            (k, rows[k]) for k in ["evaluate_random_centripetal", "single_point_random_centripetal",
                                   "glm_catmull_rom_random_prefetched", "evaluate_random_uniform"]]
        for k, r in named:
            print(f"| {k} | " + " | ".join(f"{r[n] / glm[n]:.2f}" for n in sizes) + " |")
        print()
    layouts = sorted(k for k in core if k.startswith("layout_single"))
    if layouts:
        sizes = sorted(next(iter(core[layouts[0]].values())) and core[layouts[0]])
        print("| random `position`, M/s | " + " | ".join(f"{n:,}" for n in sizes) + " |")
        print("| --- |" + " ---: |" * len(sizes))
        for k in layouts:
            print(f"| {k.replace('layout_single_random_', '')} | " +
                  " | ".join(f"{core[k][n] / 1e6:,.1f}" for n in sizes) + " |")
        print()
    if "playback_forward/cursor" in core:
        sizes = sorted(core["playback_forward/cursor"])
        print("| forward playback, centripetal | " + " | ".join(f"{n:,}" for n in sizes) + " |")
        print("| --- |" + " ---: |" * len(sizes))
        for k in ["playback_forward/cursor", "playback_forward/lookup"]:
            print(f"| {k.split('/')[1]}, M/s | " +
                  " | ".join(f"{core[k][n] / 1e6:,.1f}" for n in sizes) + " |")
        print("| cursor ÷ lookup | " + " | ".join(
            f"{core['playback_forward/cursor'][n] / core['playback_forward/lookup'][n]:.2f}"
            for n in sizes) + " |")
        print()
    distances = sorted(k for k in core if k.startswith("scattered"))
    if distances:
        sizes = sorted(core[distances[0]])
        print("| scattered pipeline, M/s | " + " | ".join(f"{n:,}" for n in sizes) + " |")
        print("| --- |" + " ---: |" * len(sizes))
        for k in distances:
            print(f"| {k} | " + " | ".join(f"{core[k][n] / 1e6:,.1f}" for n in sizes) + " |")
        print()


def print_sample(path):
    """sample on vec3 and dvec3 against its layout's read floor and the store-only kernel."""
    _, table = load(path)
    for vector in ["vec3", "dvec3"]:
        rows = table[vector]
        store = rows["store_only"][0]
        sizes = sorted(rows["sample_read_floor"])
        print(f"| {vector} | " + " | ".join(f"{n:,}" for n in sizes) + " |")
        print("| --- |" + " ---: |" * len(sizes))
        for kind in ["sample_uniform", "sample_centripetal"]:
            print(f"| `{kind}`, M/s | " + " | ".join(f"{rows[kind][n] / 1e6:,.0f}" for n in sizes) + " |")
            print(f"| `{kind}` ÷ its layout's read floor | "
                  + " | ".join(f"{rows[kind][n] / rows['sample_read_floor'][n]:.2f}" for n in sizes) + " |")
            print(f"| `{kind}` ÷ store-only | "
                  + " | ".join(f"{rows[kind][n] / store:.2f}" for n in sizes) + " |")
        print()
    # The arithmetic floor in the caches: Horner's multiply-adds and the stores.
    if all("cubic_floor" in table[v] for v in ["vec3", "dvec3"]):
        print("| in the caches | vec3 | dvec3 |")
        print("| --- | ---: | ---: |")
        floor = {v: table[v]["cubic_floor"][0] for v in ["vec3", "dvec3"]}
        store = {v: table[v]["store_only"][0] for v in ["vec3", "dvec3"]}
        print("| `cubic_floor` ÷ store-only | "
              + " | ".join(f"{floor[v] / store[v]:.2f}" for v in ["vec3", "dvec3"]) + " |")
        for kind in ["sample_uniform", "sample_centripetal"]:
            for n in [16, 1024]:
                print(f"| `{kind}` ÷ `cubic_floor`, N = {n:,} | "
                      + " | ".join(f"{table[v][kind][n] / floor[v]:.2f}" for v in ["vec3", "dvec3"])
                      + " |")
        print()


def main():
    if sys.argv[1] == "--sample":
        print_sample(sys.argv[2])
        return
    if sys.argv[1] == "--construction":
        print_construction(sys.argv[2])
        return
    if sys.argv[1] == "--core":
        print_core(sys.argv[2], sys.argv[3])
        return
    context, table = load(sys.argv[1])
    print(f"Machine: {context.get('num_cpus', '?')} CPUs at {context.get('mhz_per_cpu', '?')} MHz; "
          f"run {context.get('date', '')}\n")
    print_targets(table)
    print_scale_targets(table)
    print_tables(table)


if __name__ == "__main__":
    main()
