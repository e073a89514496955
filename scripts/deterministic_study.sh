#!/usr/bin/env bash
# Where the statistical model holds: the Table 1 sphere on realised surfaces (16 seeds,
# 384^2 pixels of 5.2 um over 2 mm) against the full model, varying the hardness and the
# slope (the spectrum's cutoff follows from sigma and m). Prints a Markdown table
# (docs/guide/deterministic.md "Deterministic check"). About two minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p roughcontact-cli
bin=target/release/roughcontact
echo "| H | m | cutoff, roll-off | a_L/a_Hz simulated | full model | P0 ratio | A_r H/F simulated | at H |"
echo "|---|---|---|---|---|---|---|---|"
for hm in "1GPa 0.107" "3GPa 0.107" "10GPa 0.107" "3GPa 0.05" "3GPa 0.15"; do
    set -- $hm
    "$bin" deterministic examples/table1.toml --hardness "$1" --slope "$2" --grid 384 \
        --window 2mm --seeds 16 --format json | python3 -c "
import json, sys
r = json.load(sys.stdin)
a, hz, f = r['macrocontact_radius'], r['hertz']['contact_radius'], r['full_model']
print(f\"| $1 | $2 | {r['surface']['cutoff']*1e6:.1f}, {r['surface']['rolloff']*1e6:.1f} um \"
      f\"| {a['mean']/hz:.3f} +- {a['std_error']/hz:.3f} | {f['macrocontact_radius']/hz:.3f} \"
      f\"| {r['max_pressure_ratio']:.2f} +- {r['max_pressure']['std_error']/f['max_pressure']:.2f} \"
      f\"| {r['real_area_hardness_to_load']['mean']:.3f} | {r['plastic_fraction']['mean']:.2f} |\")
"
done
