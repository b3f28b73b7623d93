#!/usr/bin/env bash
# Redraws every golden file from the commands that make it, with the binaries in build/bin:
#   tools/pe_view/example.png  the README's example picture (its two commands, as the README shows
#                              them; test_readme_example compares them pixel for pixel).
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
echo "rebaseline: changed golden files:"
git status --short -- tools/pe_view/example.png
