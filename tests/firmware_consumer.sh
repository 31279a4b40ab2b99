#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A firmware team's project against an installed iwsim (tests/firmware_consumer/): install the
# build into a scratch prefix, then, from outside the tree,
#   1. find_package: build the firmware, its Catch2 test and its serial program; run the test;
#   2. a C-only project (no C++ enabled) links the static libraries and runs the slalom;
#   3. pkg-config (iwhal-sim, iwhal-serial) builds the same two programs by hand;
#   4. the installed iwsim runs the scenario with --firmware-lib and writes JUnit;
#   5. the serial program drives the installed iwbridge's pty in lockstep.
# Every route must give the same result and hash.
# usage: firmware_consumer.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR
set -euo pipefail
build=$1 src=$2 scratch=$3
prefix=$scratch/prefix
consumer=$src/tests/firmware_consumer
scenario=$consumer/route_slalom.xml
rm -rf "$scratch" && mkdir -p "$scratch"
cmake --install "$build" --prefix "$prefix" >/dev/null
for f in include/iwhal/hal.h include/iwhal/firmware.h include/iwhal/scenario.h include/iwsim/scenario.h \
         include/iwproto/protocol.h lib/pkgconfig/iwhal-sim.pc lib/pkgconfig/iwhal-serial.pc \
         share/iwsim/lcm/pose_t.lcm; do
  test -f "$prefix/$f" || { echo "not installed: $f"; exit 1; }
done
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
export LD_LIBRARY_PATH=$prefix/lib

echo "== 1. find_package: the firmware project and its Catch2 test"
cmake -S "$consumer" -B "$scratch/project" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$scratch/project" >/dev/null
(cd "$scratch/project" && ctest --output-on-failure)

echo "== 2. a C-only project"
cmake -S "$consumer/c_only" -B "$scratch/c_only" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$scratch/c_only" >/dev/null
a=$("$scratch/c_only/run_route" "$scenario")
echo "$a"

echo "== 3. pkg-config, from the installed tree moved elsewhere (it is relocatable)"
mv "$prefix" "$scratch/moved"
prefix=$scratch/moved
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
export LD_LIBRARY_PATH=$prefix/lib
pkg-config --cflags iwhal-sim | grep -q -- "-I$prefix"
cc -std=c99 -Wall -Wextra -pedantic -Werror "$consumer/c_only/run_route.c" "$consumer/firmware/route.c" \
  -o "$scratch/run_route_pc" $(pkg-config --cflags --libs iwhal-sim)
b=$("$scratch/run_route_pc" "$scenario")
cc -std=c99 -Wall -Wextra -pedantic -Werror "$consumer/firmware/route.c" -o "$scratch/route_serial_pc" \
  $(pkg-config --cflags --libs iwhal-serial)
[ "$("$scratch/route_serial_pc" --list)" = route ]
"$scratch/route_serial_pc" --help | grep -q -- --tty
[ "$a" = "$b" ]

echo "== 4. iwsim run --firmware-lib, --junit"
"$prefix/bin/iwsim" run "$scenario" --firmware-lib "$scratch/project/libroute.so" --quiet \
  --junit "$scratch/route.xml" > "$scratch/run.txt"
cat "$scratch/run.txt"
hash=$(sed -n 's/^hash //p' "$scratch/run.txt")
echo "$a" | grep -q "hash $hash"
grep -q 'failures="0"' "$scratch/route.xml"
grep -q 'checkpoint 2' "$scratch/route.xml"

echo "== 5. the serial program on the installed iwbridge's pty, lockstep"
params=$("$prefix/bin/iwsim" params "$scenario" 1)
"$prefix/bin/iwbridge" --mode virtual --world "$scenario" --pty "$scratch/boards" --lockstep --json \
  > "$scratch/bridge.json" 2> "$scratch/bridge.err" &
bridge=$!
for _ in $(seq 100); do [ -e "$scratch/boards" ] && break; sleep 0.1; done
# Past the arrival, so the chair holds still when the firmware ends (and the bridge, as it must,
# zeroes the motors): the in-process run of as many cycles is the reference.
cycles=450
hash=$("$prefix/bin/iwsim" run "$scenario" --firmware-lib "$scratch/project/libroute.so" --quiet \
  --cycles $cycles | sed -n 's/^hash //p')
timeout 120 "$scratch/project/route_serial" --tty "$scratch/boards" --cycles "$cycles" --params "$params"
kill -INT $bridge 2>/dev/null || true
wait $bridge || true
cat "$scratch/bridge.json" | tail -c 600
echo
tail -n1 "$scratch/bridge.json" | grep -q "\"hash\":\"$hash\"" || {
  echo "the bridge's final hash is not the in-process run's ($hash)"; cat "$scratch/bridge.err"; exit 1; }
echo "firmware consumer: every route agrees"
