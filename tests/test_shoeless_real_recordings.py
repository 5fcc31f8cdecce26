"""Torques without force shoes on the real Xsens recordings of the optional data (every
`realdata/xsens/**.mvnx`): `exo import-mvnx`, then `exo reestimate` with the ground contacts
estimated (the feet from the centroidal equations, the contact state from MVN's footContacts
when the file has them). Checked on every frame: torques finite, the frame flagged as estimated
contacts (bag metadata), and gravity balanced: the vertical ground force of the two feet equals
the subject's weight plus m a_G,z (the centre-of-mass acceleration of the model's own motion,
finite differences of the recorded states). Skipped without the optional data."""
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from exo_estimation import optional_data

pytestmark = pytest.mark.realdata

_root = optional_data.realdata_dir()
REC = sorted((_root / "xsens").glob("**/*.mvnx")) if _root else []


@pytest.mark.parametrize("path", REC or [None], ids=[p.name for p in REC] or ["absent"])
def test_shoeless_torques_on_a_real_recording(path, tmp_path):
    if path is None:
        pytest.skip("no real MVNX file")
    from exo_bag.import_mvnx import main as import_main
    from exo_bag.reader import BagReader
    from exo_bag.reestimate import reestimate
    from exo_estimation import convert
    from exo_estimation.model.human_model import HumanModel

    bag = tmp_path / "imported"
    assert import_main([str(path), "--out", str(bag), "--quiet"]) == 0
    rd = BagReader(bag)
    has_contacts = "/xsens/foot_contacts" in rd.topics
    params = tmp_path / "p.yaml"
    params.write_text(
        f"human_state:\n  ros__parameters:\n    urdf_path: {bag / 'model.urdf'}\n"
        f"    rate_hz: {float(rd.custom_data.get('frame_rate_hz', 60.0))}\n"
        f"torque_estimator:\n  ros__parameters:\n    urdf_path: {bag / 'model.urdf'}\n"
        "    ground_contacts: estimated\n    unknown_wrench_links: []\n    payload_masses: [0.0]\n"
        f"    foot_contacts_topic: '{'xsens/foot_contacts' if has_contacts else ''}'\n")
    out = tmp_path / "shoeless"
    s = reestimate(bag, out, params_file=str(params), state_from_bag=True, session="NE", progress_stream=None)
    assert s["estimates"] > 0 and s["dropped"] == 0, s
    ro = BagReader(out)
    assert ro.custom_data["ground_contacts"] == "estimated"
    hm = HumanModel.from_urdf(bag / "model.urdf")
    states = {(m.decode().header.stamp.sec, m.decode().header.stamp.nanosec): m.decode()
              for m in BagReader(bag).messages(["/human_state"])}
    taus = [m.decode() for m in ro.messages(["/joint_torques"])]
    assert all(np.all(np.isfinite(convert.arr(t.torque))) for t in taus)
    d = hm.create_data()
    weight_err = []
    keys = sorted(states)
    coms = []
    for k in keys:
        st = convert.human_state_from_msg(states[k])
        q = hm.configuration(st["base_position"], st["base_orientation_xyzw"], st["position"], st["joint_names"])
        coms.append(pin.centerOfMass(hm.model, d, q))
    t = np.array([a + b * 1e-9 for a, b in keys])
    com_acc = np.gradient(np.gradient(np.array(coms), t, axis=0), t, axis=0) if len(t) > 2 else np.zeros((len(t), 3))
    for m in ro.messages(["/estimator/wrenches"]):
        w = m.decode()
        key = (w.header.stamp.sec, w.header.stamp.nanosec)
        st = convert.human_state_from_msg(states[key])
        q = hm.configuration(st["base_position"], st["base_orientation_xyzw"], st["position"], st["joint_names"])
        pin.framesForwardKinematics(hm.model, d, q)
        names, W, _ = convert.link_wrench_arrays_from_msg(w)
        fz = sum((d.oMf[hm.link_frame_id(f)].rotation @ W[names.index(f)][:3])[2] for f in ("LeftFoot", "RightFoot"))
        expected = hm.total_mass * (9.81 + com_acc[keys.index(key), 2])
        weight_err.append(abs(fz - expected) / (hm.total_mass * 9.81))
    print(f"{Path(path).name}: {len(taus)} frames, feet vertical force vs m (g + a_G,z): "
          f"median error {100 * np.median(weight_err):.2f} %, max {100 * max(weight_err):.2f} % of the weight; "
          f"contacts from "
          f"{'footContacts' if has_contacts else 'the feet motion'}")
    # the expected force uses finite differences of the recorded CoM (independent of the estimator's
    # accelerations), which are noisy on 60-240 Hz data: the median is held tight, the worst frame loosely
    assert np.median(weight_err) < 0.02 and max(weight_err) < 0.10
