"""exo_runtime.ring_buffer: the last N values, in order, against a deque doing the same."""
from collections import deque

import numpy as np
import pytest

from exo_runtime.ring_buffer import RingBuffer


@pytest.mark.parametrize("width", [None, 3])
def test_ring_buffer_keeps_the_last_values_in_order_like_a_deque(width):
    rng = np.random.default_rng(5)
    ring, ref = RingBuffer(7, width), deque(maxlen=7)
    assert len(ring) == 0 and not ring and ring.values().shape == ((0,) if width is None else (0, 3))
    for n in range(1, 30):
        v = rng.normal() if width is None else rng.normal(size=3)
        ring.append(v)
        ref.append(v)
        assert len(ring) == len(ref) and bool(ring)
        np.testing.assert_array_equal(ring.values(), np.array(ref))
        np.testing.assert_array_equal(np.asarray(ring), np.array(ref))
        # the storage view holds the same values (another order once it wrapped)
        np.testing.assert_array_equal(np.sort(ring.view(), axis=0), np.sort(np.array(ref), axis=0))
    ring.clear()
    assert len(ring) == 0


def test_ring_buffer_rejects_a_zero_capacity():
    with pytest.raises(ValueError, match="capacity"):
        RingBuffer(0)
