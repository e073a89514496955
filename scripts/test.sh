#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run calls this script and nothing else).
# Needs only cargo (with rustfmt and clippy), python3 and node/npm on the PATH (and root
# for apt-get when Chromium is missing); everything else it installs itself.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo fmt --check"
cargo fmt --all -- --check

echo "== cargo clippy (warnings are errors)"
cargo clippy --workspace --all-targets --release -- -D warnings

echo "== cargo doc (library documentation, warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps -p roughcontact-core -p roughcontact-model -p roughcontact

echo "== cargo test --release (library, CLI through the real binary, doc tests)"
cargo test --workspace --release --exclude roughcontact-py
cargo build --release -p roughcontact-cli

echo "== roughcontact serve in headless Chromium (Debian's chromium, playwright-core from npm)"
if [ ! -x /usr/bin/chromium ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq chromium >/dev/null
fi
(cd crates/roughcontact-cli/tests/browser && npm ci --no-audit --no-fund --silent)
node crates/roughcontact-cli/tests/browser/e2e.mjs "$PWD/target/release/roughcontact" \
  "$PWD/target/serve-screenshot.png"

echo "== Python package: build into a fresh virtual environment, run its tests"
venv="$(mktemp -d)/venv"
python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --upgrade pip
# test-only references: CoolProp (gas properties), SALib (Sobol' indices), dask[distributed]
# (chunks of uncertainty runs and sweeps on a local cluster), emcee (the calibration
# sampler's reference)
"$venv/bin/pip" install --quiet pytest maturin CoolProp SALib "dask[distributed]" emcee
"$venv/bin/pip" install --quiet ./crates/roughcontact-py
ROUGHCONTACT_BIN="$PWD/target/release/roughcontact" "$venv/bin/python" -m pytest -q crates/roughcontact-py/tests
"$venv/bin/python" examples/python_table1_fig5.py >/dev/null
