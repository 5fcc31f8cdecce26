"""Noisy data at the default covariances (docs/models/estimator.md): the MAP weighting matters.

Noise is drawn with the default variances (IMUs, joint accelerations, shoes, exo); the hands'
wrenches are known (tool payload, no unmeasured support), so Task 1 has nothing to estimate and the
result is the MAP's fusion of shoes, IMUs and the model. Mis-scaling the foot F/T covariance by
100x either way makes the torques worse.
"""
from __future__ import annotations

import numpy as np

from exo_estimation.estimation.case_generator import generate_case
from exo_estimation.estimation.case_io import case_frames, case_payloads
from exo_estimation.estimation.estimator import Estimator
from exo_estimation.estimation.params import EstimatorParams
from test_estimation_exact import model


def _rmse(hm, case, P):
    est = Estimator(hm, P.replace(payloads=case_payloads(case), unknown_wrench_links=()), mode="sot")
    tau = np.array([est.estimate(f, want_var=False).tau for f in case_frames(case)])
    return float(np.sqrt(np.mean((tau - case["tau_true"]) ** 2)))


def test_noise_rmse_and_foot_covariance_weighting():
    hm = model("03")
    case = generate_case(hm, 30, noise=True, seed=1, left_hand_support=False)
    assert np.abs(case["contact_wrenches"] - case["contact_wrenches_true"]).max() > 0.1  # noisy
    P = EstimatorParams()
    ft = np.asarray(P.foot_ft_cov)
    nominal = _rmse(hm, case, P)
    assert nominal <= 0.1, nominal
    too_small = _rmse(hm, case, P.replace(foot_ft_cov=tuple(ft / 100)))
    too_large = _rmse(hm, case, P.replace(foot_ft_cov=tuple(ft * 100)))
    assert too_small > nominal * 1.05, (nominal, too_small)
    assert too_large > nominal * 1.05, (nominal, too_large)


def test_unmeasured_hand_with_noisy_shoes_stays_bounded():
    """With the left-hand support unmeasured, Task 1 attributes the shoes' noise to the hand
    (the only free wrench): the error grows but stays bounded (documented, not a defect)."""
    hm = model("03")
    case = generate_case(hm, 10, noise=True, seed=2)
    est = Estimator(hm, EstimatorParams(payloads=case_payloads(case)), mode="sot")
    res = [est.estimate(f, want_var=False) for f in case_frames(case)]
    k = list(case["hand_wrench_links"]).index("LeftHand")
    err = [np.linalg.norm(r.task1_wrenches["LeftHand"][:3] - case["hand_wrenches_true"][f, k, :3])
           for f, r in enumerate(res)]
    assert np.median(err) < 1.5  # N, against ~19 N of support force
    tau = np.array([r.tau for r in res])
    assert np.sqrt(np.mean((tau - case["tau_true"]) ** 2)) < 0.5
