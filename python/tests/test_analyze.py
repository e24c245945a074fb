"""roughcool.read_snapshot (HDF5, with positions) and roughcool.analyze against moments computed here in numpy."""
import math

import numpy as np
import pytest

import roughcool as rc


def test_event_driven_snapshot_has_positions_in_the_box(tmp_path):
    s = rc.sim(N=500, phi=0.05, tau_max=5, equilibration=20, out=str(tmp_path / "run"), snapshot_tau=[5])
    snap = rc.read_snapshot(s["snapshots"][0])
    r, L = snap["position"], snap["box_length"]
    assert r.shape == (500, 3) and np.all((r >= 0) & (r < L))
    # phi = N (pi/6) a^3 / L^3 with a = 1
    assert 500 * math.pi / 6 / L**3 == pytest.approx(0.05, rel=1e-12) and snap["phi"] == pytest.approx(0.05)
    assert sorted(snap["id"]) == list(range(500))
    # no two spheres overlap: every distance (periodic) at least one diameter, up to rounding
    d = r[:, None, :] - r[None, :, :]
    d -= L * np.round(d / L)
    dist = np.sqrt((d**2).sum(axis=2)) + np.eye(500) * L
    assert dist.min() > 1 - 1e-9


def test_analyze_moments_match_numpy(tmp_path):
    d = rc.dsmc(N=20000, eps=0.8, mu=0.3, R0=1.0, tau_max=10, out=str(tmp_path / "d"), snapshot_tau=[1, 10])
    a = rc.analyze(d["snapshots"][1])
    snap = rc.read_snapshot(d["snapshots"][1])
    c = snap["velocity"] - snap["velocity"].mean(axis=0)
    c2 = (c**2).sum(axis=1)
    kurt = np.mean((c**4).mean(axis=0) / (c**2).mean(axis=0) ** 2)
    assert a["velocity"]["v_kurtosis"] == pytest.approx(kurt, rel=1e-10)
    assert a["velocity"]["a20"] == pytest.approx(0.6 * (c2**2).mean() / c2.mean() ** 2 - 1, rel=1e-9, abs=1e-12)
    assert a["N"] == 20000 and a["spatial"].startswith("not applicable")
    both = rc.analyze(d["snapshots"], grid=4)
    assert [s["tau"] for s in both["snapshots"]] == [1.0, 10.0] and "v_kurtosis_se" in both["velocity"]
    assert both["provenance"]["command"] == "analyze" and both["provenance"]["interface"] == "python"


def test_analyze_bad_input():
    with pytest.raises(ValueError, match=r"grid = 1 is out of range"):
        rc.analyze("any.h5", grid=1)
    with pytest.raises(ValueError, match="missing.h5"):
        rc.analyze("missing.h5")
