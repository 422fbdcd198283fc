#!/usr/bin/env bash
# Instructions per sample of each kernel in instruction_counts.cpp, counted
# by callgrind (repeatable on a busy machine). Run from the repository root
# after `cmake --workflow --preset bench`.
set -euo pipefail
# Prints a Markdown table: one row a kernel, one column a number of points.
program=${1:-build/bench/bench/crspline_instruction_counts}
samples=1000000
sizes=(1024 65536 1048576)
printf '| kernel |'; for n in "${sizes[@]}"; do printf ' N = %s |' "$n"; done; printf '\n'
printf '| --- |'; for n in "${sizes[@]}"; do printf ' ---: |'; done; printf '\n'
for kernel in store_only glm sample sample_derivative evaluate single_point; do
  printf '| %s |' "$kernel"
  for n in "${sizes[@]}"; do
    out=$(mktemp)
    valgrind --tool=callgrind --toggle-collect="*count_${kernel}(*" --callgrind-out-file="$out" \
      "$program" "$n" > /dev/null 2> "$out.log"
    total=$(grep -E 'Collected' "$out.log" | awk '{print $4}')
    awk -v t="$total" -v s="$samples" 'BEGIN { printf " %.2f |", t / s }'
    rm -f "$out" "$out.log"
  done
  printf '\n'
done
