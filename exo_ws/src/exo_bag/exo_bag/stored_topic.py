"""A topic as one storage file declares it (SQLite3 ``topics`` row or MCAP channel + schema)."""
from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class StoredTopic:
    """One topic of one storage file.

    ``msgtype``: ``pkg/msg/Name`` spelling ('' for an MCAP channel without schema);
    ``stored_type``: the type name as the file spells it; ``encoding``: the message serialization
    (``cdr``; an MCAP channel's ``message_encoding``); ``definition``/``definition_encoding``: the
    message definition stored with it ('' if none; ``ros2msg``, ``ros2idl``, ...);
    ``count``: messages of this topic in the file (None: not known without a scan);
    ``problem``: why its messages cannot be decoded whatever the definitions ('' if they may be).
    """

    id: int
    topic: str
    msgtype: str
    stored_type: str
    encoding: str = "cdr"
    qos: list = field(default_factory=list)
    type_hash: str = ""
    definition: str = ""
    definition_encoding: str = ""
    count: int | None = None
    problem: str = ""
    extra: dict = field(default_factory=dict)  # storage specifics: MCAP schema name/encoding, channel metadata
