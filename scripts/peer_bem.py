"""Side-by-side timing of the deterministic boundary-element solve against ContactMechanics
(PyPI) on the same problem: the Table 1 sphere (E' 112.1 GPa, rho 25 mm, F 50 N) on a
Gaussian surface of sigma 1.41 um and profile slope 0.107 with the spectrum roughcontact
chooses (its roll-off and cutoff, read from its JSON), pressure capped at H = 3 GPa,
window 2 mm. Run by scripts/peer_bem.sh, which installs the peer into a scratch venv.

Usage: python scripts/peer_bem.py ROUGHCONTACT_BIN [GRID ...]
"""

import json
import subprocess
import sys
import time

import numpy as np
from ContactMechanics import FreeFFTElasticHalfSpace
from ContactMechanics.Factory import make_plastic_system
from SurfaceTopography import PlasticTopography, Topography

E, RHO, F, H, SIGMA, M, WINDOW = 112.1e9, 0.025, 50.0, 3e9, 1.41e-6, 0.107, 2e-3


def ours(binary, n):
    args = [binary, "deterministic", "--load", "50N", "--radius", "25mm", "--roughness", "1.41um",
            "--slope", "0.107", "--modulus", "112.1GPa", "--hardness", "3GPa", "--grid", str(n),
            "--window", "2mm", "--seeds", "1", "--format", "json"]
    t = time.perf_counter()
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    return time.perf_counter() - t, json.loads(out)


def surface(n, rolloff, cutoff, hurst, seed=1):
    """The same spectrum as roughcontact's generator (white noise filtered in Fourier
    space, scaled to sigma), from numpy's generator."""
    d = WINDOW / n
    q = 2 * np.pi * np.fft.fftfreq(n, d)
    qq = np.hypot(*np.meshgrid(q, q, indexing="ij"))
    qr, qs = 2 * np.pi / rolloff, 2 * np.pi / cutoff
    amp = np.where(qq < qr, 1.0, (np.maximum(qq, 1e-30) / qr) ** (-(1 + hurst)))
    amp[(qq > qs) | (qq == 0)] = 0.0
    w = np.random.default_rng(seed).standard_normal((n, n))
    z = np.fft.ifft2(np.fft.fft2(w) * amp).real
    z -= z.mean()
    return z * SIGMA / z.std()


def peer(n, rolloff, cutoff, hurst):
    d = WINDOW / n
    x = (np.arange(n) + 0.5) * d - WINDOW / 2
    r2 = x[:, None] ** 2 + x[None, :] ** 2
    heights = -r2 / (2 * RHO) + surface(n, rolloff, cutoff, hurst)
    topography = PlasticTopography(Topography(heights, physical_sizes=(WINDOW, WINDOW)), hardness=H)
    substrate = FreeFFTElasticHalfSpace((n, n), young=E, physical_sizes=(WINDOW, WINDOW))
    system = make_plastic_system(substrate=substrate, surface=topography)
    t = time.perf_counter()
    result = system.minimize_proxy(external_force=F, maxiter=100000)
    elapsed = time.perf_counter() - t
    assert result.success, result.message
    return elapsed, result


def main():
    binary = sys.argv[1]
    grids = [int(g) for g in sys.argv[2:]] or [256, 512]
    print("| pixels | pixel | roughcontact (CLI, 1 seed, surface and full model included) | ContactMechanics solve (surface excluded) | ratio |")
    print("|---|---|---|---|---|")
    for n in grids:
        ours(binary, n)  # warm the file cache
        t_ours, report = ours(binary, n)
        s = report["surface"]
        t_peer, _ = peer(n, s["rolloff"], s["cutoff"], s["hurst"])
        print(f"| {n}^2 | {WINDOW / n * 1e6:.2f} um | {t_ours:.2f} s | {t_peer:.2f} s | {t_peer / t_ours:.1f}x |",
              flush=True)


if __name__ == "__main__":
    main()
