#!/usr/bin/env bash
# Rewrites the fuzz targets' seeds in tests/fuzz/corpus/ from the current message definitions and
# file formats (tests/fuzz/make_seeds.cpp), with the fuzz_make_seeds of build/. Run it in the
# commit that changes a message (lcmtypes/README.md, "Version history"): FuzzReplay.
# MessageSeedsAreOfTheCurrentMessages fails until the message seeds are regenerated. The crash
# inputs (crash-*) are the fuzzers' finds and are kept as they are.
# Usage: tools/regen_fuzz_corpus.sh [TARGET...]   (default: every target)
set -euo pipefail
cd "$(dirname "$0")/.."
[[ -f build/CMakeCache.txt ]] || { echo "regen_fuzz_corpus: build/ is not configured: run tools/setup.sh first" >&2; exit 2; }
cmake --build build --target fuzz_make_seeds >/dev/null
build/bin/fuzz_make_seeds tests/fuzz/corpus "$@"
echo "regen_fuzz_corpus: changed seeds:"
git status --short -- tests/fuzz/corpus
