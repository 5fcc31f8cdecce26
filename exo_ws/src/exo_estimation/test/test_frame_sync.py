"""The synchronization rule shared by torque_estimator and exo reestimate (estimation/frame_sync.py)."""
from exo_estimation.estimation.frame_sync import WAIT, StampBuffer, group_choice

TOL = 0.005


def _buf(*stamps):
    b = StampBuffer()
    for t in stamps:
        b.push(t, f"m{t}")
    return b


def test_out_of_order_messages_are_kept_in_stamp_order():
    b = _buf(1.0, 1.2, 1.1, 1.1)
    assert b.t == [1.0, 1.1, 1.1, 1.2] and b.items == ["m1.0", "m1.1", "m1.1", "m1.2"]
    assert b.latest() == 1.2 and b.received == 4
    b.drop_before(1.1)
    assert b.t == [1.1, 1.1, 1.2]


def test_nearest_within_tolerance_earliest_on_a_tie():
    b = _buf(0.996, 1.004, 1.0061)
    assert b.nearest_index(1.0, TOL) == 0      # |0.004| tie: the earliest
    assert b.nearest_index(1.0061, TOL) == 2
    assert b.nearest_index(1.02, TOL) is None


def test_greedy_takes_the_first_within_tolerance_complete_waits_for_the_nearest():
    b = _buf(0.997)
    assert group_choice(b, 1.0, TOL, complete=False, give_up=False) == 0
    assert group_choice(b, 1.0, TOL, complete=True, give_up=False) is WAIT   # a nearer one may come
    b.push(1.0005, "nearer")
    assert group_choice(b, 1.0, TOL, complete=True, give_up=False) is WAIT   # nothing past t + tol yet
    b.push(1.02, "past")
    assert b.items[group_choice(b, 1.0, TOL, complete=True, give_up=False)] == "nearer"
    exact = _buf(1.0)
    assert group_choice(exact, 1.0, TOL, complete=True, give_up=False) == 0  # an exact stamp decides


def test_missing_only_when_passed_or_given_up_never_a_stale_message():
    b = _buf(0.9)
    for complete in (False, True):
        assert group_choice(b, 1.0, TOL, complete=complete, give_up=False) is WAIT
        assert group_choice(b, 1.0, TOL, complete=complete, give_up=True) is None
    b.push(1.1, "newer")
    assert group_choice(b, 1.0, TOL, complete=False, give_up=False) is None
    assert group_choice(StampBuffer(), 1.0, TOL, complete=True, give_up=False) is WAIT
