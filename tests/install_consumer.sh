#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the build into a scratch prefix, then builds the C consumer against it twice: with
# find_package(iwsim CONFIG) and with pkg-config (iwsim.pc). Both must run and agree.
# usage: install_consumer.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR
set -euo pipefail
build=$1 src=$2 scratch=$3
prefix=$scratch/prefix
rm -rf "$scratch" && mkdir -p "$scratch"
cmake --install "$build" --prefix "$prefix" >/dev/null
test -f "$prefix/include/iwsim/iwsim.h"
test -f "$prefix/lib/cmake/iwsim/iwsimConfig.cmake"
pc=$(find "$prefix" -name iwsim.pc | head -n1)
test -n "$pc"
map=$src/maps/IW_LIACC.xml

cmake -S "$src/tests/consumer" -B "$scratch/cmake" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$scratch/cmake" >/dev/null
a=$(LD_LIBRARY_PATH="$prefix/lib" "$scratch/cmake/consumer_cmake" "$map")

export PKG_CONFIG_PATH=$(dirname "$pc")
cc -std=c11 -Wall -Werror "$src/tests/consumer/consumer.c" -o "$scratch/consumer_pc" \
  $(pkg-config --cflags --libs iwsim)
b=$(LD_LIBRARY_PATH="$prefix/lib" "$scratch/consumer_pc" "$map")
echo "find_package: $a"
echo "pkg-config:   $b"
[ "$a" = "$b" ]
