"""The McKibben six-coefficient law (seed 000 eq. 1.9, seed 002 eq. 5.2) against the seeds'
datasheet and bench numbers."""
import numpy as np
import pytest
from scipy.optimize import brentq

from exo_control.actuators.mckibben import DMSP_10, DMSP_20, MAS_20, law
from exo_control.errors import ExoParameterError


def test_dmsp10_force_at_8_bar_is_the_datasheet_force():
    """Seed 000 eq. 1.9 with Table 2.2 (DMSP-10), p in kPa and k in %: F(800 kPa, 0) = 648.85 N,
    ~649 N, the catalogue's 630 N at 8 bar within 3 % (seed 000 Table 2.1)."""
    assert float(DMSP_10.force(800.0, 0.0)) == pytest.approx(648.852, abs=1e-3)
    assert float(DMSP_10.force(800.0, 0.0)) == pytest.approx(630.0, rel=0.03)
    # any other unit choice is far off the catalogue: bar instead of kPa, a fraction instead of %
    assert abs(float(DMSP_10.force(8.0, 0.0)) - 630.0) > 500
    assert abs(float(DMSP_10.force(800.0, 0.0)) - float(DMSP_10.force(800.0, 25.0 / 100))) < 100


def test_dmsp20_force_at_6_bar_is_the_datasheet_force():
    """Seed 000 Table 2.2 (DMSP-20): F(600 kPa, 0) = 1596 N vs the catalogue's 1500 N (Table 2.1)."""
    assert float(DMSP_20.force(600.0, 0.0)) == pytest.approx(1500.0, rel=0.07)


# seed 000 Table 2.4: load (kg) -> {pressure (bar): (k_up, k_down) %}, DMSP-10-350N bench
TABLE_2_4 = {4: {4: (13.6, 17.2), 5: (17.5, 20.2), 6: (20.1, 22.1), 7: (22.1, 23.4), 8: (24.2, 24.2)},
             10: {4: (9.3, 12.4), 5: (13.6, 15.7), 6: (16.8, 18.1), 7: (19.3, 20.0), 8: (20.9, 20.9)},
             20: {4: (3.2, 5.5), 5: (7.6, 9.5), 6: (11.4, 12.5), 7: (14.4, 14.8), 8: (16.7, 16.7)},
             30: {4: (0.1, 1.5), 5: (2.8, 4.5), 6: (6.1, 7.3), 7: (9.5, 10.0), 8: (12.2, 12.2)},
             40: {4: (-2.0, -1.1), 5: (-0.5, 0.7), 6: (1.8, 3.1), 7: (4.7, 5.7), 8: (7.5, 7.5)}}


def test_datasheet_fit_predicts_the_bench_contractions():
    """Seed 000 §2.6: the bench characteristic (Table 2.4) is "slightly different" from the datasheet
    fit, with a larger maximum contraction. The fit's contraction under each bench load is within
    2.5 points of the bench's up/down mean over the working range (p >= 4 bar, loads 4-40 kg) and
    never above it by more than 1 point (the bench contracts more)."""
    for kg, row in TABLE_2_4.items():
        for bar, (k_up, k_down) in row.items():
            k = brentq(lambda k: float(DMSP_10.force(bar * 100.0, k)) - kg * 9.81, -10.0, 40.0)
            mean = (k_up + k_down) / 2
            assert abs(k - mean) <= 2.5, (kg, bar, k, mean)
            assert k - mean <= 1.0


def test_tension_is_floored_and_contraction_held_in_range():
    f, clamped = DMSP_10.tension(420.0, 10.0)
    assert not clamped and f == pytest.approx(float(DMSP_10.force(420.0, 10.0)))
    f, clamped = DMSP_10.tension(420.0, 30.0)            # beyond the 25 % maximum contraction
    assert clamped and f == 0.0                           # the law is negative there: no push
    f, clamped = DMSP_10.tension(0.0, -5.0)               # beyond the 3 % pre-tension
    assert clamped and f == pytest.approx(max(float(DMSP_10.force(0.0, -3.0)), 0.0))
    with pytest.raises(ExoParameterError):
        DMSP_10.tension(float("nan"), 0.0)


def test_mas20_is_the_sarosi_form_with_the_thesis_code_coefficients():
    """Seed 002 eq. 5.2, Table 5.2 / Appendix D.6 (MAS-20-200N): the same law as seed 000 eq. 1.9."""
    a1, a2, a3, a4, a5, a6 = MAS_20.a
    p, k = 400.0, 12.0
    assert float(MAS_20.force(p, k)) == pytest.approx((a1 * p + a2) * np.exp(a3 * k) + a4 * k * p + a5 * p + a6)
    assert (a1, a3, a4, a5) == (0.11210, -0.35150, -0.08619, 2.62400)   # the digits Table 5.2 kept
    assert law("MAS-20") is MAS_20
    with pytest.raises(ExoParameterError):
        law("DMSP-40")
