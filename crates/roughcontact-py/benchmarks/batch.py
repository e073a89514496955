"""Time rc.solve_batch on 10 000 variations of the Table 1 case (loads 40-60 N), the
issue's target being 1 s on two cores: python crates/roughcontact-py/benchmarks/batch.py"""

import time

import numpy as np

import roughcontact as rc

BASE = dict(radius="25mm", roughness="1.41um", slope=0.107, modulus="112.1GPa",
            vickers_c1="6.27GPa", vickers_c2=-0.15)

if __name__ == "__main__":
    loads = np.linspace(40.0, 60.0, 10_000)
    rc.solve_batch(load=loads[:100], **BASE)  # warm the influence-matrix cache
    times = []
    for _ in range(5):
        t = time.perf_counter()
        out = rc.solve_batch(load=loads, **BASE)
        times.append(time.perf_counter() - t)
    failed = sum(e is not None for e in out["errors"])
    print(f"10 000 Table 1 variations: median {np.median(times):.3f} s "
          f"(min {min(times):.3f}, max {max(times):.3f}); {failed} failed; "
          f"largest error estimate {np.nanmax(out['error_estimate']):.1e}")
