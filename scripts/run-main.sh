#!/usr/bin/env bash
# Installs the dependencies, builds bfsi (release) and runs the main job on its default case: the
# paper's capsule without and with its strip, and the paper's 2^3 strip DOE campaign, with the
# quasi-steady fluid model. Results and reports land in out/.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${BFSI_JOBS:-$(nproc)}"

bash scripts/install-deps.sh
cmake --preset release -DBFSI_BUILD_TESTS=OFF -DBFSI_BUILD_BENCHMARKS=OFF
cmake --build --preset release -j "$jobs" --target bfsi
bfsi=build/release/src/cli/bfsi

"$bfsi" --version
"$bfsi" run cases/capsule/body_alone.toml --force   # --force: a second run of this script replaces the first
"$bfsi" run cases/capsule/with_strip.toml --force
"$bfsi" doe run cases/capsule/doe_strip.toml

echo
echo "Reports:"
echo "  out/body_alone/report.md   the body alone diverges (the paper's Fig. 15)"
echo "  out/with_strip/report.md   with the strip: bounded oscillation (Figs. 15-16)"
echo "  out/doe_strip/report.md    the 2^3 strip DOE: effects, ANOVA, Pareto, model checks (Section 5)"
