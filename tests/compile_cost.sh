#!/usr/bin/env bash
# What including a crspline header costs a translation unit, beside GLM's own
# <glm/glm.hpp>: the wall time of `c++ -std=c++20 -fsyntax-only` on a file that
# includes only that header, the best of 5 runs each (taken in turns, so that a
# busy moment does not fall on one header alone), and its ratio to GLM's. Fails
# when a ratio is over its budget: the umbrella header 2.5, hermite_segment.hpp
# 1.3, catmull_rom_curve.hpp 2.0.
#
#   bash tests/compile_cost.sh [compiler]      (default: c++)
set -euo pipefail
cd "$(dirname "$0")/.."

cxx=${1:-c++}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

headers=(glm/glm.hpp crspline/crspline.hpp crspline/hermite_segment.hpp
         crspline/catmull_rom_curve.hpp crspline/measured.hpp)
declare -A budget=([crspline/crspline.hpp]=2.5 [crspline/hermite_segment.hpp]=1.3
                   [crspline/catmull_rom_curve.hpp]=2.0)
declare -A best
for h in "${headers[@]}"; do
  printf '#include <%s>\n' "$h" > "$work/$(echo "$h" | tr / _).cpp"
  best[$h]=999999999999
done

for run in 1 2 3 4 5; do
  for h in "${headers[@]}"; do
    start=$(date +%s%N)
    "$cxx" -std=c++20 -fsyntax-only -I include "$work/$(echo "$h" | tr / _).cpp"
    took=$(($(date +%s%N) - start))
    ((took < best[$h])) && best[$h]=$took
  done
done

glm=${best[glm/glm.hpp]}
over=()
printf '%-34s %8s %7s %7s\n' header seconds '÷ GLM' budget
for h in "${headers[@]}"; do
  ratio=$(awk -v a="${best[$h]}" -v b="$glm" 'BEGIN { printf "%.2f", a / b }')
  limit=${budget[$h]:-}
  printf '%-34s %8.3f %7s %7s\n' "$h" "$(awk -v a="${best[$h]}" 'BEGIN { print a / 1e9 }')" \
    "$ratio" "${limit:--}"
  if [ -n "$limit" ] && awk -v r="$ratio" -v l="$limit" 'BEGIN { exit !(r > l) }'; then
    over+=("<$h> takes ${ratio}x GLM's, over its budget of ${limit}x")
  fi
done
for line in "${over[@]}"; do
  echo "compile cost: $line"
done
((${#over[@]} == 0))
