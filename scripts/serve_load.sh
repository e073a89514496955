#!/usr/bin/env bash
# Load test of `roughcontact serve` (loopback only, bounded in time): 16 concurrent clients
# POST the Table 1 case to /api/solve for 30 s (wrk, from Debian's package of that name;
# installed if missing), then p50/p99 latency and throughput. docs/guide/web.md records the
# figures. Usage: scripts/serve_load.sh [SECONDS] [CONNECTIONS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
connections="${2:-16}"
if ! command -v wrk >/dev/null; then
  apt-get install -y -qq wrk >/dev/null || { apt-get update -qq && apt-get install -y -qq wrk >/dev/null; }
fi
cargo build --release -q -p roughcontact-cli
bin="$PWD/target/release/roughcontact"
work="$(mktemp -d)"
trap 'kill "$server" 2>/dev/null || true; rm -rf "$work"' EXIT
"$bin" serve --port 0 >"$work/url" 2>"$work/log" &
server=$!
for _ in $(seq 50); do grep -q http "$work/url" && break; sleep 0.1; done
url="$(grep -o 'http://[^ ]*' "$work/url")"
case_json='{"load": "50N", "radius": "25mm", "roughness": "1.41um", "slope": 0.107, "modulus": "112.1GPa", "vickers_c1": "6.27GPa", "vickers_c2": -0.15}'
# every answer must be a 200 with the solution: a check before the load
curl -sf -X POST "${url}api/solve" -H 'content-type: application/json' -d "$case_json" | grep -q '"max_pressure"'
cat >"$work/post.lua" <<LUA
wrk.method = "POST"
wrk.headers["Content-Type"] = "application/json"
wrk.body = '$case_json'
done = function(summary, latency, requests)
  io.write(string.format("requests %d, errors (connect/read/write/status/timeout) %d/%d/%d/%d/%d\n",
    summary.requests, summary.errors.connect, summary.errors.read, summary.errors.write,
    summary.errors.status, summary.errors.timeout))
  io.write(string.format("throughput %.0f requests/s\n", summary.requests / (summary.duration / 1e6)))
  for _, p in ipairs({50, 90, 99, 99.9}) do
    io.write(string.format("p%g %.2f ms\n", p, latency:percentile(p) / 1000))
  end
end
LUA
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "wrk: ${connections} connections, 2 threads, ${seconds} s, POST ${url}api/solve (Table 1)"
wrk -t2 -c"$connections" -d"${seconds}s" -s "$work/post.lua" "${url}api/solve" | tail -7
