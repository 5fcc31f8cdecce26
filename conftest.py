"""Session-wide test isolation: every test session gets a ROS domain id of its own.

Integration tests start real nodes as subprocesses; they inherit ROS_DOMAIN_ID from the
environment set here, so parallel test sessions (two clones, CI next to a developer) never
cross-talk. The id is reserved with an exclusive lock file held for the whole session.
"""
import os

from exo_sim_bridge.graph_tools.domain import reserve_domain_id


def pytest_configure(config):
    if "EXO_TEST_DOMAIN_ID" not in os.environ:
        os.environ["EXO_TEST_DOMAIN_ID"] = str(reserve_domain_id())
    os.environ["ROS_DOMAIN_ID"] = os.environ["EXO_TEST_DOMAIN_ID"]
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    os.environ["PYTHONUNBUFFERED"] = "1"
