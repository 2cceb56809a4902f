"""Design sweep on Dask: a small grid on a local cluster, resume without redoing
finished runs, and a failing design recorded with the FMU's message."""

import csv
import math
from trackedstation import sweep


def test_small_grid_resume_and_recorded_failure(fmu_path, tmp_path):
    bad = {"hsu.chargePressure": 0.5e5, "hsu.dampingRebound": 1.5e5, "road.speed": 8.0, "road.isoClass": 4}
    stats = sweep.run_sweep(sweep.SMALL, tmp_path, workers=1, distance=60.0, extra=[bad], quiet=True)
    assert stats["runs"] == 5 and stats["failed"] == 1 and stats["skipped"] == 0
    with (tmp_path / "results.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 5
    ok = [r for r in rows if r["status"] == "ok"]
    for r in ok:
        for m in ["ride.awRms", "ride.vdv", "ride.absorbedPower", "travel_bump_max", "travel_rebound_max", "stop_time", "liftoff_time"]:
            assert math.isfinite(float(r[m])) and float(r[m]) >= 0.0, (m, r[m])
    # a rougher road shakes the hull more, at either charge
    by = {(float(r["hsu.chargePressure"]), int(float(r["road.isoClass"]))): float(r["ride.awRms"]) for r in ok}
    assert by[(90e5, 5)] > by[(90e5, 4)] and by[(130e5, 5)] > by[(130e5, 4)]
    failed = next(r for r in rows if r["status"] == "failed")
    assert "hsu.chargePressure" in failed["message"] and "50000" in failed["message"], failed["message"]
    # resume: nothing is run again
    again = sweep.run_sweep(sweep.SMALL, tmp_path, workers=1, distance=60.0, extra=[bad], quiet=True)
    assert again["runs"] == 0 and again["skipped"] == 5
    # a resume with another setting would mix results: refused with a message
    import pytest

    with pytest.raises(SystemExit, match="other settings"):
        sweep.run_sweep(sweep.SMALL, tmp_path, workers=1, distance=80.0, extra=[bad], quiet=True)
    assert again["workers"] == 1
    sweep.heatmaps(tmp_path)
    assert (tmp_path / "heatmap_awRms.png").exists() and (tmp_path / "heatmap_absorbedPower.png").exists()
