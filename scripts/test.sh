#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run calls this script and nothing else).
# Needs only cargo (with rustfmt and clippy) and python3 on the PATH; everything
# else it installs itself.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo fmt --check"
cargo fmt --all -- --check

echo "== cargo clippy (warnings are errors)"
cargo clippy --workspace --all-targets --release -- -D warnings

echo "== cargo test --release (library, CLI through the real binary, doc tests)"
cargo test --workspace --release
