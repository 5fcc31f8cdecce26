"""Which message definition decodes a stored CDR message: the bag's own, or the typestore's.

For a type ``T`` the candidates are tried in this order (the first that decodes is kept for the
next messages of ``T``, the others stay as fallbacks):

1. the definition stored in the bag (MCAP schema, the ``message_definitions`` table of SQLite3
   schema >= 4), parsed with rosbags (``get_types_from_msg`` / ``get_types_from_idl``). When it
   equals the typestore's definition of ``T`` and of every type it uses, the typestore itself is
   used; a type the typestore lacks is added to the reader's store; a definition that differs
   from the typestore's (``sensor_msgs/Range`` written before its ``variance`` field) gets a store
   of its own (the bag's types + the typestore's for the rest), as rosbags' ``Typestore`` holds one
   definition per name;
2. the decoding typestore (``typestore.decoding_typestore``: Jazzy, or the user's ``--typestore``,
   + exo_msgs + the user's ``.msg`` folders).

Decision (bags whose stored definition is wrong: ``ros2 bag``'s test bags store ``uint8 level``
as the definition of ``rcl_interfaces/msg/Log``): a candidate "decodes" a message when rosbags'
CDR deserializer consumes the payload without error and to its end (its size check allows the
3 bytes of final padding), else the next candidate is tried. A message no candidate decodes is an
:class:`UndecodableError` naming the topic, the type and each candidate's failure.

Service event topics (``pkg/srv/X_Event``, Jazzy's service introspection): rosbag2 stores the
``.srv`` text (request ``---`` response) for them; rosbags has no ``.srv`` parser, so
:func:`service_event_types` builds ``X_Request``, ``X_Response`` and ``X_Event`` (``service_msgs/
ServiceEventInfo info``, ``X_Request[<=1] request``, ``X_Response[<=1] response``, as
rosidl generates it) from it; their RIHS01 hashes equal the ones rosbag2 recorded (tested).

``same_as_environment``: the decoding definition of ``T`` equals the Jazzy + exo_msgs one, so the
raw CDR is what this environment's rclpy class of ``T`` expects (bag_replay publishes raw bytes).
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from rosbags.typesys import Stores, get_types_from_idl, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

from .errors import MissingDefinitionError, UndecodableError

EVENT_SUFFIX = "_Event"
_DELIMITER = re.compile(r"^=+\s*$", re.M)
_SRV_SEPARATOR = re.compile(r"^---\s*$", re.M)


def _refs(node, names: set[str]) -> set[str]:
    """Type names referenced anywhere in a rosbags field description."""
    out: set[str] = set()
    stack = [node]
    while stack:
        x = stack.pop()
        if isinstance(x, str):
            if x in names:
                out.add(x)
        elif isinstance(x, (tuple, list)):
            stack.extend(x)
    return out


def _rename(node, mapping: dict[str, str]):
    if isinstance(node, str):
        return mapping.get(node, node)
    if isinstance(node, tuple):
        return tuple(_rename(x, mapping) for x in node)
    if isinstance(node, list):
        return [_rename(x, mapping) for x in node]
    return node


def service_event_types(event_type: str, srv_text: str) -> dict:
    """rosbags typesdict of ``pkg/srv/X_Event`` (+ ``X_Request``, ``X_Response``) from the ``.srv`` text.

    ``srv_text``: ``request fields`` / ``---`` / ``response fields``, optionally followed by the
    used types (``====`` lines, ``MSG: pkg/Type`` headers) as rosbag2 concatenates them.
    """
    pkg, kind, name = event_type.split("/")
    if kind != "srv" or not name.endswith(EVENT_SUFFIX):
        raise ValueError(f"{event_type!r} is not a service event type pkg/srv/X_Event")
    base = name[: -len(EVENT_SUFFIX)]
    m = _DELIMITER.search(srv_text)
    main, deps = (srv_text[: m.start()], "\n" + srv_text[m.start():]) if m else (srv_text, "")
    parts = _SRV_SEPARATOR.split(main, maxsplit=1)
    if len(parts) != 2:
        raise ValueError("the service definition has no '---' line between request and response")
    placeholder = {f"{pkg}/msg/{base}_{k}": f"{pkg}/srv/{base}_{k}" for k in ("Request", "Response", "Event")}
    types: dict = {}
    types.update(get_types_from_msg(parts[0] + deps, f"{pkg}/msg/{base}_Request"))
    types.update(get_types_from_msg(parts[1] + deps, f"{pkg}/msg/{base}_Response"))
    types.update(get_types_from_msg(
        f"service_msgs/ServiceEventInfo info\n{base}_Request[<=1] request\n{base}_Response[<=1] response\n",
        f"{pkg}/msg/{base}_Event"))
    return {placeholder.get(k, k): _rename(v, placeholder) for k, v in types.items()}


def _srv_message_types(msgtype: str, text: str) -> dict:
    """Types of a ``pkg/srv/X_Event``-like message stored with its own ``.msg``-style text."""
    pkg, _, name = msgtype.split("/")
    base = name.rsplit("_", 1)[0]
    placeholder = {f"{pkg}/msg/{base}_{k}": f"{pkg}/srv/{base}_{k}" for k in ("Request", "Response", "Event")}
    placeholder.setdefault(f"{pkg}/msg/{name}", msgtype)
    types = get_types_from_msg(text, f"{pkg}/msg/{name}")
    return {placeholder.get(k, k): _rename(v, placeholder) for k, v in types.items()}


def parse_definition(msgtype: str, text: str, encoding: str) -> dict:
    """rosbags typesdict of a stored definition (``ValueError`` with the reason if unusable)."""
    if not text.strip():
        raise ValueError("empty definition")
    if encoding in ("ros2msg", ""):
        if "/srv/" in msgtype:
            if _SRV_SEPARATOR.search(_DELIMITER.split(text, maxsplit=1)[0]):
                return service_event_types(msgtype, text)
            return _srv_message_types(msgtype, text)  # the X_Event / X_Request message text itself
        return get_types_from_msg(text, msgtype)
    if encoding == "ros2idl":
        return get_types_from_idl(text)
    raise ValueError(f"definition encoding {encoding!r} is not ros2msg or ros2idl")


def _fields(store: Typestore, name: str):
    return [(f[0].lower(), f[1]) for f in store.fielddefs[name][1]]


def same_definition(a: Typestore, b: Typestore, msgtype: str) -> bool:
    """True if ``msgtype`` and every type it uses have the same fields in stores ``a`` and ``b``."""
    seen: set[str] = set()
    todo = [msgtype]
    while todo:
        t = todo.pop()
        if t in seen:
            continue
        seen.add(t)
        if t not in a.fielddefs or t not in b.fielddefs:
            return False
        fa = _fields(a, t)
        if fa != _fields(b, t):
            return False
        todo.extend(_refs(a.fielddefs[t][1], set(a.fielddefs)))
    return True


def store_of(types: dict, base: Typestore) -> Typestore:
    """A new store with ``types`` and, from ``base``, every other type they use (transitively)."""
    needed = dict(types)
    todo = list(types.values())
    names = set(base.fielddefs)
    while todo:
        for ref in _refs(todo.pop()[1], names):
            if ref not in needed:
                needed[ref] = base.fielddefs[ref]
                todo.append(needed[ref])
    store = get_typestore(Stores.EMPTY)
    store.register(needed)
    return store


@dataclass
class Decoding:
    """One way to decode a type: ``source`` ('bag', 'typestore', 'msg-dir'), its store."""

    source: str
    store: Typestore
    same_as_environment: bool


class MessageDecoder:
    """Decode CDR payloads of a bag's types with the candidates described in the module docstring.

    ``definitions``: ``{msgtype: (encoding, text)}`` stored in the bag; ``fallback``: the decoding
    typestore (types of ``user_types`` came from the user's ``.msg`` folders; it is extended with
    the bag's new types); ``environment``: Jazzy + exo_msgs (what rclpy here deserializes);
    ``fallback_label``: how the fallback is named in reasons.
    """

    def __init__(self, definitions: dict[str, tuple[str, str]], fallback: Typestore, environment: Typestore,
                 *, user_types: set[str] = frozenset(), fallback_label: str = "the typestore (ROS 2 Jazzy + exo_msgs)",
                 where: object = None):
        self.definitions = definitions
        self.fallback = fallback
        self.environment = environment
        self.user_types = set(user_types)
        self.fallback_label = fallback_label
        self.where = where
        self._decodings: dict[str, tuple[list[Decoding], list[str]]] = {}
        self._preferred: dict[str, int] = {}

    def decodings(self, msgtype: str) -> tuple[list[Decoding], list[str]]:
        """(candidates in order, reasons why the other sources are not candidates) of ``msgtype``."""
        if msgtype not in self._decodings:
            self._decodings[msgtype] = self._build(msgtype)
        return self._decodings[msgtype]

    def _build(self, msgtype: str) -> tuple[list[Decoding], list[str]]:
        out: list[Decoding] = []
        reasons: list[str] = []
        if not msgtype:
            return out, ["no type"]
        enc, text = self.definitions.get(msgtype, ("", ""))
        if text.strip():
            try:
                types = parse_definition(msgtype, text, enc)
                if msgtype not in types:
                    raise ValueError(f"it does not define {msgtype}")
                out.append(self._bag_decoding(msgtype, types))
            except Exception as exc:  # rosbags parser / codegen errors: a reason, not a crash
                reasons.append(f"the bag's definition of {msgtype} is unusable ({exc})")
        else:
            reasons.append("the bag stores no definition of it")
        if msgtype in self.fallback.fielddefs:
            if not out or out[0].store is not self.fallback:
                src = "msg-dir" if msgtype in self.user_types else "typestore"
                out.append(Decoding(src, self.fallback, self._same(self.fallback, msgtype)))
        else:
            reasons.append(f"{self.fallback_label} has no {msgtype}")
        return out, reasons

    def _bag_decoding(self, msgtype: str, types: dict) -> Decoding:
        fb = self.fallback
        conflict = [n for n, (_, fields) in types.items()
                    if n in fb.fielddefs and _fields(fb, n) != [(f[0].lower(), f[1]) for f in fields]]
        if not conflict:
            new = {n: v for n, v in types.items() if n not in fb.fielddefs}
            if new:
                fb.register(new)
            return Decoding("bag", fb, self._same(fb, msgtype))
        store = store_of(types, fb)
        return Decoding("bag", store, self._same(store, msgtype))

    def _same(self, store: Typestore, msgtype: str) -> bool:
        return msgtype in self.environment.fielddefs and same_definition(store, self.environment, msgtype)

    def decode(self, topic: str, msgtype: str, data: bytes):
        """(message object, the Decoding used); :class:`UndecodableError` naming why if none decodes."""
        decs, reasons = self.decodings(msgtype)
        if not decs:
            raise MissingDefinitionError(
                f"type {msgtype!r} of topic {topic} has no definition in bag {self.where} nor in "
                f"{self.fallback_label}", self.where, topic=topic, msgtype=msgtype,
                reason=f"no definition of {msgtype}: " + "; ".join(reasons))
        first = self._preferred.get(msgtype, 0)
        order = [first] + [i for i in range(len(decs)) if i != first]
        errors = []
        for i in order:
            d = decs[i]
            try:
                obj = d.store.deserialize_cdr(data, msgtype)
            except Exception as exc:  # SerdeError and codegen errors of foreign definitions
                errors.append(f"with the {d.source} definition: {exc}")
                continue
            self._preferred[msgtype] = i
            return obj, d
        why = "; ".join(errors + [r for r in reasons if "stores no definition" not in r])
        raise UndecodableError(f"a message of topic {topic} ({msgtype}) does not decode: {why}", self.where,
                               topic=topic, msgtype=msgtype, reason=f"does not decode: {why}")
