"""roughcool.cool against Haff's law, the constant-beta (mu = inf) equations and an independent scipy integration."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import roughcool as rc


def test_smooth_spheres_follow_haffs_law():
    # mu = 0: dT/dtau = -(1 - eps^2)/4 T^{3/2}, so T = T0 / (1 + (1 - eps^2) sqrt(T0) tau / 8)^2 and R = R0.
    # The integrator's global error stays below rtol = 1e-10 (calibrated); 1e-9 leaves a factor 10 of margin.
    tau = np.geomspace(1e-3, 1e8, 45)
    c = rc.cool(eps=0.8, mu=0.0, T0=2.0, R0=0.3, tau=tau, model="full")
    haff = 2.0 / (1 + (1 - 0.8**2) * math.sqrt(2.0) * tau / 8) ** 2
    np.testing.assert_allclose(c["T"], haff, rtol=1e-9)
    np.testing.assert_allclose(c["R"], 0.3, rtol=1e-9)
    np.testing.assert_array_equal(c["tau"], tau)
    assert c["model"] == "full"


def hz_rhs(eps, beta0, q):
    # mu = inf, Huthmann & Zippelius, Phys. Rev. E 56, R6275 (1997): eta = q (1 + beta0) / (2 (1 + q)),
    # dT/dtau = -A T^{3/2} + B T^{1/2} R, dR/dtau = B T^{3/2} - C T^{1/2} R.
    e = q * (1 + beta0) / (2 * (1 + q))
    A, B, C = (1 - eps**2) / 4 + e * (1 - e), e**2 / q, e / q * (1 - e / q)

    def f(tau, y):
        T, R = y
        s = math.sqrt(T)
        return [s * (-A * T + B * R), s * (B * T - C * R)]

    return f, (A, B, C)


@pytest.mark.parametrize("eps,beta0,R0", [(0.9, 0.5, 0.0), (0.6, -0.3, 2.0), (1.0, 0.8, 0.1)])
def test_constant_beta_against_scipy(eps, beta0, R0):
    f, _ = hz_rhs(eps, beta0, 0.4)
    tau = np.geomspace(1e-2, 100, 9)
    ref = solve_ivp(f, (0, 100), [1.0, R0], method="DOP853", rtol=1e-13, atol=1e-16, t_eval=tau)
    c = rc.cool(eps=eps, mu=math.inf, beta0=beta0, R0=R0, tau=tau)
    np.testing.assert_allclose(c["T"], ref.y[0], rtol=2e-9)
    np.testing.assert_allclose(c["R"], ref.y[1], rtol=2e-9)


def test_constant_beta_ratio_reaches_its_closed_form():
    # The stationary R/T = k of the linear system: B k^2 + (C - A) k - B = 0 (positive root).
    _, (A, B, C) = hz_rhs(0.9, 0.5, 0.4)
    k = ((A - C) + math.sqrt((A - C) ** 2 + 4 * B**2)) / (2 * B)
    c = rc.cool(eps=0.9, mu=math.inf, beta0=0.5, tau=[1e6])
    assert c["R_over_T"][0] == pytest.approx(k, rel=1e-9)
    # and T on the asymptotic Haff law of the fixed point: T tau^2 -> 4 / (A - B k)^2, to O(1/tau)
    assert c["T"][0] * 1e12 == pytest.approx(4 / (A - B * k) ** 2, rel=1e-3)
    assert rc.ratio(eps=0.9, mu=math.inf, beta0=0.5)["k"][0] == pytest.approx(k, rel=1e-13)


def test_default_grid_and_provenance():
    c = rc.cool()
    assert len(c["tau"]) == 61 and c["tau"][0] == pytest.approx(1e-3) and c["tau"][-1] == pytest.approx(1e6)
    p = c["provenance"]
    assert p["command"] == "cool" and p["method"] == "gsl-rk8pd" and p["rtol"] == 1e-10
    assert (p["eps"], p["mu"], p["beta0"]) == (0.9, 0.5, 0.5) and p["steps"] > 0
    g = rc.cool(tau_min=1, tau_max=10, points=3)
    np.testing.assert_allclose(g["tau"], [1, math.sqrt(10), 10], rtol=1e-15)


def test_models_agree_within_their_bounds():
    # The small-mu model (Eqs. 20-21) with its a-priori bound on the deviation from Eq. (18).
    full = rc.cool(mu=1e-3, R0=0.5, tau_max=1e3)
    small = rc.cool(mu=1e-3, R0=0.5, tau_max=1e3, model="small-mu", rtol=1e-3)
    assert small["model"] == "small-mu"
    bound = small["model_error_bound"]
    assert 0 < bound < 0.05
    np.testing.assert_allclose(small["T"], full["T"], rtol=bound)
    np.testing.assert_allclose(small["R"], full["R"], rtol=bound)
    auto = rc.cool(mu=0.0, model="auto")
    assert auto["model"] == "smooth"


def test_same_numbers_as_the_command_line(cli):
    j = cli("cool", "--eps", 0.8, "--mu", 0.2, "--beta0", -0.3, "--R0", 0.4, "--tau", "0.5,10,1000", "--json")
    c = rc.cool(eps=0.8, mu=0.2, beta0=-0.3, R0=0.4, tau=[0.5, 10, 1000])
    rows = np.array(j["rows"])
    np.testing.assert_array_equal(c["T"], rows[:, j["columns"].index("T")])
    np.testing.assert_array_equal(c["R"], rows[:, j["columns"].index("R")])


@pytest.mark.parametrize("kwargs,message", [
    (dict(T0=-1.0), "T0 = -1 is out of range"),
    (dict(R0=-0.1), "R0 = -0.1 is out of range"),
    (dict(method="euler"), "method = euler is out of range: allowed cvode-bdf, cvode-adams, gsl-rk8pd"),
    (dict(model="fast"), "model = fast is out of range: allowed full, small-mu, smooth or auto"),
    (dict(rtol=0.0), "rtol = 0 is out of range"),
    (dict(method="cvode-bdf", rtol=1e-12), "rtol = 1e-12 is out of range: allowed [2e-11, 0.5] with method cvode-bdf"),
    (dict(rtol=1e-14), "rtol = 1e-14 is out of range: allowed [1e-13, 0.5] with method gsl-rk8pd"),
    (dict(tau=[1.0, 0.5]), "tau"),
    (dict(tau=[1.0], tau_max=5.0), "tau and tau_max are two ways of giving the output times: give one"),
    (dict(tau_min=10.0, tau_max=1.0), "tau_max = 1 is out of range"),
    (dict(points=1), "points = 1 is out of range: allowed an integer in [2, 1000000]"),
    (dict(mu=-1.0), "mu = -1 is out of range"),
])
def test_bad_input_raises_value_error(kwargs, message):
    with pytest.raises(ValueError) as e:
        rc.cool(**kwargs)
    assert str(e.value).startswith(message)
