#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the fuzz targets with clang (libFuzzer, ASan, UBSan) in a scratch folder and runs each for
# a bounded number of inputs, seeded with their corpora and every input that once found a bug
# (tests/fuzz/regressions, run first every time).
#   fuzz_parsers      every XML entry point (labs, grids, parameters, robots), iwsimd's datagrams,
#                     its referee and way-back graph, the boards' frames
#   fuzz_lcm_capture  every LCM message type (checked, then lcm-gen's decoders), captures replayed
#                     through the merge, the pty's frame cutter and transmit queue
# usage: run_fuzz.sh SOURCE_DIR SCRATCH_DIR [RUNS] [TARGET...]
#   CTest runs 20000 inputs a target; a real campaign: run_fuzz.sh . /tmp/fuzz 10000000
set -euo pipefail
src=$1 scratch=$2 runs=${3:-20000}
shift $(( $# < 3 ? $# : 3 ))
targets=${*:-fuzz_parsers fuzz_lcm_capture}
flags="-g -O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
CC=clang CXX=clang++ cmake -S "$src" -B "$scratch/build" -G Ninja -DCMAKE_BUILD_TYPE=None -DIWSIM_VENV_LCM_TYPES=OFF \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DIWSIM_BUILD_TESTS=OFF \
  -DIWSIM_BUILD_TOOLS=OFF >/dev/null
cmake --build "$scratch/build" --target iwsim_static iwproto iwlcm_link iwsim_lcmtypes >/dev/null
lib=$scratch/build/lib
[ -d "$lib" ] || lib=$scratch/build
link=(-fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
inc=(-I "$src/libiwsim/include" -I "$src/libiwsim/xml/include" -I "$src/libiwsim/geometry/include"
     -I "$src/bridge/protocol/include" -I "$src/bridge/server" -I "$src/bridge/link" -I "$src/bridge/src"
     -I "$scratch/build/lcmgen/c" -isystem /usr/include/eigen3)
build_target() {
  case $1 in
    fuzz_parsers)
      clang++ -std=c++17 -g -O1 "${link[@]}" "${inc[@]}" "$src/tests/fuzz/fuzz_parsers.cpp" \
        "$src/bridge/protocol/src/protocol.c" "$src/bridge/protocol/src/merge.c" \
        "$src/bridge/server/messages.cpp" "$src/bridge/server/text_out.cpp" \
        "$src/bridge/server/referee.cpp" "$src/bridge/server/path_graph.cpp" \
        "$src/bridge/server/way_backs.cpp" "$lib/libiwsim.a" -lpugixml -lpthread -o "$scratch/$1" ;;
    fuzz_lcm_capture)
      clang++ -std=c++17 -g -O1 "${link[@]}" "${inc[@]}" "$src/tests/fuzz/fuzz_lcm_capture.cpp" \
        "$src/bridge/src/replay.cpp" \
        "$src/bridge/src/tx_queue.cpp" $(find "$scratch/build" -name 'libiwlcm_link.a') \
        $(find "$scratch/build" -name 'libiwproto.a') $(find "$scratch/build" -name 'libiwsim_lcmtypes.a') \
        "$lib/libiwsim.a" $(pkg-config --libs lcm) -lpthread -o "$scratch/$1" ;;
    *) echo "run_fuzz.sh: no target $1" >&2; exit 2 ;;
  esac
}
for t in $targets; do
  build_target "$t"
  # Every run starts from the same seeds (libFuzzer adds what it finds to the corpus folder): the
  # same inputs each time, so the test repeats and does not slow down as the folder grows.
  corpus=$scratch/corpus_$t
  rm -rf "$corpus"
  mkdir -p "$corpus"
  if [ "$t" = fuzz_parsers ]; then
    find "$src/tests/data" "$src/maps" -name '*.xml' -size -64k -exec cp -t "$corpus" {} +
    find "$src/tests/fuzz/regressions" "$src/tests/fuzz/seeds/actions" "$src/tests/fuzz/seeds/faults" \
      -maxdepth 1 -type f -exec cp -t "$corpus" {} +
  else
    cp -t "$corpus" "$src"/tests/fuzz/seeds/lcm/* "$src"/tests/fuzz/regressions/lcm/*
  fi
  export IWSIM_FUZZ_SCENARIO_DIR=$src/maps/scenarios
  echo "== $t: $runs inputs"
  "$scratch/$t" -seed=1 -artifact_prefix="$scratch/$t-" -runs="$runs" -max_len=8192 -timeout=10 \
    -rss_limit_mb=2048 "$corpus" 2>&1 | tail -n 3
done
