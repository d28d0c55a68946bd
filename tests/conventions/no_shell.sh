#!/usr/bin/env bash
# Holds docs/CONTRIBUTING.md's "Starting programs": no call in src/ or plugin/ that runs a shell
# (system, popen, exec of sh -c). Programs start through plugin/process.hpp. Comment lines are skipped.
set -euo pipefail
cd "$(dirname "$0")/../.."
found=$(grep -rnE '(^|[^A-Za-z0-9_])(system|popen|execl|execlp)[[:space:]]*\(|"sh", *"-c"|/bin/sh' \
  --include='*.cpp' --include='*.hpp' src plugin | grep -vE '^[^:]+:[0-9]+:[[:space:]]*//' || true)
if [[ -n "$found" ]]; then
  echo "a shell between lab2road and its file names (use plugin/process.hpp):" >&2
  echo "$found" >&2
  exit 1
fi
echo "no shell in src/ or plugin/"
