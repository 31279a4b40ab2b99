#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The layout rule (README, Layout): a library's src/ is private to it. No file outside the
# library's folder includes a header that lives only in its src/ (tests/ may, for white-box
# tests). Lists each offence as FILE:LINE and fails.
# usage: layout_check.sh SOURCE_DIR
set -euo pipefail
cd "$1"
bad=0
check() {  # check SRC_DIR OWNER_DIR: SRC_DIR's headers may be included only under OWNER_DIR
  local src=$1 owner=$2 h
  for h in $(cd "$src" && ls ./*.hpp ./*.h 2>/dev/null | sed 's|^\./||'); do
    while IFS= read -r hit; do
      echo "layout: $hit includes $src/$h (private to $owner)"
      bad=1
    done < <(grep -rn --include='*.c' --include='*.cpp' --include='*.h' --include='*.hpp' \
               "#include \"$h\"" libiwsim firmware_shim bridge tools | grep -v "^$owner/" || true)
  done
}
check libiwsim/src libiwsim
check firmware_shim/src firmware_shim
check bridge/src bridge/src
check bridge/server bridge/server
# No CMake target reaches into another folder's src/.
while IFS= read -r hit; do
  echo "layout: $hit reaches into another folder's src/"
  bad=1
done < <(grep -rn "include_directories" --include=CMakeLists.txt libiwsim firmware_shim bridge tools \
           | grep -E '/src|[[:space:]]src[[:space:])]' | grep -v '^libiwsim/CMakeLists.txt:.*CMAKE_CURRENT_SOURCE_DIR}/src' || true)
[ "$bad" = 0 ] && echo "layout: every src/ is private to its library"
exit $bad
