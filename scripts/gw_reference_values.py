#!/usr/bin/env python3
"""Reference values of the Greenwood-Williamson integrals
F_n(h) = int_h^inf (s - h)^n phi(s) ds, phi the standard normal density,
at 30 significant digits with mpmath (pip install mpmath). The output is pasted into
crates/roughcontact/src/micro/elastic.rs (tests); CI does not run this script."""
import mpmath as mp

mp.mp.dps = 40
phi = lambda s: mp.exp(-s * s / 2) / mp.sqrt(2 * mp.pi)

def F(n, h):
    h = mp.mpf(h)
    return mp.quad(lambda t: t ** n * phi(t + h), [0, max(0, -h), max(0, -h) + 10, mp.inf])

for n in ["0.5", "1.0", "1.5"]:
    for h in ["-10.0", "-6.0", "-3.0", "-1.0", "-0.25", "0.0", "0.5", "1.0", "2.0", "3.5", "5.0", "7.5", "10.0"]:
        print(f"({n}, {h}, {mp.nstr(F(mp.mpf(n), h), 30)}),")
