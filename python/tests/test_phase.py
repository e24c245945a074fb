"""roughcool.ratio, mu1 and phase: Eq. (27), the fold against the zero count, continuation against Newton."""
import math

import numpy as np
import pytest

import roughcool as rc


def test_mu2_is_eq27():
    for eps in (0.0, 0.3, 0.9, 0.99):
        assert rc.mu1(eps=eps, beta0=0.5)["mu2"] == pytest.approx(math.sqrt((1 - eps) / (1 + eps)), rel=1e-15)


@pytest.mark.parametrize("eps,beta0", [(0.9, 0.5), (0.5, -0.5), (0.95, 0.9)])
def test_zero_count_changes_at_mu1(eps, beta0):
    # mu1 is found as a fold (f = df/dx = 0); ratio counts the zeros of f from the maximum of (1 + y^2) f:
    # just below mu1 there is none (smooth), just above two (intermediate), above mu2 one (rough).
    p = rc.mu1(eps=eps, beta0=beta0)
    mu1, mu2 = p["mu1"], p["mu2"]
    assert 0 < mu1 < mu2
    assert rc.ratio(eps=eps, beta0=beta0, mu=mu1 * (1 - 1e-6))["phase"] == "smooth"
    above = rc.ratio(eps=eps, beta0=beta0, mu=mu1 * (1 + 1e-6))
    assert above["phase"] == "intermediate"
    assert above["stability"] == ["stable", "unstable"] and above["critical_ratio"] == above["k"][1]
    # the two zeros merge at the fold, splitting like sqrt(mu - mu1): 1e-2 apart at 1e-6 above it, 1e-4 at 1e-10
    near = rc.ratio(eps=eps, beta0=beta0, mu=mu1 * (1 + 1e-10))["k"]
    assert near == pytest.approx([p["k_fold"]] * 2, rel=1e-3)
    rough = rc.ratio(eps=eps, beta0=beta0, mu=mu2 * 1.01)
    assert rough["phase"] == "rough" and rough["critical_ratio"] is None and len(rough["k"]) == 1


def test_phase_line_matches_pointwise_mu1():
    eps = np.linspace(0.1, 0.99, 30)
    line = rc.phase(beta0=0.3, eps=eps)
    np.testing.assert_array_equal(line["eps"], eps)
    direct = [rc.mu1(eps=e, beta0=0.3)["mu1"] for e in eps]
    np.testing.assert_allclose(line["mu1"], direct, rtol=1e-10)
    np.testing.assert_allclose(line["mu2"], np.sqrt((1 - eps) / (1 + eps)), rtol=1e-15)
    b = np.linspace(-0.8, 0.9, 12)
    in_beta0 = rc.phase(eps=0.8, beta0=b)
    np.testing.assert_allclose(in_beta0["mu1"], [rc.mu1(eps=0.8, beta0=x)["mu1"] for x in b], rtol=1e-10)


def test_phase_grid():
    eps, b = np.linspace(0.2, 0.95, 8), np.array([-0.5, 0.0, 0.5])
    g = rc.phase(eps=eps, beta0=b)
    assert g["mu1"].shape == (3, 8)
    for i, beta0 in enumerate(b):
        np.testing.assert_allclose(g["mu1"][i], rc.phase(eps=eps, beta0=beta0)["mu1"], rtol=1e-12)


def test_same_numbers_as_the_command_line(cli):
    j = cli("ratio", "--eps", 0.87, "--mu", 0.25, "--beta0", 0.43, "--json")
    r = rc.ratio(eps=0.87, mu=0.25, beta0=0.43)
    assert list(r["k"]) == j["k"] and r["phase"] == j["phase"] and r["stability"] == j["stability"]
    assert r["critical_ratio"] == j["critical_ratio"]
    j = cli("mu1", "--eps", 0.9, "--beta0", 0.5, "--json")
    p = rc.mu1(eps=0.9, beta0=0.5)
    assert (p["mu1"], p["mu2"], p["x_fold"]) == (j["mu1"], j["mu2"], j["x_fold"])


@pytest.mark.parametrize("call,message", [
    (lambda: rc.mu1(eps=2.0), "eps = 2 is out of range"),
    (lambda: rc.mu1(beta0=-1.0), "beta0 = -1 is out of range"),
    (lambda: rc.ratio(q=0.9), "q = 0.9 is out of range"),
    (lambda: rc.phase(beta0=0.5, eps=[0.5, 0.4]), "eps = 0.4 is out of range: allowed strictly increasing values"),
    (lambda: rc.phase(beta0=0.5, eps=0.5), "phase: give eps or beta0 (or both) as an array"),
])
def test_bad_input_raises_value_error(call, message):
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value).startswith(message)
