#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the library and the iwsim command with gcc -O0, gcc -O3 and clang -O2 in scratch folders
# and requires the same final state hashes from all three (and from the main build).
# usage: cross_build.sh SOURCE_DIR SCRATCH_DIR MAIN_IWSIM
set -euo pipefail
src=$1 scratch=$2 main=$3
mkdir -p "$scratch"
run() {  # prints the final hash of a noisy trace and of two bench cases
  local bin=$1
  "$bin" trace --map "$src/maps/ThesisExampleMap.xml" --robot "$src/tests/data/robots/prototype.xml" \
    --pose 3,7,0 --seed 5 --actions "$src/tests/data/actions/slalom.txt" | tail -n1
  "$bin" bench --json --case liacc-1 --case crowd-100 --steps 300 |
    python3 -c 'import json,sys; print([c["hash"] for c in json.load(sys.stdin)["cases"]])'
}
ref=$(run "$main")
echo "main build: $ref"
status=0
for cfg in "gcc-O0:gcc:g++:-O0" "gcc-O3:gcc:g++:-O3" "clang-O2:clang:clang++:-O2"; do
  IFS=: read -r name cc cxx opt <<<"$cfg"
  dir=$scratch/$name
  CC=$cc CXX=$cxx cmake -S "$src" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=None -DIWSIM_VENV_LCM_TYPES=OFF \
    -DCMAKE_C_FLAGS="$opt" -DCMAKE_CXX_FLAGS="$opt" -DIWSIM_BUILD_TESTS=OFF >/dev/null
  cmake --build "$dir" --target iwsim_cli >/dev/null
  got=$(run "$dir/bin/iwsim")
  echo "$name: $got"
  [ "$got" = "$ref" ] || { echo "MISMATCH in $name"; status=1; }
done
exit $status
