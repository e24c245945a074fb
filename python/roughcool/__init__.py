"""roughcool: kinetic theory and simulation of freely cooling granular gases of rough spheres with Coulomb friction.

Units throughout: T = T_tr/T_tr(0) and R = T_rot/T_tr(0) (temperatures in units of the initial translational
temperature), tau = nu sqrt(T_tr(0)) t (time in units of the initial mean free time of the Enskog collision
frequency nu). Material keywords of every function: eps (normal restitution, [0, 1]), mu (Coulomb friction,
[0, inf], math.inf = constant tangential restitution), beta0 (tangential restitution of sticking contacts,
(-1, 1]), q (reduced moment of inertia 4I/(m a^2), (0, 2/3]) and beta_min (floor on the tangential restitution,
[-1, beta0]; -1 = none). Bad input raises ValueError naming the keyword and its allowed range.
"""
from ._core import (__version__, analyze, cool, dsmc, mu1, phase, rates, ratio, read_snapshot, sim, sonine,
                    sonine_trajectory, tagged_spin_rates, tail)

__all__ = ["__version__", "analyze", "cool", "dsmc", "mu1", "phase", "rates", "ratio", "read_snapshot", "sim",
           "sonine", "sonine_trajectory", "tagged_spin_rates", "tail"]
