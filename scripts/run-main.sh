#!/usr/bin/env bash
# Installs the dependencies, builds bfsi (release) and runs the main job on its default case.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${BFSI_JOBS:-$(nproc)}"

bash scripts/install-deps.sh
cmake --preset release -DBFSI_BUILD_TESTS=OFF -DBFSI_BUILD_BENCHMARKS=OFF
cmake --build --preset release -j "$jobs" --target bfsi
bfsi=build/release/src/cli/bfsi

"$bfsi" --version
"$bfsi" check cases/example.toml
"$bfsi" doc case
