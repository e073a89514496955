#!/usr/bin/env python3
"""Load test of `roughcontact serve`: a normal request's latency under a mix of normal,
expensive, slow and hostile requests (issue "Nothing it writes replaces what it should not,
and every request ends").

    scripts/serve_load.py [--binary target/release/roughcontact] [--seconds 20]

Starts a server on a free loopback port, then for --seconds runs at once:

* normal: one client posting the Table 1 thermal case to /api/thermal, one request after
  another; its latencies are what is reported (p50, p90, p99, max);
* heavy: 40 clients (--heavy) posting 1600-ring fixed-grid views (the most expensive ordinary
  request the server allows: eleven dense solves) as fast as they are answered;
* hostile: 8 clients posting near-Hertz hardness-limited cases (alpha = 1e-9; light on
  their face, moved to the heavy lane after their light budget), malformed bodies, bodies
  of the wrong type and requests to a foreign Host;
* slow: 300 connections that send half a request header and then nothing (slowloris), and
  300 that connect and send nothing, reopened as the server closes them.

Prints the normal latencies and the answers the other clients got, by status. Needs only
the Python standard library.
"""

import argparse
import http.client
import json
import os
import socket
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TABLE1 = {
    "load": "50N", "radius": "25mm", "roughness": "1.41um", "slope": 0.107,
    "modulus": "112.1GPa", "vickers_c1": "6.27GPa", "vickers_c2": -0.15,
    "conductivity": "16.6W/mK",
}
HEAVY = dict(TABLE1, grid_points=1600)
NEAR_HERTZ = {"load": 1.3333e18, "radius": 1e5, "modulus": 1e11, "roughness": 1e-6,
              "slope": 0.1, "hardness": 1e8, "conductivity": 20}


def start(binary):
    server = subprocess.Popen([binary, "serve", "--port", "0"], stdout=subprocess.PIPE,
                              stderr=subprocess.DEVNULL, text=True)
    line = server.stdout.readline()
    url = next(w for w in line.split() if w.startswith("http://"))
    host, port = url[len("http://"):].strip("/").split(":")
    return server, host, int(port)


def post(host, port, path, body, content_type="application/json", host_header=None,
         timeout=60):
    c = http.client.HTTPConnection(host, port, timeout=timeout)
    headers = {"Content-Type": content_type}
    if host_header:
        headers["Host"] = host_header
    data = body if isinstance(body, bytes) else json.dumps(body).encode()
    c.request("POST", path, body=data, headers=headers)
    r = c.getresponse()
    r.read()
    c.close()
    return r.status


def normal_client(host, port, seconds):
    """The measured client, in a process of its own (no other thread takes its GIL):
    Table 1 to /api/thermal, one request after another; prints its latencies as JSON."""
    latencies, statuses = [], {}
    stop = time.monotonic() + seconds
    while time.monotonic() < stop:
        t0 = time.perf_counter()
        status = post(host, port, "/api/thermal", TABLE1)
        latencies.append(time.perf_counter() - t0)
        statuses[str(status)] = statuses.get(str(status), 0) + 1
    print(json.dumps({"latencies": latencies, "statuses": statuses}))


async def load(host, port, seconds, counts, heavy):
    """The rest of the load, on one event loop: heavy and hostile clients (each retrying
    at once on an answer, after 50 ms on a 503, as a polite client would), slowloris and
    idle connections (reopened as the server closes them)."""
    import asyncio
    stop = time.monotonic() + seconds

    def count(kind, status):
        counts.setdefault(kind, {}).setdefault(str(status), 0)
        counts[kind][str(status)] += 1

    async def request(path, body, ct="application/json", host_header=None):
        data = body if isinstance(body, bytes) else json.dumps(body).encode()
        r, w = await asyncio.open_connection(host, port)
        w.write((f"POST {path} HTTP/1.1\r\nHost: {host_header or host}:{port}\r\n"
                 f"Content-Type: {ct}\r\nContent-Length: {len(data)}\r\n"
                 "Connection: close\r\n\r\n").encode() + data)
        await w.drain()
        head = await r.readline()
        await r.read()
        w.close()
        return int(head.split()[1]) if head else "closed"

    async def client(kind, path, body, ct="application/json", host_header=None):
        while time.monotonic() < stop:
            try:
                status = await asyncio.wait_for(request(path, body, ct, host_header), 60)
            except (OSError, asyncio.TimeoutError) as e:
                status = type(e).__name__
            count(kind, status)
            if status == 503:
                await asyncio.sleep(0.05)

    async def slow(partial):
        kind = "slowloris" if partial else "idle"
        while time.monotonic() < stop:
            try:
                r, w = await asyncio.open_connection(host, port)
                if partial:
                    w.write(b"POST /api/thermal HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ")
                    await w.drain()
                try:
                    left = max(0.1, stop - time.monotonic())
                    closed = await asyncio.wait_for(r.read(1), left) == b""
                except asyncio.TimeoutError:
                    closed = False
                count(kind, "closed by the server" if closed else "held to the end")
                w.close()
            except OSError as e:
                count(kind, type(e).__name__)
                await asyncio.sleep(0.2)

    tasks = [client("heavy view (1600 rings)", "/api/view", HEAVY) for _ in range(heavy)]
    tasks += [client("near-Hertz, hardness-limited", "/api/solve", NEAR_HERTZ) for _ in range(4)]
    tasks += [client("malformed", "/api/solve", b'{"load": [50]}'),
              client("malformed", "/api/solve", b'{"load": 1e309}'),
              client("text/plain body", "/api/thermal", TABLE1, "text/plain"),
              client("foreign Host", "/api/thermal", TABLE1, "application/json", "evil.example")]
    tasks += [slow(True) for _ in range(300)] + [slow(False) for _ in range(300)]
    await asyncio.gather(*tasks)


def main():
    import asyncio
    ap = argparse.ArgumentParser()
    ap.add_argument("--binary", default=os.path.join(ROOT, "target/release/roughcontact"))
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--heavy", type=int, default=40, help="clients posting 1600-ring views")
    ap.add_argument("--normal-client", nargs=2, metavar=("HOST", "PORT"), help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.normal_client:
        normal_client(args.normal_client[0], int(args.normal_client[1]), args.seconds)
        return 0
    server, host, port = start(args.binary)
    # the measured client starts once the load has built up, and stops before it ends
    measured = subprocess.Popen(
        [sys.executable, __file__, "--seconds", str(args.seconds - 3.0),
         "--normal-client", host, str(port)], stdout=subprocess.PIPE, text=True,
        preexec_fn=lambda: time.sleep(1.0))
    counts = {}
    asyncio.run(load(host, port, args.seconds, counts, args.heavy))
    out = json.loads(measured.communicate()[0])
    server.kill()
    latencies, statuses = out["latencies"], out["statuses"]
    q = statistics.quantiles(latencies, n=100)
    print(f"normal requests (Table 1, /api/thermal): {len(latencies)}, statuses {statuses}")
    print(f"  latency p50 {q[49]*1e3:.1f} ms, p90 {q[89]*1e3:.1f} ms, "
          f"p99 {q[98]*1e3:.1f} ms, max {max(latencies)*1e3:.1f} ms")
    for kind, by in sorted(counts.items()):
        print(f"{kind}: {dict(sorted(by.items()))}")
    ok = q[98] < 0.050 and set(statuses) == {"200"}
    print("p99 below 50 ms:", "yes" if ok else "NO")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
