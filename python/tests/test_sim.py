"""roughcool.sim, dsmc and read_snapshot: conservation laws, Haff's law, the snapshot's own moments, the GIL."""
import math
import threading

import numpy as np
import pytest

import roughcool as rc


def haff(eps, tau):
    return 1 / (1 + (1 - eps**2) * tau / 8) ** 2


def test_dsmc_smooth_spheres_cool_by_haffs_law():
    # mu = 0: the spins never change (R = R0 exactly) and T follows Haff's law up to the non-Gaussian correction
    # of the cooling rate (1 + 3 a2/16 with |a2| < 0.01 at eps = 0.9: < 2e-3 in T by tau = 100) and the noise of
    # the temperature of N = 20000 particles (relative sd sqrt(2/(3N)) = 6e-3): 2e-2 is three standard deviations.
    d = rc.dsmc(N=20000, eps=0.9, mu=0.0, R0=0.5, tau_max=100, seed=3)
    assert d["tau"][0] == 0 and d["tau"][-1] == 100
    np.testing.assert_allclose(d["T"], haff(0.9, d["tau"]), rtol=2e-2)
    assert abs(d["T"][-1] / haff(0.9, 100.0) - 1) > 1e-6  # a measurement, not the formula
    np.testing.assert_allclose(d["R"], 0.5, rtol=1e-12)
    assert d["stopped_by"] == "tau_max" and d["snapshots"] == []
    p = d["provenance"]
    assert p["command"] == "dsmc" and p["interface"] == "python" and p["seed"] == 3 and p["N"] == 20000


def test_sim_elastic_smooth_spheres_conserve_energy():
    # eps = 1, mu = 0: every collision conserves the kinetic energy, and total momentum stays zero, so T = 1.
    s = rc.sim(N=500, eps=1.0, mu=0.0, tau_max=5, equilibration=20)
    np.testing.assert_allclose(s["T"], 1.0, rtol=1e-9)
    assert s["collisions"] > 0 and np.all(np.diff(s["collisions_per_particle"]) >= 0)
    assert s["provenance"]["command"] == "sim"


def test_sim_default_packing_fraction_is_the_diameter_reading():
    # As roughcool sim, report and paper: the paper's rho = 0.101 read with a the diameter, phi = rho / 8.
    s = rc.sim(N=400, tau_max=0.1, equilibration=20)
    assert s["provenance"]["phi"] == 0.101 / 8
    assert "read with a the diameter" in s["provenance"]["phi_reading"]


def test_sim_check_passes_after_an_equilibration_of_one_epoch():
    # The invariant check (no overlaps, momentum, energy bookkeeping) at every synchronisation point; with
    # equilibration 20 or 30 and epoch 20 the first check follows epochs of the equilibration alone.
    for equilibration in (20, 30):
        s = rc.sim(N=500, equilibration=equilibration, epoch=20, tau_max=5, check=True, seed=2)
        assert s["stopped_by"] == "tau_max" and s["tau"][-1] == 5


def test_replicas_do_not_depend_on_threads():
    one = rc.dsmc(N=2000, tau_max=10, replicas=3, threads=1, seed=5)
    two = rc.dsmc(N=2000, tau_max=10, replicas=3, threads=2, seed=5)
    np.testing.assert_array_equal(one["T"], two["T"])
    assert len(one["replicas"]) == 3 and "T_se" in one
    # the mean is the mean of the replicas' own series
    np.testing.assert_allclose(one["T"], np.mean([r["T"] for r in one["replicas"]], axis=0), rtol=1e-15)
    se = np.std([r["T"] for r in one["replicas"]], axis=0, ddof=1) / math.sqrt(3)
    np.testing.assert_allclose(one["T_se"], se, rtol=1e-12, atol=1e-300)


def test_progress_reaches_one_and_a_raising_callback_ends_the_run():
    seen = []
    rc.dsmc(N=2000, tau_max=100, progress=seen.append)
    assert seen[-1] == 1.0 and seen == sorted(seen) and len(seen) >= 2

    def stop(fraction):
        raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        rc.sim(N=500, tau_max=100, equilibration=20, progress=stop)


def test_runs_release_the_gil():
    # While a run goes on in another thread, this one keeps running Python code.
    counter, done = 0, threading.Event()
    t = threading.Thread(target=lambda: (rc.dsmc(N=20000, tau_max=3000, seed=2), done.set()))
    t.start()
    while not done.is_set():
        counter += 1
    t.join()
    assert counter > 10000


def test_snapshots_hold_the_series_state(tmp_path):
    out = tmp_path / "run"
    d = rc.dsmc(N=5000, eps=0.8, mu=0.4, beta0=0.2, R0=0.3, tau_max=10, out=str(out), snapshot_tau=[1, 10])
    assert len(d["snapshots"]) == 2
    s = rc.read_snapshot(d["snapshots"][1])
    assert s["N"] == 5000 and s["tau"] == 10 and s["velocity"].shape == (5000, 3)
    v = s["velocity"] - s["velocity"].mean(axis=0)
    w = s["angular_velocity"] - s["angular_velocity"].mean(axis=0)
    # T_tr = m <|v|^2>/3 about the mean; T_rot = I <|w|^2>/3 with I/m = q a^2/4 (a = m = 1)
    assert (v**2).sum(axis=1).mean() / 3 == pytest.approx(s["T_tr"], rel=1e-12)
    assert s["q"] / 4 * (w**2).sum(axis=1).mean() / 3 == pytest.approx(s["T_rot"], rel=1e-12)
    i = list(d["tau"]).index(10.0)
    assert s["T_tr"] == pytest.approx(d["T"][i], rel=1e-12) and s["T_rot"] == pytest.approx(d["R"][i], rel=1e-12)
    assert s["provenance"]["eps"] == 0.8 and s["provenance"]["mu"] == 0.4
    with pytest.raises(ValueError, match="another run"):
        rc.dsmc(N=5000, tau_max=10, out=str(out), snapshot_tau=[1])
    again = rc.dsmc(N=5000, tau_max=10, out=str(out), snapshot_tau=[1], force=True)
    assert len(again["snapshots"]) == 1


def test_same_numbers_as_the_command_line(cli, tmp_path):
    import subprocess, os
    subprocess.run([os.environ["ROUGHCOOL_EXE"], "dsmc", "--N", "3000", "--eps", "0.85", "--mu", "0.3",
                    "--tau-max", "50", "--seed", "9", "--out", str(tmp_path / "cli")], check=True, capture_output=True)
    lines = [l for l in (tmp_path / "cli" / "series.csv").read_text().splitlines() if not l.startswith("#")]
    columns = lines[0].split(",")
    table = np.array([[float(x) for x in l.split(",")] for l in lines[1:]])
    d = rc.dsmc(N=3000, eps=0.85, mu=0.3, tau_max=50, seed=9)
    np.testing.assert_array_equal(d["T"], table[:, columns.index("T")])
    np.testing.assert_array_equal(d["R"], table[:, columns.index("R")])


@pytest.mark.parametrize("call,message", [
    (lambda: rc.dsmc(tau_max=-1), "tau_max = -1 is out of range"),
    (lambda: rc.dsmc(N=1, tau_max=1), "N = 1 is out of range: allowed an integer in [2, 2^30]"),
    (lambda: rc.dsmc(tau_max=1, replicas=0), "replicas = 0 is out of range"),
    (lambda: rc.dsmc(tau_max=1, seed=2**64), "seed = 18446744073709551616 is out of range"),
    (lambda: rc.dsmc(tau_max=1, snapshot_tau=[0.5]), "snapshot_tau needs an output directory"),
    (lambda: rc.sim(tau_max=1, phi=0.9), "phi = 0.9 is out of range"),
    (lambda: rc.sim(tau_max=1, queue="fifo"), "queue = fifo is out of range: allowed calendar or heap"),
    (lambda: rc.sim(tau_max=1, eps=-0.1), "eps = -0.1 is out of range"),
    (lambda: rc.read_snapshot("/nonexistent/snapshot.bin"), "/nonexistent/snapshot.bin"),
])
def test_bad_input_raises_value_error(call, message):
    with pytest.raises(ValueError) as e:
        call()
    assert message in str(e.value)
