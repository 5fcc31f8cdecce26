"""Decode only what is drawn: the newest sample of a topic kept serialized until it is read.

The view's subscriptions (human_viz, `exo view`) are rclpy ``raw``: a callback stores the bytes,
and the drawing decodes the newest ones at its own rate (<= 30 Hz) instead of rclpy decoding
every 60 Hz message. In the one-process deployment the local bus hands over message objects
instead, which pass through unchanged.
"""
from __future__ import annotations

from rclpy.serialization import deserialize_message


def decoded(data, msg_type):
    """The message of `data`: serialized bytes of `msg_type` decoded, a message object as it is."""
    if isinstance(data, (bytes, bytearray, memoryview)):
        return deserialize_message(bytes(data), msg_type)
    return data


class LatestMessage:
    """The newest sample of one topic, decoded only when it is read (`take`), at most once."""

    def __init__(self, msg_type) -> None:
        self.msg_type = msg_type
        self._data = None

    def put(self, data) -> None:
        self._data = data

    @property
    def pending(self) -> bool:
        """A message not taken yet."""
        return self._data is not None

    def take(self):
        """The newest message not taken yet, decoded (None if nothing new)."""
        data, self._data = self._data, None
        return None if data is None else decoded(data, self.msg_type)
