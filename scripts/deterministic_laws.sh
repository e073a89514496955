#!/usr/bin/env bash
# The three asperity laws against boundary elements (issue 31): the Table 1 sphere on
# realised surfaces (16 seeds, 384^2 pixels of 5.2 um over 2 mm) at H = 3 and 10 GPa,
# the full model's column with the plastic (CMY), elastic-plastic (Jackson-Green, S_y =
# H/2.8; and Kogut-Etsion's fit) and elastic (Greenwood-Tripp) laws; the summits of the last two from the
# realised spectrum's moments (McCool). Prints a Markdown table (docs/guide/deterministic.md "Deterministic
# check", docs/elastoplastic.md). About three minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q -p roughcontact-cli
bin=target/release/roughcontact
echo "| H | law | a_L simulated | a_L model | a_L ratio | P0 simulated | P0 model | P0 ratio |"
echo "|---|---|---|---|---|---|---|---|"
for h in 3GPa 10GPa; do
    for law in plastic elastoplastic kogut_etsion elastic; do
        "$bin" deterministic examples/table1.toml --hardness "$h" --grid 384 --window 2mm \
            --seeds 16 --asperity-model "$law" --format json 2>/dev/null | python3 -c "
import json, sys
r = json.load(sys.stdin)
a, p, f = r['macrocontact_radius'], r['max_pressure'], r['full_model']
print(f\"| $h | $law | {a['mean']*1e6:.0f} +- {a['std_error']*1e6:.0f} um | {f['macrocontact_radius']*1e6:.0f} um \"
      f\"| {f['macrocontact_radius']/a['mean']:.3f} | {p['mean']/1e6:.0f} +- {p['std_error']/1e6:.0f} MPa \"
      f\"| {f['max_pressure']/1e6:.0f} MPa | {f['max_pressure']/p['mean']:.3f} |\")
"
    done
done
