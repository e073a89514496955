#!/usr/bin/env bash
# Builds the Python package's wheel (abi3: one file for CPython 3.9+, manylinux, the
# engine stripped) and its sdist into dist/. Needs cargo and maturin
# (pip install maturin). The wheel installs where no Rust toolchain is:
#   pip install dist/roughcontact-*.whl
set -euo pipefail
cd "$(dirname "$0")/.."
maturin="${MATURIN:-maturin}"
rm -rf dist
"$maturin" build --release -m crates/roughcontact-py/Cargo.toml -o dist
"$maturin" sdist -m crates/roughcontact-py/Cargo.toml -o dist
ls -l dist
