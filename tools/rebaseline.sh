#!/usr/bin/env bash
# Redraws every golden file from the commands that make it, with the binaries in build/bin:
#   tools/pe_view/example.png  the README's example picture (its two commands, as the README shows
#                              them; test_readme_example compares them pixel for pixel).
#   tests/integration/data/episode_digests.txt  the determinism guard's named set: pe_sim's digests
#                              of every frame, command and state (test_integration compares them).
# Use it only in a commit whose message starts "behaviour change:" and lists what it changed.
set -euo pipefail
cd "$(dirname "$0")/.."
for bin in build/bin/pe_run build/bin/pe_view; do
  [[ -x "$bin" ]] || { echo "rebaseline: $bin is missing: build first (tools/setup.sh)" >&2; exit 2; }
done
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
build/bin/pe_run maps/scenarios/arena_0pct.yaml --seed 5 --log "$tmp/episode.lcmlog" > /dev/null
build/bin/pe_view --log "$tmp/episode.lcmlog" --png tools/pe_view/example.png --at 10
digests=tests/integration/data/episode_digests.txt
{
  echo "# scenario seed sensors motor truth: written by tools/rebaseline.sh; see episode_digest.hpp"
  for scenario in arena_0pct arena_10pct arena_20pct; do
    for seed in 1 2 3 4 5; do echo "$scenario $seed"; done
  done
  echo "open 1"
} | while read -r scenario seed; do
  if [[ "$scenario" == "#"* ]]; then echo "$scenario $seed"; continue; fi
  line="$(build/bin/pe_run "maps/scenarios/$scenario.yaml" --seed "$seed" | tail -n 1)"
  d="$(echo "$line" | grep -o '"digest":{[^}]*}')" || { echo "rebaseline: no digest: $line" >&2; exit 1; }
  hex() { echo "$d" | grep -o "\"$1\":\"[0-9a-f]*\"" | cut -d'"' -f4; }
  echo "$scenario $seed $(hex sensors) $(hex motor) $(hex truth)"
done > "$tmp/digests.txt"
mv "$tmp/digests.txt" "$digests"
echo "rebaseline: changed golden files:"
git status --short -- tools/pe_view/example.png "$digests"
