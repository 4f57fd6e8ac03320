#!/usr/bin/env bash
# Writes docs/hostile-inputs.md: the hostile-input catalogue's cases, each
# with the exit status and the message tracelab gives (the test asserts them).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
TRACELAB_CATALOGUE="$root/docs/hostile-inputs.md" \
  "$root/build/tests/tracelab_cli_tests" --gtest_filter='HostileInput.CatalogueExitsAndSaysWhy'
