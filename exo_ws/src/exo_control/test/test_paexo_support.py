"""PAEXO force table (CSV) and default support model (seed 003 §II-E, §IV)."""
import numpy as np
import pytest

from exo_control.errors import ControlModelError, ForceTableError
from exo_control.paexo.support_model import DefaultSupportModel
from exo_control.paexo.support_table import load_force_table, parse_force_table

TABLE = """# subject 01, right arm
beta_deg,F_RSRF_N,F_RHF_N
0,0,0
45,30,28
90,50,46
135,20,18
"""


def test_interpolation_at_rows_and_between():
    t = parse_force_table(TABLE, "right")
    at = t.lookup(np.deg2rad(90))
    assert (at.arm_force, at.hip_force, at.clamped) == (50.0, 46.0, False)
    mid = t.lookup(np.deg2rad(60))  # 1/3 of the way from 45 to 90
    assert mid.arm_force == pytest.approx(30 + (50 - 30) / 3, abs=1e-12)
    assert mid.hip_force == pytest.approx(28 + (46 - 28) / 3, abs=1e-12)
    assert not mid.clamped


def test_clamp_and_flag_outside():
    t = parse_force_table(TABLE, "right")
    hi = t.lookup(np.deg2rad(170))
    assert (hi.arm_force, hi.hip_force, hi.clamped) == (20.0, 18.0, True)
    lo = parse_force_table(TABLE.replace("\n0,0,0", "\n10,5,4"), "right").lookup(0.0)
    assert (lo.arm_force, lo.clamped) == (5.0, True)


def test_left_header_and_file(tmp_path):
    p = tmp_path / "left.csv"
    p.write_text(TABLE.replace("F_RSRF_N", "F_RSLF_N"))
    assert load_force_table(p, "left").lookup(np.deg2rad(45)).arm_force == 30.0
    with pytest.raises(ForceTableError, match="line 2: header"):
        load_force_table(p, "right")
    with pytest.raises(ForceTableError, match="cannot read"):
        load_force_table(tmp_path / "nope.csv", "left")


@pytest.mark.parametrize("bad_line, line, what", [
    ("45,30", 4, "3 comma-separated"),
    ("45,abc,28", 4, "not a number"),
    ("45,nan,28", 4, "not finite"),
    ("45,-3,28", 4, ">= 0"),
    ("0,30,28", 4, "increase strictly"),
])
def test_malformed_table_names_the_line(bad_line, line, what):
    text = TABLE.replace("45,30,28", bad_line)
    with pytest.raises(ForceTableError, match=f"subj.csv: line {line}: .*{what}") as err:
        parse_force_table(text, "right", "subj.csv")
    assert err.value.line == line


def test_too_short_or_empty():
    with pytest.raises(ForceTableError, match="at least 2"):
        parse_force_table("beta_deg,F_RSRF_N,F_RHF_N\n0,0,0\n", "right")
    with pytest.raises(ForceTableError, match="no header"):
        parse_force_table("# nothing\n", "right")


def test_default_model_shape():
    m = DefaultSupportModel(lever=0.18)
    betas = np.linspace(0, np.pi, 1801)
    f = np.array([m.lookup(b).arm_force for b in betas])
    assert f[0] == 0.0
    assert np.rad2deg(betas[np.argmax(f)]) == pytest.approx(90.0, abs=0.1)
    assert np.all(np.diff(f[: 900]) > 0) and np.all(np.diff(f[901:]) < 0)
    # peak = m_arm g d_arm / r_b = 0.050*72.7 * 9.81 * 0.27 / 0.18 (module docstring)
    assert f.max() == pytest.approx(0.050 * 72.7 * 9.81 * 0.27 / 0.18, rel=1e-9)
    assert m.torque(np.pi / 2) == pytest.approx(9.628, abs=1e-3)
    assert m.lookup(1.0).hip_force == m.lookup(1.0).arm_force and not m.lookup(1.0).clamped


def test_default_model_rejects_bad_parameters():
    with pytest.raises(ControlModelError, match="lever"):
        DefaultSupportModel(lever=0.0)
