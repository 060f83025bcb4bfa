"""The Python module shellmuscle (controllers/app/python/module.cpp): models, activities, a run's
per-step table as a NumPy array and its summary as a dict. ctest runs this file with the module's
build folder on PYTHONPATH and the build's muscle cache (tests/CMakeLists.txt)."""

import math

import numpy as np
import pytest

import shellmuscle

BUILT_IN = ["abduction", "frontal_abduction", "forward_flexion", "external_rotation",
            "internal_rotation", "comb_hair", "drink", "reach_forward", "reach_across",
            "back_pocket"]
# the muscles of a run on the default model (getDefaultCuffAndDeltoidMuscleNames)
DEFAULT_MUSCLES = ["supraspinatus", "infraspinatus", "teres_minor", "subscapularis",
                   "deltoid_anterior", "deltoid_middle", "deltoid_posterior"]
# the anatomical ranges every activity stays within (ShoulderActivity.h)
ANATOMICAL_DEG = {"plane_of_elevation": (-90, 150), "elevation": (0, 180),
                  "axial_rotation": (-90, 90), "elbow_flexion": (0, 150)}


@pytest.fixture(scope="module")
def short_abduction():
    # 1 s of the abduction at 0.3 of its 90 deg: the controller tracks it (no saturated step)
    return shellmuscle.run("abduction", duration_s=1.0, amplitude=0.3, out="")


def test_activities_are_the_built_in_library_within_anatomical_ranges():
    activities = shellmuscle.activities()
    assert [a["name"] for a in activities] == BUILT_IN
    for a in activities:
        assert a["reference"], a["name"]
        assert a["default_duration_s"] > 0
        for dof, (low, high) in a["ranges_deg"].items():
            assert ANATOMICAL_DEG[dof][0] <= low <= high <= ANATOMICAL_DEG[dof][1], (a["name"], dof)


def test_default_model_lists_muscles_and_humerus_landmarks():
    model = shellmuscle.describe_model("default")
    assert model["run_muscles"] == DEFAULT_MUSCLES
    assert set(DEFAULT_MUSCLES) < set(model["muscles"])
    assert {"serratus_anterior_inferior", "latissimus_dorsi_middle"} <= set(model["muscles"])
    assert {"thorax", "clavicle", "scapula", "humerus", "forearm"} <= set(model["bones"])
    assert {"EM", "EL"} <= set(model["landmarks"]["humerus"])
    text = shellmuscle.model_info("default")
    for m in DEFAULT_MUSCLES:
        assert m in text


def test_bad_input_raises_an_error_naming_it():
    with pytest.raises(shellmuscle.Error, match="no_such_activity"):
        shellmuscle.run("no_such_activity", out="")
    with pytest.raises(shellmuscle.Error, match="--amplitude"):
        shellmuscle.run("abduction", amplitude=3.0, out="")
    with pytest.raises(shellmuscle.Error, match="--control-rate"):
        shellmuscle.run("abduction", control_rate_hz=1e5, out="")
    with pytest.raises(shellmuscle.Error, match="missing.osim"):
        shellmuscle.describe_model("missing.osim")


def test_run_returns_the_per_step_table_as_numpy(short_abduction):
    columns, data = short_abduction["columns"], short_abduction["data"]
    assert isinstance(data, np.ndarray)
    assert data.ndim == 2 and data.shape[1] == len(columns)
    assert columns[0] == "time"
    for name in ["EM_error", "EL_error", "gh_force_N", "gh_compression_N", "gh_shear_superior_N",
                 "gh_shear_anterior_N", "gh_angle_deg", "gh_outside_rim"]:
        assert name in columns
    for m in DEFAULT_MUSCLES:
        assert "activation_" + m in columns
    time = data[:, 0]
    assert np.all(np.diff(time) > 0)
    assert time[-1] == pytest.approx(1.0, abs=0.011)
    activations = data[:, [columns.index("activation_" + m) for m in DEFAULT_MUSCLES]]
    assert np.all((activations >= 0) & (activations <= 1))
    # the GH force magnitude is the norm of its three components in glenoid axes
    f = data[:, [columns.index(c) for c in
                 ["gh_compression_N", "gh_shear_superior_N", "gh_shear_anterior_N"]]]
    np.testing.assert_allclose(np.linalg.norm(f, axis=1), data[:, columns.index("gh_force_N")],
                               rtol=1e-9, atol=1e-9)


def test_summary_dict_matches_the_table(short_abduction):
    columns, data = short_abduction["columns"], short_abduction["data"]
    summary = short_abduction["summary"]
    assert summary["completed"] is True
    assert summary["steps"] == data.shape[0]
    assert summary["saturated_steps"] == 0
    assert summary["files"] == []
    for landmark in ["EM", "EL"]:
        error_m = data[:, columns.index(landmark + "_error")]
        rmse_mm = 1e3 * math.sqrt(float(np.mean(error_m ** 2)))
        assert summary["rmse_mm"][landmark] == pytest.approx(rmse_mm, rel=1e-9)
        assert summary["rmse_mm"][landmark] < 0.5  # tracked well within half a millimetre
        assert summary["max_error_mm"][landmark] == pytest.approx(1e3 * error_m.max(), rel=1e-9)
    for m in DEFAULT_MUSCLES:
        peak = data[:, columns.index("activation_" + m)].max()
        assert summary["peak_activation"][m] == pytest.approx(peak, rel=1e-9)
    force = data[:, columns.index("gh_force_N")]
    assert summary["gh_force_peak_N"] == pytest.approx(force.max(), rel=1e-9)
    assert summary["simulated_s"] == pytest.approx(1.0)
    assert summary["real_time_factor"] > 0


def test_run_scenario_returns_both_runs_and_their_differences():
    # a supraspinatus tear on the 1 s, 27 deg abduction: the torn muscle is gone from the
    # scenario's table, and the comparison's differences are those of the two runs
    result = shellmuscle.run_scenario("tear", muscles=["supraspinatus"], activity="abduction",
                                      duration_s=1.0, amplitude=0.3, out="")
    intact, torn, comparison = result["intact"], result["scenario"], result["comparison"]
    assert comparison["scenario"] == "tear_supraspinatus"
    assert comparison["completed"] is True
    assert "activation_supraspinatus" in intact["columns"]
    assert "activation_supraspinatus" not in torn["columns"]
    difference = comparison["difference"]
    assert difference["gh_force_peak_N"] == pytest.approx(
        torn["summary"]["gh_force_peak_N"] - intact["summary"]["gh_force_peak_N"], rel=1e-9)
    assert difference["activation"]["supraspinatus"]["scenario_peak"] is None
    middle = difference["activation"]["deltoid_middle"]
    assert middle["scenario_peak"] == pytest.approx(
        torn["summary"]["peak_activation"]["deltoid_middle"], rel=1e-12)
    with pytest.raises(shellmuscle.Error, match="amputation"):
        shellmuscle.run_scenario("amputation")
