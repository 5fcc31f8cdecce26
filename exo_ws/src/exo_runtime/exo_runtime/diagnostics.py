"""The /diagnostics message of a graph node: one `DiagnosticStatus` in a stamped `DiagnosticArray`.

Every node of the graph reports its counters the same way (name = the node, hardware_id = what it
reads or models, a level, a one-line message, and key/value pairs whose values are text, as
`diagnostic_msgs/KeyValue` requires). `diagnostic_array` builds that message; the node publishes
it on its own publisher.
"""
from __future__ import annotations

from typing import Iterable, Mapping

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

OK, WARN, ERROR = DiagnosticStatus.OK, DiagnosticStatus.WARN, DiagnosticStatus.ERROR


def diagnostic_array(stamp, name: str, hardware_id: str, level, message: str,
                     values: Mapping | Iterable[tuple] = ()) -> DiagnosticArray:
    """A DiagnosticArray stamped `stamp` (builtin_interfaces/Time) with one status.

    `level`: `OK`, `WARN` or `ERROR` (DiagnosticStatus' byte constants); `values`: a mapping or
    (key, value) pairs, in the order given, each value written as ``str(value)`` (format numbers
    before passing them when the default text is not the one wanted)."""
    if level not in (OK, WARN, ERROR, DiagnosticStatus.STALE):
        raise ValueError(f"diagnostics of {name}: level {level!r} is not a DiagnosticStatus level")
    pairs = values.items() if isinstance(values, Mapping) else values
    status = DiagnosticStatus(level=level, name=name, message=message, hardware_id=hardware_id,
                              values=[KeyValue(key=str(k), value=str(v)) for k, v in pairs])
    arr = DiagnosticArray(status=[status])
    arr.header.stamp = stamp
    return arr
