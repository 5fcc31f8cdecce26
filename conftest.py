"""Session-wide test set-up: a ROS domain id of the session's own, and the optional data.

Integration tests start real nodes as subprocesses; they inherit ROS_DOMAIN_ID from the
environment set here, so parallel test sessions (two clones, CI next to a developer) never
cross-talk. The id is reserved with an exclusive lock file held for the whole session.

Optional third-party data (`exo_estimation.optional_data`, variable `EXO_DATA_DIR`): a test that
needs IIT's human URDFs is marked `@pytest.mark.iit_models`, one that needs the real files of
other software `@pytest.mark.realdata`; both are skipped, with a one-line reason, when the data
is absent. Nothing else of the suite needs them.
"""
import os

import pytest

from exo_estimation import optional_data
from exo_runtime.domain import reserve_domain_id


def pytest_configure(config):
    if "EXO_TEST_DOMAIN_ID" not in os.environ:
        os.environ["EXO_TEST_DOMAIN_ID"] = str(reserve_domain_id())
    os.environ["ROS_DOMAIN_ID"] = os.environ["EXO_TEST_DOMAIN_ID"]
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    os.environ["PYTHONUNBUFFERED"] = "1"
    config.addinivalue_line("markers", "iit_models: needs IIT's human-gazebo URDFs (optional data)")
    config.addinivalue_line("markers", "realdata: needs the real files of other software (optional data)")


def pytest_collection_modifyitems(config, items):
    absent = {
        "iit_models": None if optional_data.human_models_dir() else
        optional_data.absent_reason("IIT human-gazebo URDFs (reference/human-gazebo)"),
        "realdata": None if optional_data.realdata_dir() else
        optional_data.absent_reason("real files of other software (realdata/)"),
    }
    for item in items:
        for marker, reason in absent.items():
            if reason and item.get_closest_marker(marker) is not None:
                item.add_marker(pytest.mark.skip(reason=reason))
