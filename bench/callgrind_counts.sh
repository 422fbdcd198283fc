#!/usr/bin/env bash
# Instructions per sample of each kernel in instruction_counts.cpp, counted
# by callgrind (repeatable on a busy machine). Run from the repository root
# after `cmake --workflow --preset bench`.
set -euo pipefail
program=${1:-build/bench/bench/crspline_instruction_counts}
samples=1000000
for kernel in store_only glm sample sample_derivative evaluate single_point; do
  out=$(mktemp)
  valgrind --tool=callgrind --toggle-collect="*count_${kernel}*" --callgrind-out-file="$out" \
    "$program" > /dev/null 2> "$out.log"
  total=$(grep -E 'Collected' "$out.log" | awk '{print $4}')
  awk -v k="$kernel" -v t="$total" -v n="$samples" 'BEGIN { printf "%-18s %6.2f instructions/sample\n", k, t / n }'
  rm -f "$out" "$out.log"
done
