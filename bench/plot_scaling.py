#!/usr/bin/env python3
"""Draws how evaluation throughput changes with the number of control points, from
crspline_bench's JSON output: samples per second against N, both axes logarithmic, one
line per kernel, crspline's in colour and the baselines of the same run in grey.

    python3 bench/plot_scaling.py bench/results/latest.json -o bench/scaling.svg [--vector vec3]

Left: the batch calls (sample, evaluate) beside the store-only kernel, GLM's loop and
Boost.Math. Right: one call per point (position) beside GLM's loop at the same
parameters. Each panel's legend lists its lines from the fastest at the largest N
down. The medians of the repetitions are drawn; only the standard library is used.
"""
import argparse
import json
import math
from collections import defaultdict

WIDTH, HEIGHT = 1240, 560
TOP, BOTTOM = 92, 62
PANEL_W = 330
LEFTS = [80, 80 + PANEL_W + 245]
Y_LO, Y_HI = 1e6, 1e10

BATCH = [
    ("sample_uniform", "sample, uniform knots", "#1f77b4"),
    ("sample_centripetal", "sample, centripetal", "#d62728"),
    ("evaluate_sorted_centripetal", "evaluate, sorted", "#2ca02c"),
    ("evaluate_random_uniform", "evaluate, random, uniform", "#ff7f0e"),
    ("evaluate_random_centripetal", "evaluate, random, centripetal", "#9467bd"),
]
SINGLE = [
    ("single_point_uniform", "position, in order, uniform", "#1f77b4"),
    ("single_point_random_uniform", "position, random, uniform", "#ff7f0e"),
    ("single_point_random_centripetal", "position, random, centripetal", "#d62728"),
]
BATCH_BASE = [
    ("store_only", "store-only loop", "2,0"),
    ("sample_read_floor", "floor: curve read once", "1,2"),
    ("glm_catmull_rom", "GLM loop, in order", "7,4"),
    ("glm_catmull_rom_random", "GLM loop, random", "2,4"),
    ("boost_sequential", "Boost.Math, in order", "10,3,2,3"),
]
SINGLE_BASE = [
    ("random_read_floor", "floor: a segment read", "1,2"),
    ("glm_catmull_rom", "GLM loop, in order", "7,4"),
    ("glm_catmull_rom_random", "GLM loop, random", "2,4"),
    ("boost_random", "Boost.Math, random", "10,3,2,3"),
]


def load(path, vector):
    with open(path) as f:
        data = json.load(f)
    rates = defaultdict(dict)
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        kind, vec, n = b.get("run_name", b["name"]).split("/")
        if vec == vector:
            rates[kind][int(n)] = b["items_per_second"]
    return data.get("context", {}), rates


def panel(out, left, sizes, rates, lines, baselines, title):
    right = left + PANEL_W
    x_lo, x_hi = math.log10(sizes[0]), math.log10(sizes[-1])

    def px(n):
        return left + (math.log10(n) - x_lo) / (x_hi - x_lo) * PANEL_W

    def py(rate):
        rate = min(max(rate, Y_LO), Y_HI)
        frac = (math.log10(rate) - math.log10(Y_LO)) / (math.log10(Y_HI) - math.log10(Y_LO))
        return HEIGHT - BOTTOM - frac * (HEIGHT - TOP - BOTTOM)

    bottom = HEIGHT - BOTTOM
    out.append(f'<text x="{left}" y="{TOP - 14}" font-size="15" font-weight="bold">{title}</text>')
    out.append(f'<rect x="{left}" y="{TOP}" width="{PANEL_W}" height="{bottom - TOP}" '
               'fill="none" stroke="#999"/>')
    for e in range(int(math.log10(Y_LO)), int(math.log10(Y_HI)) + 1):
        y = py(10 ** e)
        out.append(f'<line x1="{left}" y1="{y:.1f}" x2="{right}" y2="{y:.1f}" stroke="#e4e4e4"/>')
        label = {6: "1 M", 7: "10 M", 8: "100 M", 9: "1 G", 10: "10 G"}[e]
        out.append(f'<text x="{left - 6}" y="{y + 4:.1f}" font-size="11" '
                   f'text-anchor="end">{label}</text>')
    for n in sizes:
        x = px(n)
        out.append(f'<line x1="{x:.1f}" y1="{TOP}" x2="{x:.1f}" y2="{bottom}" stroke="#e4e4e4"/>')
        out.append(f'<text x="{x:.1f}" y="{bottom + 16}" font-size="11" '
                   f'text-anchor="middle">{n:,}</text>')
    out.append(f'<text x="{left + PANEL_W / 2}" y="{bottom + 36}" font-size="12" '
               'text-anchor="middle">control points N</text>')
    labels = []  # (y at the last point, text, colour, dash, width)
    for kind, text, dash in baselines:
        points = rates.get(kind, {})
        if kind == "store_only" and 0 in points:
            points = {n: points[0] for n in sizes}  # independent of N
        xy = [(px(n), py(points[n])) for n in sizes if n in points]
        if len(xy) < 2:
            continue
        path = " ".join(f"{x:.1f},{y:.1f}" for x, y in xy)
        out.append(f'<polyline points="{path}" fill="none" stroke="#777" stroke-width="1.6" '
                   f'stroke-dasharray="{dash}"/>')
        labels.append((xy[-1][1], text, "#777", dash, 1.6))
    for kind, text, colour in lines:
        points = rates.get(kind, {})
        xy = [(px(n), py(points[n])) for n in sizes if n in points]
        if len(xy) < 2:
            continue
        path = " ".join(f"{x:.1f},{y:.1f}" for x, y in xy)
        out.append(f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="2.6"/>')
        for x, y in xy:
            out.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3.2" fill="{colour}"/>')
        labels.append((xy[-1][1], text, colour, "", 2.6))
    # The legend beside the panel, in the order of the lines at the largest N
    # (top first), each entry drawn as its line is.
    labels.sort()
    for i, (_, text, colour, dash, width) in enumerate(labels):
        y = TOP + 12 + 19 * i
        out.append(f'<line x1="{right + 12}" y1="{y}" x2="{right + 40}" y2="{y}" '
                   f'stroke="{colour}" stroke-width="{width}"'
                   + (f' stroke-dasharray="{dash}"' if dash else "") + "/>")
        out.append(f'<text x="{right + 46}" y="{y + 4}" font-size="12">{text}</text>')


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("json")
    parser.add_argument("-o", "--output", required=True)
    parser.add_argument("--vector", default="vec3")
    args = parser.parse_args()
    context, rates = load(args.json, args.vector)
    sizes = sorted({n for kind in rates.values() for n in kind if n > 0})
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" '
           f'viewBox="0 0 {WIDTH} {HEIGHT}" font-family="sans-serif">',
           f'<rect width="{WIDTH}" height="{HEIGHT}" fill="white"/>',
           f'<text x="{LEFTS[0]}" y="28" font-size="18" font-weight="bold">crspline at scale: '
           f'samples per second against control points ({args.vector}, 1,000,000 samples '
           'a call)</text>',
           f'<text x="{LEFTS[0]}" y="50" font-size="12" fill="#444">Medians of '
           f'{context.get("num_cpus", "?")}-CPU run {context.get("date", "")[:10]}; '
           'crspline in colour, baselines of the same run in grey. Higher is faster. '
           'Curves of 65,536 points and more hold the compact layout.</text>']
    panel(out, LEFTS[0], sizes, rates, BATCH, BATCH_BASE, "Batch calls: sample and evaluate")
    panel(out, LEFTS[1], sizes, rates, SINGLE, SINGLE_BASE, "One call per point: position")
    out.append("</svg>")
    with open(args.output, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
