"""Session-wide test isolation: every test session gets a ROS domain id of its own.

Integration tests start real nodes as subprocesses; they inherit ROS_DOMAIN_ID from the
environment set here, so parallel test sessions (two clones, CI next to a developer) never
cross-talk. The id is reserved with an exclusive lock file held for the whole session.
"""
import fcntl
import os
import tempfile

_LOCK = None


def _reserve_domain_id() -> int:
    global _LOCK
    for domain in range(11, 101):  # 0 is the default domain; ids up to 101 are valid on Linux
        path = os.path.join(tempfile.gettempdir(), f"exo-ros-domain-{domain}.lock")
        fh = open(path, "w")
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            fh.close()
            continue
        _LOCK = fh
        return domain
    raise RuntimeError("no free ROS domain id between 11 and 100")


def pytest_configure(config):
    if "EXO_TEST_DOMAIN_ID" not in os.environ:
        os.environ["EXO_TEST_DOMAIN_ID"] = str(_reserve_domain_id())
    os.environ["ROS_DOMAIN_ID"] = os.environ["EXO_TEST_DOMAIN_ID"]
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    os.environ["PYTHONUNBUFFERED"] = "1"
