"""The whole study on a small parent with short maneuvers: every table and file (HIFI; figures: see
test_vft_trim_and_restart)."""

from __future__ import annotations

import json

import pytest

import fightersim as fs
from fightersim import vft
from fightersim.maneuvers import library
from fightersim.signals import inputs as sig


def test_the_study_writes_tables_1_to_6_beside_the_papers_numbers(hifi_data, tmp_path):
    short = {
        "pitch_doublet": library.pitch_doublet(amplitude=0.25, start=0.2, width=0.4, t_final=1.5),
        "yaw_doublet": library.yaw_doublet(amplitude=0.3, start=0.2, width=0.4, t_final=1.5),
        "long_multisine": library.Maneuver("long_multisine", 1.5, {"elevator_deg": sig.doublet(1.0, 0.2, 0.3)}),
        "lat_multisine": library.Maneuver("lat_multisine", 1.5, {"aileron_deg": sig.doublet(1.5, 0.2, 0.3),
                                                                 "rudder_deg": sig.doublet(1.5, 0.8, 0.3)}),
    }
    settings = vft.StudySettings(n_panels=120, hifi_data=str(hifi_data), maneuvers=short)
    res = vft.run_study(settings, out=tmp_path, plots=False)
    assert sorted(res.tables) == [1, 2, 3, 4, 5, 6] and sorted(res.tables_models) == [5, 6]
    assert res.restart.trim.residual.max_linear_g < vft.ACCEL_TOL_G
    longitudinal, lateral = ("CL", "CD", "Cm"), ("CY", "Cl", "Cn")
    for n, coeffs in ((1, longitudinal), (2, lateral), (5, longitudinal), (6, lateral)):
        assert res.tables[n].channels == list(coeffs)
    # CL is the coefficient the parent reproduces best: its doublet is the tables' within a few percent
    assert res.tables[1]["CL"].nrmse > 0.8
    # the tables' own models predict the tables' new maneuvers (the identification is sound)
    assert res.tables_models[5]["CL"].nrmse > 0.9
    if res.published:  # the paper's numbers beside ours
        assert "NRMSE paper" in res.table_text(1) and "0.920" in res.table_text(1)
    names = {p.name for p in res.files}
    for n in range(1, 7):
        assert {f"table_{n}.txt", f"table_{n}.md", f"table_{n}.csv"} <= names
    assert {"restart.pkl", "report.md", "summary.json",
            "lat_multisine_parent.csv"} <= names
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["real_trim_residual"]["linear_g"] and "coupled_total" in summary["timings"]
    with pytest.raises(fs.InputError, match="'loop' is not a maneuver of the study"):
        vft.run_study(vft.StudySettings(n_panels=120, maneuvers={"loop": short["pitch_doublet"]}))
