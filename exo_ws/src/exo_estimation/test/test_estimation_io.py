"""Bad inputs, parameter files, the case/result NPZ formats and the `exo estimate` exit codes."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from exo_estimation.errors import CaseFormatError, MeasurementError
from exo_estimation.estimation import batch, case_generator
from exo_estimation.estimation.case_generator import generate_case
from exo_estimation.estimation.case_io import case_frames, read_case, read_result, write_case
from exo_estimation.estimation.estimator import Estimator
from exo_estimation.estimation.params import EstimatorParams
from test_estimation_exact import model


@pytest.fixture(scope="module")
def case_file(tmp_path_factory):
    hm = model("01")
    p = tmp_path_factory.mktemp("case") / "case.npz"
    write_case(str(p), generate_case(hm, 6))
    return p


def _frame(case_file):
    return next(case_frames(read_case(str(case_file))))


@pytest.mark.parametrize("field,change", [
    ("imu_acc", lambda f: f.imu_acc.__setitem__((2, 1), np.nan)),
    ("s", lambda f: setattr(f, "s", f.s[:-1])),
    ("contact_wrenches", lambda f: f.contact_wrenches.__setitem__((0, 0), np.inf)),
    ("base_quat_xyzw", lambda f: setattr(f, "base_quat_xyzw", np.array([0, 0, 0, 2.0]))),
    ("joint_names", lambda f: setattr(f, "joint_names", ("jNope",) + tuple(f.joint_names)[1:])),
    ("contact_links", lambda f: setattr(f, "contact_links", ("LeftFoot", "Moon"))),
    ("imu_links", lambda f: setattr(f, "imu_links", ("Tail",) + tuple(f.imu_links)[1:])),
    ("exo_forces", lambda f: setattr(f, "exo_forces", np.zeros((2, 3)))),
])
def test_bad_frame_raises_measurement_error_naming_the_field(case_file, field, change):
    hm = model("01")
    est = Estimator(hm)
    frame = _frame(case_file)
    frame = dataclasses.replace(frame, imu_acc=frame.imu_acc.copy(), contact_wrenches=frame.contact_wrenches.copy())
    change(frame)
    with pytest.raises(MeasurementError) as ei:
        est.estimate(frame)
    assert ei.value.field == field
    # the estimator keeps working after a bad frame
    good = est.estimate(_frame(case_file))
    assert np.all(np.isfinite(good.tau))


def test_missing_imu_is_flagged_and_removed(case_file):
    est = Estimator(model("01"))
    frame = _frame(case_file)
    full = est.estimate(frame)
    frame.imu_links, frame.imu_acc = tuple(frame.imu_links)[1:], frame.imu_acc[1:]
    r = est.estimate(frame)
    assert "accelerometers" in r.degraded and "accelerometers" not in full.degraded
    assert np.allclose(r.tau, full.tau, atol=1e-2)  # the other sensors still determine it


def test_params_yaml_and_bad_keys(tmp_path):
    p = tmp_path / "p.yaml"
    p.write_text("estimator:\n  foot_ft_cov: [1, 1, 1, 0.1, 0.1, 0.1]\n  model_cov: 2.0e-4\n"
                 "  payloads: [{link: RightHand, mass: 1.0, point: [0, 0, 0]}]\n")
    P = EstimatorParams.from_yaml(str(p))
    assert P.model_cov == 2e-4 and P.foot_ft_cov == (1, 1, 1, 0.1, 0.1, 0.1) and P.payloads[0].mass == 1.0
    assert EstimatorParams().accelerometer_cov == 1.1e-3 and EstimatorParams().joint_acc_cov == 6.66e-6
    p.write_text("estimator:\n  modle_cov: 1\n")
    with pytest.raises(MeasurementError) as ei:
        EstimatorParams.from_yaml(str(p))
    assert ei.value.field == "modle_cov"
    with pytest.raises(MeasurementError) as ei:
        EstimatorParams(accelerometer_cov=-1.0)
    assert ei.value.field == "accelerometer_cov"


def test_case_round_trip_and_missing_key(tmp_path):
    hm = model("01")
    case = generate_case(hm, 3)
    p = tmp_path / "c.npz"
    write_case(str(p), case)
    back = read_case(str(p))
    for k in ("t", "s", "imu_acc", "contact_wrenches", "exo_forces", "tau_true", "hand_wrenches_true"):
        np.testing.assert_array_equal(back[k], case[k])
    assert back["joint_names"] == tuple(case["joint_names"]) and back["exo_force_frame"] == "world"
    bad = dict(case)
    del bad["imu_acc"]
    write_case(str(p), bad)
    with pytest.raises(CaseFormatError) as ei:
        read_case(str(p))
    assert ei.value.key == "imu_acc"
    bad = dict(case, contact_wrenches=case["contact_wrenches"][:, :, :5])
    write_case(str(p), bad)
    with pytest.raises(CaseFormatError) as ei:
        read_case(str(p))
    assert ei.value.key == "contact_wrenches"


def test_cli_make_case_estimate_and_exit_codes(tmp_path, capsys):
    c, r = tmp_path / "c.npz", tmp_path / "r.npz"
    urdf = "exoSubject01"
    assert case_generator.main(["--urdf", urdf, "--frames", "5", "--out", str(c)]) == 0
    assert batch.main([str(c), "--out", str(r)]) == 0
    err = capsys.readouterr().err
    assert "100.0 %" in err and "frames/s" in err
    res = read_result(str(r))
    case = read_case(str(c))
    assert res["tau"].shape == (5, 48) and res["ext_wrenches"].shape == (5, 49, 6)
    assert np.sqrt(np.mean((res["tau"] - case["tau_true"]) ** 2)) < 1e-3
    assert np.all(res["tau_var"] > 0)
    # a bad key: exit 2, the key named
    z = dict(np.load(str(c)))
    z["base_twist"] = z["base_twist"][:, :5]
    np.savez(str(c), **z)
    assert batch.main([str(c), "--out", str(r)]) == 2
    assert "base_twist" in capsys.readouterr().err
    # not identifiable (no payload: both hands free): exit 3 naming the frame
    assert case_generator.main(["--urdf", urdf, "--frames", "2", "--out", str(c), "--payload", "0"]) == 0
    assert batch.main([str(c), "--out", str(r), "--quiet"]) == 3
    assert "frame 0" in capsys.readouterr().err
    # task2 mode on the same case works (hands assumed free)
    assert batch.main([str(c), "--out", str(r), "--mode", "task2", "--quiet"]) == 0
    # a bad parameter file key: exit 2 naming it
    p = tmp_path / "p.yaml"
    p.write_text("estimator:\n  foo: 1\n")
    assert batch.main([str(c), "--out", str(r), "--params", str(p)]) == 2
    assert "foo" in capsys.readouterr().err
