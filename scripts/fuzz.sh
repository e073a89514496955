#!/usr/bin/env bash
# The long hostile-input campaign (not part of CI): every cargo-fuzz target for
# $FUZZ_SECONDS seconds each (default 600), then the property tests with many more cases
# (ROUGHCONTACT_PROPTEST_SCALE, default 40). Needs the nightly toolchain and cargo-fuzz
# (cargo install cargo-fuzz). Crash inputs land in fuzz/artifacts/<target>/; copy each
# into crates/roughcontact/tests/fuzz_regressions/<target>/ (the regression test re-runs
# them in CI) and fix the cause.
#
#   scripts/fuzz.sh                 # all targets, 10 minutes each
#   FUZZ_SECONDS=60 scripts/fuzz.sh units case_toml
#   SKIP_PROPTEST=1 scripts/fuzz.sh data_readers     # the fuzz targets only
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${FUZZ_SECONDS:-600}"
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
    targets=(units case_toml data_readers sweep_resume)
fi

# Seed corpora from the repository's own inputs (the corpus directories are not committed).
seed() {
    local target="$1" t
    local dir="fuzz/corpus/$target"
    mkdir -p "$dir"
    case "$target" in
        units)
            for t in 25mm 1.41um 112.1GPa 50N "16.6 W/mK" 2e4/mm^2 inf -1e-320 1e99999N; do
                printf '%s' "$t" > "$dir/seed-$(printf '%s' "$t" | md5sum | cut -c1-8)"
            done ;;
        case_toml)
            cp examples/*.toml "$dir/" ;;
        data_readers)
            head -c 4000 data/nonconforming-vacuum-bahrami2004.csv > "$dir/thermal.csv"
            head -c 4000 data/conforming-vacuum-hegazy1985.csv > "$dir/conforming.csv"
            cp crates/roughcontact/tests/fuzz_regressions/data_readers/seed-* "$dir/" ;;
        sweep_resume)
            cp crates/roughcontact/tests/fuzz_regressions/sweep_resume/seed-* "$dir/" 2>/dev/null || true ;;
    esac
}

cargo +nightly fuzz build -O
for t in "${targets[@]}"; do
    seed "$t"
    echo "== fuzz $t for ${seconds}s"
    cargo +nightly fuzz run -O "$t" "fuzz/corpus/$t" -- \
        -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=4096 \
        2>&1 | grep -E "^#[0-9]+.*(DONE|pulse)|Done|SUMMARY|ERROR|panicked" | tail -n 3
done

if [ -n "${SKIP_PROPTEST:-}" ]; then exit 0; fi
echo "== property tests, ${ROUGHCONTACT_PROPTEST_SCALE:-40}x the CI cases"
ROUGHCONTACT_PROPTEST_SCALE="${ROUGHCONTACT_PROPTEST_SCALE:-40}" \
    cargo test --release -p roughcontact --test library -- properties::
