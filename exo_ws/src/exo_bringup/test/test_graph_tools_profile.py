"""Launch profile validation (graph_tools.profile): good profiles load, bad ones name the field/file."""
from pathlib import Path

import pytest
import yaml

from exo_bringup.graph_tools.errors import ParamsFileError, ProfileError
from exo_bringup.graph_tools.profile import InlineParams, ParamsFile, load_profile, parse_profile

PROFILES = Path(__file__).resolve().parents[1] / "profiles"  # the package's sources


def write(tmp_path, profile, params=None):
    if params is not None:
        (tmp_path / "params").mkdir(exist_ok=True)
        (tmp_path / "params" / "p.yaml").write_text(yaml.safe_dump(params))
    path = tmp_path / "profile.yaml"
    path.write_text(yaml.safe_dump(profile))
    return path


def node(**kw):
    return {"package": "exo_bringup", "executable": "fake_imu_publisher", "name": "fake_imu", **kw}


def test_demo_profile_loads_with_its_params_file():
    profile = load_profile(PROFILES / "demo_dataflow.yaml")
    names = [n.name for n in profile.nodes]
    assert names == ["fake_imu", "rate_listener"]
    pub = profile.nodes[0]
    assert pub.parameters == (ParamsFile(PROFILES / "params" / "demo_dataflow.yaml"),)
    assert pub.remappings == (("imu/frame", "/demo/imu/frame"),)
    assert pub.required and not pub.respawn


def test_installed_profiles_found_by_name():
    from exo_bringup.graph_tools.errors import ProfileError
    from exo_bringup.graph_tools.profile import find_profile, profiles_dir

    assert find_profile("overhead_ne") == profiles_dir() / "overhead_ne.yaml"
    assert find_profile("overhead_we.yaml").resolve() == (PROFILES / "overhead_we.yaml").resolve()
    with pytest.raises(ProfileError, match="overhead_ne"):  # names the installed ones
        find_profile("no_such_profile")
    for name in ("overhead_ne", "overhead_we", "demo_dataflow", "wexos_session"):
        assert load_profile(find_profile(name)).nodes


def test_full_node_entry(tmp_path):
    path = write(tmp_path, {"env": {"A": 1}, "nodes": [node(
        namespace="demo", parameters=["params/p.yaml", {"rate_hz": 20.0, "nested": {"k": [1, 2]}}],
        remappings={"a": "/b"}, env={"B": True}, arguments=["--x", 3], required=False,
        respawn=True, respawn_delay=0.5)]},
        params={"/demo/fake_imu": {"ros__parameters": {"rate_hz": 10.0}}})
    profile = load_profile(path)
    n = profile.nodes[0]
    assert profile.env == {"A": "1"}
    assert n.namespace == "/demo" and n.fully_qualified_name == "/demo/fake_imu"
    assert n.parameters == (ParamsFile(tmp_path / "params" / "p.yaml"),
                            InlineParams({"rate_hz": 20.0, "nested": {"k": [1, 2]}}))
    assert n.remappings == (("a", "/b"),)
    assert n.env == {"B": "true"} and n.arguments == ("--x", "3")
    assert (n.required, n.respawn, n.respawn_delay) == (False, True, 0.5)


def test_missing_params_file_names_file_and_field(tmp_path):
    path = write(tmp_path, {"nodes": [node(), node(name="b", parameters=["params/absent.yaml"])]})
    with pytest.raises(ParamsFileError, match=r"nodes\[1\]\.parameters\[0\]: params file '.*absent\.yaml' does not exist"):
        load_profile(path)


def test_params_file_without_section_for_the_node(tmp_path):
    path = write(tmp_path, {"nodes": [node(parameters=["params/p.yaml"])]},
                 params={"other_node": {"ros__parameters": {"x": 1}}})
    with pytest.raises(ParamsFileError, match=r"no section for node '/fake_imu' \(sections: other_node"):
        load_profile(path)


def test_params_file_wildcard_section_is_accepted(tmp_path):
    path = write(tmp_path, {"nodes": [node(parameters=["params/p.yaml"])]},
                 params={"/**": {"ros__parameters": {"x": 1}}})
    assert load_profile(path).nodes[0].parameters[0].path.name == "p.yaml"


def test_params_file_not_ros_params(tmp_path):
    path = write(tmp_path, {"nodes": [node(parameters=["params/p.yaml"])]}, params={"fake_imu": {"rate_hz": 1}})
    with pytest.raises(ParamsFileError, match="section 'fake_imu' has no 'ros__parameters'"):
        load_profile(path)


@pytest.mark.parametrize("entry, message", [
    (node(paramters=[]), r"nodes\[0\]\.paramters: unknown key"),
    ({"package": "p", "name": "n"}, r"nodes\[0\]: missing required key 'executable'"),
    (node(name="bad-name"), r"nodes\[0\]\.name: 'bad-name' is not a valid ROS node name"),
    (node(executable="bin/x"), r"nodes\[0\]\.executable: 'bin/x' must be a bare name"),
    (node(required="yes"), r"nodes\[0\]\.required: expected true or false"),
    (node(respawn=True), r"'respawn: true' needs 'required: false'"),
    (node(respawn_delay=-1), r"nodes\[0\]\.respawn_delay: expected a number >= 0"),
    (node(remappings=[{"from": "a"}]), r"nodes\[0\]\.remappings\[0\]: a remapping is"),
    (node(remappings={"a": "b c"}), r"nodes\[0\]\.remappings\[0\]\.to: 'b c' is not a valid ROS name"),
    (node(parameters=[{"k": []}]), r"nodes\[0\]\.parameters\[0\]\.k: an empty list has no ROS parameter type"),
    (node(parameters=[{"k": [1, "a"]}]), r"nodes\[0\]\.parameters\[0\]\.k: a ROS array parameter needs one element type"),
    (node(parameters=[{"k": None}]), r"nodes\[0\]\.parameters\[0\]\.k: no value"),
    (node(parameters=[3]), r"nodes\[0\]\.parameters\[0\]: a parameters entry is"),
    (node(env={"A": [1]}), r"nodes\[0\]\.env\.A: the value must be a string"),
])
def test_bad_node_entries_name_the_field(tmp_path, entry, message):
    with pytest.raises(ProfileError, match=message):
        parse_profile({"nodes": [entry]}, source=tmp_path / "x.yaml")


def test_profile_level_errors(tmp_path):
    with pytest.raises(ProfileError, match="'nodes' must be a non-empty list"):
        parse_profile({"nodes": []}, source=tmp_path / "x.yaml")
    with pytest.raises(ProfileError, match=r"nodes\[1\]\.name: node '/fake_imu' is also nodes\[0\]"):
        parse_profile({"nodes": [node(), node()]}, source=tmp_path / "x.yaml")
    with pytest.raises(ProfileError, match="launch: unknown key"):
        parse_profile({"launch": [], "nodes": [node()]}, source=tmp_path / "x.yaml")
    with pytest.raises(ProfileError, match="profile '.*nope.yaml' does not exist"):
        load_profile(tmp_path / "nope.yaml")
    (tmp_path / "bad.yaml").write_text("nodes: [\n")
    with pytest.raises(ProfileError, match="bad.yaml: not valid YAML"):
        load_profile(tmp_path / "bad.yaml")


def test_cpu_affinity(tmp_path):
    import os

    cpu = max(os.sched_getaffinity(0))
    two = [node(), node(name="other")]
    p = parse_profile({"nodes": two, "one_process": ["fake_imu"], "cpu_affinity": {"one_process": [cpu],
                                                                                     "others": [0, 0]}},
                      source=tmp_path / "x.yaml")
    assert p.cpus_of("one_process") == (cpu,) and p.cpus_of("other") == (0,)
    p = parse_profile({"nodes": two, "cpu_affinity": {"other": [cpu]}}, source=tmp_path / "x.yaml")
    assert p.cpus_of("other") == (cpu,) and p.cpus_of("fake_imu") is None
    bad = [({"nope": [0]}, r"cpu_affinity\.nope: not a process of the profile \(fake_imu, other, others\)"),
           ({"one_process": [0]}, r"cpu_affinity\.one_process: not a process"),  # nothing is composed
           ({"other": []}, r"cpu_affinity\.other: a non-empty list of CPU numbers"),
           ({"other": [True]}, r"cpu_affinity\.other: a non-empty list of CPU numbers"),
           ({"other": [cpu + 1000]}, rf"cpu_affinity\.other: CPU {cpu + 1000} not available here \(this machine: "),
           ([0], r"cpu_affinity: a mapping")]
    for aff, message in bad:
        with pytest.raises(ProfileError, match=message):
            parse_profile({"nodes": two, "cpu_affinity": aff}, source=tmp_path / "x.yaml")


def test_the_lab_profile_runs_the_chain_in_one_process_and_estimates_a_240_hz_suit_at_60_hz():
    """profiles/lab_suit.yaml: the four nodes of the chain composed, on a CPU of their own, and the
    parameters it gives human_state and torque_estimator (its files merged in order, later wins)
    are accepted by their schemas: no misspelt name, states at 240 / 4 = 60 Hz."""
    from exo_estimation.estimation.estimator_core import TorqueEstimatorParams
    from exo_estimation.estimation.params import EstimatorParams
    from exo_estimation.kinematics.state_assembler import HumanStateParams
    from exo_runtime.parameters import from_mapping, read_ros_yaml

    p = load_profile(PROFILES / "lab_suit.yaml")
    assert p.one_process == ("xsens_ingest", "insole_ingest", "human_state", "torque_estimator")
    assert p.cpus_of("one_process") == (1,) and p.cpus_of("bag_recorder") == (0,)

    def merged(name):
        out = {}
        for f in next(n for n in p.nodes if n.name == name).parameters:
            out.update(read_ros_yaml(f.path, name))
        return out
    hs = from_mapping(HumanStateParams, merged("human_state"))
    assert hs.rate_hz / hs.decimation == 60.0 and hs.executor == "events"
    values = merged("torque_estimator")
    est = from_mapping(TorqueEstimatorParams, {k: v for k, v in values.items() if k in TorqueEstimatorParams.__dataclass_fields__})
    from_mapping(EstimatorParams, {k: v for k, v in values.items() if k not in TorqueEstimatorParams.__dataclass_fields__})
    assert est.session == "NE"
