# %% [markdown]
# # The Table 1 case in Python, and the paper's Fig. 5
#
# Bahrami et al. (2004), Table 1: rho = 25 mm, F = 50 N, sigma = 1.41 um, m = 0.107,
# E' = 112.1 GPa, Vickers c1 = 6.27 GPa, c2 = -0.15. Install the package with
# `pip install ./crates/roughcontact-py` and, for the plot, `pip install matplotlib`.

# %%
import roughcontact as rc

table1 = dict(radius="25mm", load="50N", roughness="1.41um", slope=0.107,
              modulus="112.1GPa", vickers_c1="6.27GPa", vickers_c2=-0.15)
s = rc.solve(**table1)
print(f"P0  = {s.max_pressure / 1e6:.1f} MPa  (Hertz {s.hertz.max_pressure / 1e6:.1f} MPa)")
print(f"a_L = {s.macrocontact_radius * 1e3:.3f} mm (Hertz {s.hertz.contact_radius * 1e3:.3f} mm)")
approx = rc.solve(model="approx", **table1)
print(f"approximate model: P0 = {approx.max_pressure / 1e6:.1f} MPa, a_L = {approx.macrocontact_radius * 1e3:.3f} mm")

# %% Fig. 5: pressure against Hertz, a_L marked
import numpy as np

try:
    import matplotlib.pyplot as plt
except ImportError:  # matplotlib is optional
    plt = None

r = s.profile.r
hertz = np.where(r < s.hertz.contact_radius,
                 s.hertz.max_pressure * np.sqrt(np.clip(1 - (r / s.hertz.contact_radius) ** 2, 0, None)), 0.0)
if plt is not None:
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(r * 1e3, s.profile.pressure / 1e6, label="present model")
    ax.plot(r * 1e3, hertz / 1e6, "--", label="Hertz")
    ax.axvline(s.macrocontact_radius * 1e3, color="k", ls=":", label=f"a_L = {s.macrocontact_radius * 1e3:.3f} mm")
    ax.set_xlim(0, 1.8 * s.macrocontact_radius * 1e3)
    ax.set_xlabel("r (mm)")
    ax.set_ylabel("P (MPa)")
    ax.set_title("Fig. 5  Pressure distribution, Table 1")
    ax.legend()
    fig.savefig("fig05-python.png", dpi=120, bbox_inches="tight")
    print("wrote fig05-python.png")
else:
    print("matplotlib not installed: skipping the plot")
