#!/usr/bin/env bash
# The hostile-input campaign (not part of CI; a few minutes): the CLI, `serve` on the
# loopback and the Python package driven with the inputs of the kinds the campaigns found
# (scripts/hostile.py says what each must get). The Python part needs a Python with the
# package installed: PYTHON=/path/to/venv/bin/python scripts/hostile.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p roughcontact-cli
ROUGHCONTACT_BIN="$PWD/target/release/roughcontact" python3 scripts/hostile.py "$@"
