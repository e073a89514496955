#!/usr/bin/env bash
# The lean CLI (cargo --no-default-features) against the full one: the same answers, no
# `serve`, pictures refused by name with exit 2. Usage: scripts/lean-smoke.sh LEAN FULL
set -euo pipefail
cd "$(dirname "$0")/.."
lean="$1" full="$2"
fail() { echo "lean build: $*"; exit 1; }
"$lean" --version | grep -q "features: none" || fail "--version does not say it has no features"
for args in "solve examples/table1.toml" "thermal examples/table1-thermal.toml" "hertz examples/table1.toml"; do
  # shellcheck disable=SC2086
  [ "$("$lean" $args --format json)" = "$("$full" $args --format json)" ] || fail "$args differs from the full build"
done
set +e
out="$("$lean" solve examples/table1.toml --plot "$(mktemp -d)/p.svg" 2>&1)"; code=$?
set -e
[ "$code" = 2 ] || fail "--plot exited $code, not 2"
echo "$out" | grep -q "built without its picture renderer" || fail "--plot: $out"
set +e
"$lean" serve >/dev/null 2>&1; code=$?
set -e
[ "$code" = 2 ] || fail "serve exited $code, not 2 (unknown command)"
echo "lean build: same answers as the full build; no serve; pictures refused (exit 2)"
