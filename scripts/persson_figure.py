"""Draws docs/figures/persson-routes.svg (and .png) from the CSV of
`cargo run --release -p roughcontact --example persson_bem -- curve > curve.csv`:
A/A0, the mean gap and the conductance against the pressure by three routes on the same
realised surfaces (Hurst 0.8, q_s/q_r 16, 512^2, 8 seeds): the boundary elements,
Persson's theory (Yang and Persson's correction, and uncorrected) on each realisation's
periodogram, and the Greenwood-Williamson family (Mikic's elastic correlation on the
realisation's sigma and m).

    python scripts/persson_figure.py curve.csv docs/figures/persson-routes
"""

import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(path, out):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    col = {k: [float(r[k]) for r in rows] for k in rows[0]}
    p = col["p_over_E"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    blue, red, green, grey = "#005ab5", "#dc3220", "#008c46", "0.45"
    a = axes[0]
    a.plot(p, col["bem_area"], "o-", color="k", ms=4, label="boundary elements")
    a.plot(p, col["yp_area"], "-", color=blue, label="Persson, Yang-Persson 2008")
    a.plot(p, col["persson_area"], "--", color=blue, label="Persson 2001 (uncorrected)")
    a.set_ylabel("A/A0 (-)")
    a = axes[1]
    a.plot(p, col["bem_gap_over_hrms"], "o-", color="k", ms=4, label="boundary elements")
    a.plot(p, col["yp_gap_over_hrms"], "-", color=blue, label="Persson, Yang-Persson 2008")
    a.plot(p, col["persson_gap_over_hrms"], "--", color=blue, label="Persson 2001")
    a.set_ylabel("mean gap u / h_rms (-)")
    a.set_yscale("linear")
    a = axes[2]
    a.plot(p, col["bem_spots_h"], "o-", color="k", ms=4, label="boundary elements: spots' solve")
    a.plot(p, col["yp_h"], "-", color=blue, label="Persson: k_s K / E* (Barber)")
    a.plot(p, col["mikic_h"], "-.", color=green, label="Mikic elastic on sigma, m")
    a.set_ylabel("h_c (W/(m^2 K)), k_s = 16.6 W/(m K)")
    for i, a in enumerate(axes):
        a.set_xscale("log")
        if i != 1:
            a.set_yscale("log")
        a.set_xlabel("p / E* (-)")
        a.grid(True, which="both", color="0.9")
        a.legend(fontsize=8)
    fig.suptitle("Three routes on the same surfaces: self-affine, H 0.8, q_s/q_r 16, 512^2 pixels, "
                 "8 seeds (E* = 1 GPa, h'_rms = 0.1)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out + ".svg")
    fig.savefig(out + ".png", dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
