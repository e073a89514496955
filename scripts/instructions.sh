#!/usr/bin/env bash
# Instructions a solve (callgrind; independent of the machine's load, unlike timings on a
# shared VM): each benchmark case solved N times after a warm-up, less the warm-up alone.
# Needs valgrind (Debian: apt-get install valgrind). Usage: scripts/instructions.sh [N]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-20}
if ! [[ "$n" =~ ^[1-9][0-9]{0,5}$ ]]; then
    echo "instructions.sh: N must be a whole number from 1 to 999999, got '$n'" >&2
    exit 2
fi
cargo build --release -q -p roughcontact --example repeat_solve
bin=${CARGO_TARGET_DIR:-target}/release/examples/repeat_solve
count() {
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" "$1" "$2" 2>&1 |
        sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
for case in table1 table1-elastoplastic hertz-1e-4 hertz-1e-6 study thermal thermal-air thermal-grease thermal-silver thermal-unloaded thermal-unloaded-air; do
    with=$(count "$case" "$n")
    without=$(count "$case" 0)
    echo "$case: $(( (with - without) / n )) instructions a solve (a study for 'study')"
done
