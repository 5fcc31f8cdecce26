"""rosbags typestore for ROS 2 Jazzy with every exo_msgs type registered from its .msg text.

The .msg files are found at runtime in the installed share directory of ``exo_msgs``
(ament index, ``$AMENT_PREFIX_PATH/.../share/exo_msgs/msg``), falling back to the source
tree ``exo_ws/src/exo_msgs/msg``. No ROS import: plain file lookup.
"""
from __future__ import annotations

import functools
import os
from pathlib import Path

from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

from .errors import MissingDefinitionError

EXO_PACKAGE = "exo_msgs"
_SOURCE_MSG_DIR = Path(__file__).resolve().parents[4] / "exo_msgs" / "msg"


def exo_msg_dir() -> Path:
    """Directory holding the ``exo_msgs`` ``.msg`` files (installed share dir first)."""
    for prefix in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep):
        if not prefix:
            continue
        marker = Path(prefix) / "share" / "ament_index" / "resource_index" / "packages" / EXO_PACKAGE
        candidate = Path(prefix) / "share" / EXO_PACKAGE / "msg"
        if marker.exists() and candidate.is_dir():
            return candidate
    if _SOURCE_MSG_DIR.is_dir():
        return _SOURCE_MSG_DIR
    raise MissingDefinitionError(
        f"exo_msgs .msg files not found: neither in AMENT_PREFIX_PATH share dirs nor in {_SOURCE_MSG_DIR}",
        _SOURCE_MSG_DIR,
    )


def exo_msg_texts(msg_dir: Path | None = None) -> dict[str, str]:
    """``{'exo_msgs/msg/Name': msg text}`` for every .msg file of exo_msgs."""
    msg_dir = exo_msg_dir() if msg_dir is None else Path(msg_dir)
    texts = {f"{EXO_PACKAGE}/msg/{p.stem}": p.read_text("utf8") for p in sorted(msg_dir.glob("*.msg"))}
    if not texts:
        raise MissingDefinitionError(f"no .msg files in {msg_dir}", msg_dir)
    return texts


@functools.lru_cache(maxsize=1)
def exo_typestore() -> Typestore:
    """Jazzy typestore + all exo_msgs types (cached; do not mutate, use ``fresh_typestore``)."""
    return fresh_typestore()


def fresh_typestore() -> Typestore:
    """A new Jazzy typestore with exo_msgs registered (safe to register more types into)."""
    store = get_typestore(Stores.ROS2_JAZZY)
    types: dict = {}
    for name, text in exo_msg_texts().items():
        types.update(get_types_from_msg(text, name))
    store.register(types)
    return store


def exo_msgtypes() -> list[str]:
    """Names of every exo_msgs message type, e.g. ``exo_msgs/msg/ImuFrame``."""
    return sorted(exo_msg_texts())


def message_definition(store: Typestore, msgtype: str) -> tuple[str, str]:
    """(concatenated ros2msg definition as rosbag2 stores it, RIHS01 hash) of ``msgtype``."""
    if msgtype not in store.fielddefs:
        raise MissingDefinitionError(f"type {msgtype!r} has no definition in the typestore")
    text, _ = store.generate_msgdef(msgtype, ros_version=2)
    return text, store.hash_rihs01(msgtype)


@functools.lru_cache(maxsize=1)
def bag_kit():
    """The message kit of the bag tools (`exo_estimation.convert`): rosbags classes of
    `exo_typestore()`, serialized with :func:`serialize` (deterministic bytes: exact length,
    zeroed padding)."""
    from exo_estimation.convert import rosbags_kit

    return rosbags_kit(exo_typestore())


def serialize(msg) -> bytes:
    """CDR bytes (little endian, as rosbag2 stores them) of a rosbags message of `bag_kit()`."""
    return bytes(exo_typestore().serialize_cdr(msg, msg.__msgtype__))
