#!/usr/bin/env bash
# Regenerates docs/case-file.md from the schemas declared in code (bfsi doc).
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-build/release/src/cli/bfsi}"
"$bin" doc > docs/case-file.md
echo "wrote docs/case-file.md"
