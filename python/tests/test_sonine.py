"""roughcool.sonine and sonine_trajectory: smooth spheres against van Noije & Ernst (1998), the Gaussian ratio against
Eq. (24) in closed form, the elastic perfectly rough gas against energy conservation and equipartition, Haff's law
with the Sonine-corrected cooling rate, and the same numbers as the command."""
import math

import numpy as np
import pytest

import roughcool as rc

FIG2 = dict(eps=0.9, mu=0.5, beta0=0.5)


def a2_van_noije_ernst(eps):
    # van Noije & Ernst, Granular Matter 1, 57 (1998): the first Sonine coefficient of smooth inelastic spheres
    return 16 * (1 - eps) * (1 - 2 * eps**2) / (81 - 17 * eps + 30 * eps**2 * (1 - eps))


def gaussian_ratio_mu_inf(eps, beta0, q=0.4):
    # Eq. (24): k = X + sqrt(X^2 + 1) with eta0 = q (1 + beta0) / (2 (1 + q))
    e0 = q * (1 + beta0) / (2 * (1 + q))
    x = q / (2 * e0**2) * ((1 - eps**2) / 4 + e0**2 * (1 - q**2) / q**2 - e0 * (1 - q) / q)
    return x + math.sqrt(x * x + 1)


@pytest.mark.parametrize("eps", [0.2, 0.5, 0.8, 0.9, 0.99])
def test_smooth_spheres_are_van_noije_and_ernst(eps):
    s = rc.sonine(eps=eps, mu=0.0, beta0=0.5)
    a2 = a2_van_noije_ernst(eps)
    assert s["a20"] == pytest.approx(a2, rel=1e-10, abs=1e-14)
    # the cooling rate -d ln T/ds of smooth spheres with their a2: (1 - eps^2)/4 (1 + 3 a2/16)
    assert s["cooling_rate"] == pytest.approx((1 - eps**2) / 4 * (1 + 3 * a2 / 16), rel=1e-10)
    # no torque, no spin: the spin quantities do not exist, and the result says why
    assert s["theta"] is None and s["a02"] is None and s["a11"] is None
    assert s["reason"].startswith("no spin") and s["closure_breaks"] is False


@pytest.mark.parametrize("eps,beta0", [(0.9, 0.5), (0.7, 0.0), (0.9, -0.5), (0.5, 0.9)])
def test_gaussian_theta_at_mu_inf_is_eq24(eps, beta0):
    s = rc.sonine(eps=eps, mu=math.inf, beta0=beta0)
    assert s["gaussian_theta"] == pytest.approx(gaussian_ratio_mu_inf(eps, beta0), rel=1e-8)


def test_elastic_perfectly_rough_gas_is_at_equipartition():
    # eps = 1, beta0 = 1: energy is conserved and the Maxwellian at T_rot = T_tr is stationary
    s = rc.sonine(eps=1.0, mu=math.inf, beta0=1.0)
    assert s["theta"] == pytest.approx(1.0, rel=1e-12)
    for k in ("a20", "a02", "a11"):
        assert abs(s[k]) < 1e-12
    # a trajectory from R(0) = 0.3 conserves T + R and relaxes to T = R = 0.65 with Gaussian statistics
    t = rc.sonine_trajectory(eps=1.0, mu=math.inf, beta0=1.0, R0=0.3, tau=[0.0, 1.0, 10.0, 1e3])
    np.testing.assert_allclose(t["T"] + t["R"], 1.3, rtol=1e-9)
    assert t["T"][-1] == pytest.approx(0.65, rel=1e-9) and t["R"][-1] == pytest.approx(0.65, rel=1e-9)
    assert max(abs(t[k][-1]) for k in ("a20", "a02", "a11")) < 1e-9
    assert t["closure"] == "holds" and t["breakdown_tau"] is None


def test_smooth_trajectory_cools_by_haffs_law_with_the_sonine_rate():
    # mu = 0: R keeps its initial value; a20 relaxes to van Noije & Ernst's a2 (up to the O(a2^2) the trajectory
    # keeps), and T^{-1/2} grows at (1 - eps^2)/8 (1 + 3 a2/16) per unit tau (dT/dtau = -zeta T^{3/2}).
    eps = 0.8
    t = rc.sonine_trajectory(eps=eps, mu=0.0, R0=0.3, tau=[0.0, 10.0, 1e3, 1e4, 1e5])
    np.testing.assert_array_equal(t["tau"], [0.0, 10.0, 1e3, 1e4, 1e5])
    np.testing.assert_allclose(t["R"], 0.3, rtol=1e-12)
    a2 = a2_van_noije_ernst(eps)
    assert abs(t["a20"][-1] - a2) < 2 * a2**2
    slope = np.diff(t["T"][-2:] ** -0.5)[0] / np.diff(t["tau"][-2:])[0]
    assert slope == pytest.approx((1 - eps**2) / 8 * (1 + 3 * a2 / 16), rel=1e-5)


def test_where_the_closure_breaks_it_says_so():
    # near the fold of the intermediate phase the only stationary solution repels
    s = rc.sonine(eps=0.9, mu=0.12, beta0=0.5)
    assert s["theta"] is None and s["closure_breaks"] is True
    assert "no stable stationary state" in s["closure_reason"] and s["unstable_theta"] > 1
    t = rc.sonine_trajectory(eps=0.9, mu=0.12, beta0=0.5, tau_max=1e4, points=5)
    assert t["breakdown_tau"] is not None and t["closure"].startswith("a cumulant reached")
    assert len(t["tau"]) < 5 and t["tau"][-1] == t["breakdown_tau"]
    assert max(abs(t["a02"][-1]), abs(t["a20"][-1]), abs(t["a11"][-1])) > 1


def test_the_module_gives_what_the_command_gives(cli):
    for mat in (FIG2, dict(eps=0.9, mu=0.0, beta0=0.5), dict(eps=0.9, mu=0.12, beta0=0.5),
                dict(eps=0.8, mu=1.0, beta0=0.2, beta_min=-0.3)):
        args = [x for k, v in mat.items() for x in ("--" + k.replace("_", "-"), v)]
        j = cli("sonine", *args, "--json")
        s = rc.sonine(**mat)
        assert [k for k in s if k != "provenance"] == [k for k in j if k != "meta"]
        for key in j:
            if key != "meta":
                assert s[key] == j[key], (mat, key)
        meta = {k: v for k, v in s["provenance"].items() if k != "interface"}
        assert meta == j["meta"] and s["provenance"]["interface"] == "python"
    j = cli("sonine", "--eps", 0.9, "--mu", 0.5, "--beta0", 0.5, "--tau-max", 1e4, "--points", 5, "--R0", 2, "--json")
    t = rc.sonine_trajectory(**FIG2, R0=2, tau_max=1e4, points=5)
    for i, col in enumerate(j["columns"]):
        assert list(t[col]) == [row[i] for row in j["rows"]], col
    assert {k: v for k, v in t["provenance"].items() if k != "interface"} == j["meta"]


@pytest.mark.parametrize("call,message", [
    (lambda: rc.sonine(eps=1.5), r"^eps = 1.5 is out of range: allowed \[0, 1\]"),
    (lambda: rc.sonine(q=1e-4), r"^q = 0.0001 is out of range: allowed \[1e-3, 2/3\]"),
    (lambda: rc.sonine(rel_tol=0.1), r"^rel_tol = 0.1 is out of range: allowed \[1e-14, 1e-2\]"),
    (lambda: rc.sonine_trajectory(R0=0), r"^R0 = 0 is out of range: allowed \(0, 1e6\]"),
    (lambda: rc.sonine_trajectory(tau_max=1e13), r"^tau_max = 10000000000000 is out of range"),
    (lambda: rc.sonine_trajectory(tau=[1.0, 0.5]), r"^tau = 0.5 is out of range: allowed strictly increasing"),
    (lambda: rc.sonine_trajectory(tau=[1.0], points=3), r"^tau and points are two ways"),
    (lambda: rc.sonine_trajectory(points=1), r"^points = 1 is out of range"),
])
def test_bad_input_raises_value_error_naming_the_parameter(call, message):
    with pytest.raises(ValueError, match=message) as e:
        call()
    assert "\n" not in str(e.value)
