"""reserve_domain_id: an id whose lock no one else holds, kept locked while the process lives."""
import fcntl
import os
import tempfile

import pytest

from exo_runtime.domain import reserve_domain_id


def test_two_reservations_differ_and_stay_locked():
    a = reserve_domain_id(60, 100)
    b = reserve_domain_id(60, 100)
    assert a != b and 60 <= a <= 100 and 60 <= b <= 100
    with open(os.path.join(tempfile.gettempdir(), f"exo-ros-domain-{a}.lock"), "w") as fh:
        with pytest.raises(OSError):
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)


def test_all_taken_is_an_error_naming_the_range():
    a = reserve_domain_id(90, 100)
    with pytest.raises(RuntimeError, match=f"between {a} and {a}"):
        reserve_domain_id(a, a)
