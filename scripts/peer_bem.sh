#!/usr/bin/env bash
# The deterministic solver against ContactMechanics 1.8 (PyPI) on the same problem, side by
# side in one run (docs/guide/deterministic.md "Deterministic check"). Installs the peer into a scratch virtual
# environment (or the one in $PEER_VENV); builds the CLI first. Not part of CI.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p roughcontact-cli
venv="${PEER_VENV:-$(mktemp -d)/venv}"
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet "ContactMechanics==1.8.*" numpy
fi
"$venv/bin/python" scripts/peer_bem.py "$PWD/target/release/roughcontact" "$@"
