"""Per-solve overhead of the Python binding on the Table 1 case.

Times `roughcontact.solve(...)` end to end (keyword parsing, the solve, the result object and
its numpy arrays) and the library's solve alone (measured inside Rust by `_solve_seconds`),
over many repetitions; reports the medians and the overhead as a share of the solve.

    python crates/roughcontact-py/benchmarks/overhead.py
"""
import statistics
import time

import roughcontact as rc
from roughcontact import _roughcontact

TABLE1 = dict(radius="25mm", load="50N", roughness="1.41um", slope=0.107, modulus="112.1GPa",
              vickers_c1="6.27GPa", vickers_c2=-0.15)

for _ in range(20):
    rc.solve(**TABLE1)  # warm caches (influence matrix) and the interpreter

total, inner = [], []
for _ in range(1000):
    t = time.perf_counter()
    rc.solve(**TABLE1)
    total.append(time.perf_counter() - t)
    inner.append(_roughcontact._solve_seconds(**TABLE1))
mt, mi = statistics.median(total), statistics.median(inner)
print(f"Table 1 solve, median of 1000: python call {mt * 1e3:.3f} ms, library solve {mi * 1e3:.3f} ms")
print(f"binding overhead {1e6 * (mt - mi):.1f} us = {100 * (mt - mi) / mi:.1f} % of a solve")
