#!/usr/bin/env bash
# Rewrites the reference outputs of the regression tests (tests/regression/reference/NAME.json)
# from the cases listed in tests/regression/cases.txt: the only way those references change.
# Review the diff (git diff tests/regression/reference) and say why in the commit message.
# Usage: scripts/update-regression.sh [path/to/bfsi]
set -euo pipefail
cd "$(dirname "$0")/.."
bin="$(realpath "${1:-build/release/src/cli/bfsi}")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
grep -v '^\s*#' tests/regression/cases.txt | while read -r name command file rest; do
  [ -n "$name" ] || continue
  # shellcheck disable=SC2086  # the optional --set options are words
  "$bin" -q "$command" "$file" $rest --out "$work/$name" > /dev/null
  python3 - "$work/$name/summary.json" "tests/regression/reference/$name.json" "$command $file $rest" <<'PY'
import json, sys
summary = json.load(open(sys.argv[1]))
# Only the results: what a run computed, not when, where or how fast.
keep = {k: summary[k] for k in ("responses", "frequencies_hz", "mass_kg", "strip_model", "modes_source", "cl", "cd",
                               "cm", "iterations", "steps") if k in summary}
keep = {"command": sys.argv[3].strip(), **keep}
with open(sys.argv[2], "w") as out:
    json.dump(keep, out, indent=2, sort_keys=True)
    out.write("\n")
PY
  echo "wrote tests/regression/reference/$name.json"
done
