"""Offline human states of a whole recording (MVNX file, bag): zero-phase accelerations.

Same IK and joint rates as the live `HumanStateTracker` (state_tracker.py), then the
accelerations of [base twist; s_dot] by `filters.zero_phase_derivative` (Butterworth low-pass
`cutoff_hz` run forward and backward, then central differences): no delay, `filter_delay = 0`.
"""
from __future__ import annotations

from typing import Iterable, Mapping, Sequence

import numpy as np

from exo_estimation.errors import MeasurementError
from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
from exo_estimation.kinematics.filters import zero_phase_derivative
from exo_estimation.kinematics.state_tracker import HumanStateData, HumanStateTracker


def offline_states(model, times: Sequence[float], frames: Iterable, cutoff_hz: float = 10.0,
                   segment_R_link: Mapping[str, np.ndarray] | None = None) -> list[HumanStateData]:
    """HumanStateData per MvnFrame (segments in MVN ID order 1..23) at `times` (s), zero-phase accelerations."""
    times = np.asarray(times, dtype=float)
    if len(times) < 2:
        raise MeasurementError("times", "need at least 2 frames")
    rate = 1.0 / float(np.median(np.diff(times)))
    tr = HumanStateTracker(model, SEGMENT_NAMES, rate, 2, segment_R_link)
    states = []
    for t, f in zip(times, frames):
        om = dict(zip(SEGMENT_NAMES, f.angular_velocity)) if f.angular_velocity is not None else None
        vb = f.velocity[0] if f.velocity is not None else None
        states.append(tr.update(float(t), f.position, f.orientation_xyzw, vb, om))
    if len(states) != len(times):
        raise MeasurementError("frames", f"{len(states)} frames for {len(times)} times")
    nu = np.array([s.nu for s in states])
    acc = zero_phase_derivative(times, nu, cutoff_hz)
    for s, a in zip(states, acc):
        s.base_acceleration, s.acceleration, s.filter_delay = a[:6], a[6:], 0.0
    return states
