"""Named errors of the graph tools: each says which profile field, file or topic is wrong."""
from __future__ import annotations

class GraphToolError(Exception):
    """Base class of the graph tools' errors (the `exo` subcommands print them and exit 1)."""


class ProfileError(GraphToolError):
    """A launch profile is malformed; the message names the file and the field (e.g. nodes[1].name)."""


class ExecutableNotFound(ProfileError):
    """No `<prefix>/lib/<package>/<executable>` exists in the install trees searched."""


class ParamsFileError(ProfileError):
    """A parameters file is missing, is not YAML, or is not a ROS 2 params file for the node."""


class MessageTypeError(GraphToolError):
    """A message type string cannot be parsed or its Python module cannot be imported."""


class TopicNotFound(GraphToolError):
    """A topic did not appear in the ROS graph (or sent no message) within the timeout."""
