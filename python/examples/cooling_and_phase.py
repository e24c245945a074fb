"""Cooling curves and the phase diagram of rough spheres, theory against DSMC, in one figure.

Usage: python3 cooling_and_phase.py [OUTPUT.png]   (default: cooling_and_phase.png in the current directory)
"""
import math
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt
import numpy as np

import roughcool as rc

out = sys.argv[1] if len(sys.argv) > 1 else "cooling_and_phase.png"
fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))

# Left: R/T against tau in the three phases at eps = 0.9, beta0 = 0.5 (mu1 = 0.102, mu2 = 0.229), from R(0) = 0
# (the smooth one from R(0) = 0.5), with a DSMC run of the intermediate material on top.
p = rc.mu1(eps=0.9, beta0=0.5)
tau = np.geomspace(1e-2, 1e6, 200)
for mu, label in [(0.05, "smooth"), (0.15, "intermediate"), (0.5, "rough"), (math.inf, "mu = inf")]:
    c = rc.cool(eps=0.9, mu=mu, beta0=0.5, R0=0.0 if mu > p["mu1"] else 0.5, tau=tau)
    left.loglog(c["tau"], c["R_over_T"], label=f"mu = {mu:g} ({label})" if mu < math.inf else "mu = inf")
d = rc.dsmc(N=20000, eps=0.9, mu=0.15, beta0=0.5, tau_max=1e4, seed=1)
left.loglog(d["tau"][1:], d["R"][1:] / d["T"][1:], "k.", label="DSMC, mu = 0.15 (N = 20000)")
left.set(xlabel="tau = nu sqrt(T_tr(0)) t", ylabel="R/T = T_rot/T_tr", title="eps = 0.9, beta0 = 0.5")
left.legend(fontsize=8)

# Right: the phase diagram at beta0 = 0.5 (Fig. 4 of the paper) and at two other beta0.
eps = np.linspace(0.0, 0.99, 100)
for beta0 in (-0.5, 0.0, 0.5):
    line = rc.phase(beta0=beta0, eps=eps)
    right.plot(eps, line["mu1"], label=f"mu1, beta0 = {beta0:g}")
right.plot(eps, line["mu2"], "k--", label="mu2 (Eq. 27)")
right.set(xlabel="eps", ylabel="mu", title="phases: smooth < mu1 < intermediate < mu2 < rough", ylim=(0, 1))
right.legend(fontsize=8)

fig.tight_layout()
fig.savefig(out, dpi=120)
print(f"wrote {out} (mu1 = {p['mu1']:.6f}, mu2 = {p['mu2']:.6f} at eps = 0.9, beta0 = 0.5)")
