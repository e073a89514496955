#!/usr/bin/env bash
# Builds the documentation site into target/docs/html from docs/ (Sphinx with MyST), with
# every example run: the shell examples by the release binary at build time, the Python
# examples by the doctest builder. Warnings (a broken link, a failed example, a missing
# page) are errors. Needs the release binary (cargo build --release -p roughcontact-cli)
# and a Python with the roughcontact package and the docs' tools installed:
#   pip install dist/roughcontact-*.whl sphinx myst-parser sphinxcontrib-programoutput
# PYTHON (default python3) is that Python; ROUGHCONTACT_BIN the binary.
set -euo pipefail
cd "$(dirname "$0")/.."
python="${PYTHON:-python3}"
export ROUGHCONTACT_BIN="${ROUGHCONTACT_BIN:-$PWD/target/release/roughcontact}"
out=target/docs
rm -rf "$out"
# -W: warnings are errors; -n: nitpicky (every cross-reference must resolve)
"$python" -m sphinx -W --keep-going -n -q -b html docs "$out/html"
"$python" -m sphinx -W --keep-going -n -q -b doctest docs "$out/doctest"
# the Rust API (cargo doc, built before: CI runs it first) beside the guide
if [ -d target/doc/roughcontact ]; then
  cp -r target/doc "$out/html/rust"
  test -f "$out/html/rust/roughcontact/index.html"
fi
echo "docs: $out/html/index.html"
