#!/usr/bin/env bash
# Installs the dependencies, checks the formatting, builds bfsi (release, warnings as errors), runs the unit and
# verification tests, fuzzes each reader of hostile input for 10 s (scripts/fuzz.sh: clang, libFuzzer),
# then one sanitizer pass (debug, AddressSanitizer + UBSan) over the unit tests.
# Usage: scripts/test.sh [--no-sanitize] [--no-fuzz]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${BFSI_JOBS:-$(nproc)}"

bash scripts/install-deps.sh

echo "== formatting (clang-format, .clang-format)"
git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run -Werror

echo "== release build"
cmake --preset release -DBFSI_BUILD_TESTS=ON -DBFSI_BUILD_BENCHMARKS=ON
cmake --build --preset release -j "$jobs"
echo "== unit and verification tests (release)"
ctest --preset release -j "$jobs"

if [[ " $* " != *" --no-fuzz "* ]]; then
  echo "== fuzzing (libFuzzer, 10 s per harness)"
  bash scripts/fuzz.sh 10
fi

if [[ " $* " != *" --no-sanitize "* ]]; then
  echo "== sanitizer build (debug, ASan + UBSan)"
  cmake --preset debug -DBFSI_BUILD_TESTS=ON
  cmake --build --preset debug -j "$jobs"
  echo "== unit tests under the sanitizers"
  ctest --preset debug -j "$jobs"
fi
echo "== all tests passed"
