"""The virtual study's building blocks: subjects drawn from seed 003's anthropometrics, the
condition syntax, the protocol's checks, the task keys of the cache."""
import numpy as np
import pytest

from exo_sim_bridge.study.session import Condition, Protocol, SessionTask
from exo_sim_bridge.study.subjects import sample_subjects


def test_subjects_follow_seed_003_anthropometrics():
    s = sample_subjects(400, seed=3)
    h, m = np.array([x.height for x in s]), np.array([x.mass for x in s])
    assert abs(h.mean() - 1.793) < 0.01 and abs(h.std() - 0.059) < 0.008    # seed 003 §III: 179.3 +- 5.9 cm
    assert abs(m.mean() - 72.7) < 0.8 and abs(m.std() - 5.4) < 0.7           # 72.7 +- 5.4 kg
    assert sample_subjects(3, seed=3) == s[:3]                               # a larger study extends a smaller one
    assert sample_subjects(3, seed=4) != s[:3]
    assert len({x.seed for x in s}) == len(s)
    with pytest.raises(ValueError, match="subjects"):
        sample_subjects(0)


def test_condition_syntax():
    assert Condition.parse("NE") == Condition("NE")
    c = Condition.parse("PAEXO")
    assert c.label == "paexo" and dict(c.sim) == dict(c.est) == {"device_mass": 1.8}   # seed 003 §II-E
    c = Condition.parse("paexo:est.belt_couple=false,support_level=2")
    assert dict(c.est) == {"device_mass": 1.8, "belt_couple": False, "support_level": 2}
    assert dict(c.sim) == {"device_mass": 1.8, "support_level": 2}
    assert c.worn == Condition.parse("paexo:support_level=2").worn            # one simulation for both
    assert Condition.parse("sees").sim == ()
    with pytest.raises(Exception, match="exo_model"):
        Condition.parse("hal")
    with pytest.raises(ValueError, match="key=value"):
        Condition.parse("pam:pressure_kpa")


def test_protocol_checks_and_task_keys():
    for kw, name in (({"trials": 25}, "trials"), ({"blocks": 0}, "blocks"), ({"rate": 0.0}, "rate"),
                     ({"break_time": -1.0}, "break_time")):
        with pytest.raises(ValueError, match=name):
            Protocol(**kw)
    s = sample_subjects(2)
    a = SessionTask(s[0], "<robot/>", (Condition.parse("paexo"),), Protocol(blocks=1))
    assert a.key == SessionTask(s[0], "<robot/>", (Condition.parse("paexo"),), Protocol(blocks=1)).key
    assert a.key.startswith("S01_paexo_")
    assert a.key != SessionTask(s[0], "<robot/>", (Condition.parse("paexo"),), Protocol(blocks=2)).key
    assert a.key != SessionTask(s[1], "<robot/>", (Condition.parse("paexo"),), Protocol(blocks=1)).key
