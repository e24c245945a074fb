"""roughcool.ratio, mu1 and phase: Eq. (27), the fold against the zero count, continuation against Newton; phase
with escape=True: the rows of the rough phase, constant beta never escaping, the Maxwellian tail by scipy."""
import math

import numpy as np
import pytest
from scipy import stats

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


@pytest.fixture(scope="module")
def escape_rows():
    """The rough-phase rows at eps = 0.2 and 0.6 (beta0 = 0.5), mu = 0.6, 1.2 and inf: 5 tail theories."""
    return rc.phase(eps=[0.2, 0.6], beta0=0.5, escape=True, mu_points=2, mu_max=1.2)


def test_escape_rows_are_the_rough_phase_of_each_point(escape_rows):
    p = escape_rows
    # one row per friction of the grid above the point's mu2 = sqrt((1-eps)/(1+eps)) (Eq. 27), then mu = inf
    want = [(e, m) for e in (0.2, 0.6) for m in [0.6, 1.2, math.inf] if m > math.sqrt((1 - e) / (1 + e))]
    assert list(zip(p["eps"], p["mu"])) == want
    np.testing.assert_allclose(p["mu2"], np.sqrt((1 - p["eps"]) / (1 + p["eps"])), rtol=1e-15)
    np.testing.assert_allclose(p["mu1"], [rc.mu1(eps=e, beta0=0.5)["mu1"] for e in p["eps"]], rtol=1e-10)
    inf = np.isinf(p["mu"])
    # constant beta: the impulse grows with the spin and nothing escapes (docs/tail.md, Sec. 3)
    assert (p["escapes"][inf] == 0).all() and np.isinf(p["threshold"][inf]).all()
    assert (p["escape_fraction"][inf] == 0).all() and np.isinf(p["crossover_tau_N"][inf]).all()
    # finite mu, no floor: escape always exists; the share above the threshold is a Maxwellian tail
    # (|omega|^2 / (R/I) is chi-squared with 3 degrees of freedom, the rms spin sqrt(3 R/I))
    fin = ~inf
    assert (p["escapes"][fin] == 1).all()
    np.testing.assert_allclose(p["escape_fraction"][fin], stats.chi2.sf(3 * p["threshold"][fin] ** 2, 3), rtol=1e-8)
    np.testing.assert_allclose(p["expected_escapees"], 1e6 * p["escape_fraction"], rtol=1e-12)
    # the band: a typical sample of 1e6 holds an escapee at (0.6, 0.6) and overtakes its bulk, nowhere else here
    np.testing.assert_array_equal(p["intermediate_asymptote"], np.isfinite(p["crossover_tau_N"]))
    assert [(e, m) for e, m, b in zip(p["eps"], p["mu"], p["intermediate_asymptote"]) if b] == [(0.6, 0.6)]
    assert p["provenance"]["N"] == 1e6 and p["provenance"]["mu_points"] == 2


def test_escape_rows_are_the_tail_theory_at_their_material():
    p = rc.phase(eps=0.9, beta0=[0.5, 0.6], escape=True, N=1e8, mu_points=1, mu_max=0.5)
    assert list(p["beta0"]) == [0.5, 0.5, 0.6, 0.6] and "eps" not in p
    t = rc.tail(eps=0.9, mu=0.5, beta0=0.5, n=[1e8])
    assert p["threshold"][0] == t["threshold"] and p["expected_escapees"][0] == t["samples"][0]["expected_escapees"]
    assert p["crossover_tau_infinite"][0] == t["crossover_time"]


def test_escape_is_what_the_command_gives(cli, escape_rows):
    j = cli("phase", "--escape", "--points", 2, "--eps-min", 0.2, "--eps-max", 0.6, "--mu-points", 2, "--mu-max", 1.2,
            "--json")
    p = escape_rows
    assert [k for k in p if k != "provenance"] == j["columns"]
    for i, col in enumerate(j["columns"]):
        assert list(p[col]) == [math.inf if r[i] == "inf" else r[i] for r in j["rows"]], col


@pytest.mark.parametrize("call,message", [
    (lambda: rc.phase(eps=[0.2, 0.6], N=1e6), "phase: N is used with escape=True only"),
    (lambda: rc.phase(eps=[0.2, 0.6], mu_points=3), "phase: mu_points is used with escape=True only"),
    (lambda: rc.phase(eps=[0.2, 0.6], escape=True, N=0), "N = 0 is out of range: allowed [1, 1e15]"),
    (lambda: rc.phase(eps=[0.2, 0.6], escape=True, mu_max=0), "mu_max = 0 is out of range: allowed (0, 1e6]"),
    (lambda: rc.phase(eps=[0.2, 0.6], escape=True, mu_points=0), "mu_points = 0 is out of range"),
    (lambda: rc.phase(eps=[0.2, 0.6], beta0=[0.1, 0.5], escape=True), "phase: escape=True takes a line"),
])
def test_escape_bad_input_raises_value_error(call, message):
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value).startswith(message) and "\n" not in str(e.value)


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
