"""Domain errors of exo_bag: bags (storage, metadata, definitions) and the study analysis.

Every error says which file / topic / field is wrong.
"""
from __future__ import annotations


class ExoBagError(Exception):
    """Base of the package's errors."""


class BagError(ExoBagError):
    """A problem with a rosbag2 bag (directory or storage file)."""

    def __init__(self, message: str, path: object = None):
        super().__init__(message)
        self.path = path


class BagExistsError(BagError):
    """The target bag path exists already: the writer never overwrites."""


class BagNotFoundError(BagError):
    """No bag (metadata.yaml or storage file) at the given path."""


class BagWriteError(BagError):
    """Writing failed (closed writer, unregistered topic, non-monotonic split state...)."""


class BagCorruptError(BagError):
    """A storage file is corrupt or truncated (bad magic, bad record length, bad chunk CRC).

    ``messages_read`` is how many messages could still be read before the damage.
    """

    def __init__(self, message: str, path: object = None, messages_read: int = 0):
        super().__init__(message, path)
        self.messages_read = messages_read


class BagTruncatedError(BagCorruptError):
    """The storage file has no summary/footer (writer killed): use ``recover_bag``."""


class UnknownTopicError(BagError):
    """A requested topic is not in the bag."""


class UndecodableError(BagError):
    """A stored message cannot be decoded: ``topic``, ``msgtype`` and ``reason`` say which and why."""

    def __init__(self, message: str, path: object = None, *, topic: str = "", msgtype: str = "",
                 reason: str = ""):
        super().__init__(message, path)
        self.topic, self.msgtype, self.reason = topic, msgtype, reason or message


class MissingDefinitionError(UndecodableError):
    """A message type has no definition in the bag nor in the typestore: cannot decode it."""


class DefinitionError(BagError):
    """A user-supplied typestore name or ``.msg`` folder is unusable (unknown, does not parse, conflicts)."""


class AnalysisError(ExoBagError):
    """Bad input to the effort analysis (inconsistent joint lists, missing blocks...)."""
