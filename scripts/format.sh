#!/usr/bin/env bash
# Formats every C++ source in place with the project's .clang-format.
set -euo pipefail
cd "$(dirname "$0")/.."
cf=$(command -v clang-format-14 || command -v clang-format)
# (not the npm packages of the tests' LRS)
find core devices scenes app tests bench -name node_modules -prune -o \( -name '*.h' -o -name '*.cpp' \) -print0 2>/dev/null |
  xargs -0 "$cf" -i
