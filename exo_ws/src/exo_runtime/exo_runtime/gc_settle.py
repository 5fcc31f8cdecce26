"""Keep Python's cyclic garbage collector out of the sensor-to-torque path.

A node builds its model, kernels and caches at start-up: hundreds of thousands of long-lived
objects that every full (generation 2) collection then walks again. Measured in the one-process
deployment of `benchmarks/bench_latency.py` (60 Hz, this 2-core machine): one generation-2
collection every ~25 s, each 118 ms, which alone made the end-to-end p99 147 ms against a median
of 4.8 ms. `settle()` runs once when a node is built, before it spins: a full collection, then
`gc.freeze()` moves every surviving object to the permanent generation, so that later
collections only walk what the running node allocates (the messages, the frames). Collection
itself stays on: cycles created while running are still freed.
"""
from __future__ import annotations

import gc


def settle() -> int:
    """Collect, then freeze what survives (called once, after start-up). Returns the number of
    objects frozen."""
    gc.collect()
    gc.freeze()
    return gc.get_freeze_count()
