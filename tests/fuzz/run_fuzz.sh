#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the parser fuzz target with clang (libFuzzer, ASan, UBSan) in a scratch folder and runs it
# for a bounded number of inputs, seeded with the corpus and the broken files.
# usage: run_fuzz.sh SOURCE_DIR SCRATCH_DIR [RUNS]
set -euo pipefail
src=$1 scratch=$2 runs=${3:-20000}
# Every run starts from the same seeds (libFuzzer adds what it finds to the corpus folder): the
# same inputs each time, so the test repeats and does not slow down as the folder grows.
rm -rf "$scratch/corpus"
mkdir -p "$scratch/corpus"
flags="-g -O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
CC=clang CXX=clang++ cmake -S "$src" -B "$scratch/build" -G Ninja -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DIWSIM_BUILD_TESTS=OFF \
  -DIWSIM_BUILD_TOOLS=OFF >/dev/null
cmake --build "$scratch/build" --target iwsim_static >/dev/null
clang++ -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I "$src/libiwsim/include" -I "$src/libiwsim/src" -I "$src/bridge/protocol/include" \
  -I "$src/bridge/server" -isystem /usr/include/eigen3 "$src/tests/fuzz/fuzz_parsers.cpp" \
  "$src/bridge/protocol/src/protocol.c" "$src/bridge/protocol/src/merge.c" \
  "$src/bridge/server/messages.cpp" "$src/bridge/server/text_out.cpp" "$src/bridge/server/referee.cpp" "$src/bridge/server/path_graph.cpp" \
  "$scratch/build/lib/libiwsim.a" \
  -lpugixml -o "$scratch/fuzz_parsers"
find "$src/tests/data" "$src/maps" -name '*.xml' -size -64k -exec cp -t "$scratch/corpus" {} +
# Inputs that once found a bug (tests/fuzz/regressions): run first, every time.
cp -t "$scratch/corpus" "$src"/tests/fuzz/regressions/*
"$scratch/fuzz_parsers" -seed=1 -artifact_prefix="$scratch/" -runs="$runs" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
  "$scratch/corpus" 2>&1 | tail -n 3
