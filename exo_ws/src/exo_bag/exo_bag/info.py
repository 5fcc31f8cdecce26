"""What a bag holds and what of it decodes: the content of ``exo bag info BAG [--json]``.

``bag_info(path)`` returns the dictionary printed by ``--json`` (schema ``exo-bag-info/1``, every
key documented in ``docs/formats/bags.md``; keys are only ever added, never renamed). Counts are
the storage's (SQLite3 ``messages`` rows, MCAP message records); ``metadata_messages`` is what
``metadata.yaml`` claims. ``decodable`` is checked on each topic's first message (``checked``:
'first message'; 'definition' for a topic without messages); ``decode_all=True`` decodes every
message and adds ``decoded`` / ``undecodable`` counts per topic (with a progress line on
``progress``, a text stream).
"""
from __future__ import annotations

import sys
import time
from collections import Counter
from datetime import datetime, timezone
from pathlib import Path

from .errors import UndecodableError
from .reader import BagReader

INFO_SCHEMA = "exo-bag-info/1"


def _iso(ns: int | None) -> str | None:
    if ns is None:
        return None
    return datetime.fromtimestamp(ns / 1e9, tz=timezone.utc).isoformat(timespec="microseconds")


def bag_info(path: str | Path, *, typestore: str | None = None, msg_dirs=(), decode_all: bool = False,
             progress=None) -> dict:
    """The ``exo bag info --json`` dictionary of the bag at ``path`` (see the module docstring)."""
    with BagReader(path, strict=False, typestore=typestore, msg_dirs=msg_dirs) as r:
        statuses = r.statuses(sample=True)
        full: dict[str, Counter] = {}
        if decode_all:
            full = _decode_all(r, progress)
        start, end = r.time_range if r.time_range else (None, None)
        files = []
        for st in r._storages:
            f = {"path": str(st.label), "storage": st.storage, "size_bytes": _size(st.label),
                 "messages": sum(t.count or 0 for t in st.topics.values())}
            if st.storage == "mcap":
                f.update(profile=st.profile, library=st.library, complete=st.complete,
                         chunk_compression=sorted(c for c in st.chunk_compression if c))
            files.append(f)
        topics = []
        for name in sorted(r.topics):
            s = statuses[name]
            t = {"name": name, "type": r.topics[name], "messages": r.counts.get(name, 0),
                 "metadata_messages": r.metadata_counts.get(name),
                 "serialization_format": _encoding(r, name), "qos": r.qos.get(name, []),
                 "type_hash": r.type_hashes.get(name, ""),
                 "decodable": s.decodable, "reason": s.reason, "definition": s.definition or None,
                 "same_as_environment": s.same_as_environment, "checked": s.checked}
            mcap = _mcap_channel(r, name)
            if mcap:
                t["mcap"] = mcap
            if decode_all:
                c = full.get(name, Counter())
                t["decoded"] = c.get("", 0)
                t["undecodable"] = sum(v for k, v in c.items() if k)
                t["undecodable_reasons"] = {k: v for k, v in c.items() if k}
                t["checked"] = "all messages"
                if t["undecodable"]:
                    t["decodable"] = False
                    t["reason"] = t["reason"] or next(iter(t["undecodable_reasons"]))
            topics.append(t)
        return {
            "schema": INFO_SCHEMA,
            "path": str(r.path),
            "storage": r.storage,
            "metadata": r.layout.metadata_path is not None,
            "version": r.version,
            "ros_distro": r.layout.ros_distro,
            "compression": {"format": r.compression[0], "mode": r.compression[1]},
            "files": files,
            "messages": sum(r.counts.values()),
            "metadata_messages": r.layout.message_count,
            "start_ns": start, "end_ns": end,
            "duration_ns": (end - start) if start is not None else 0,
            "start": _iso(start), "end": _iso(end),
            "custom_data": dict(r.custom_data),
            "topics": topics,
            "decodable_topics": sorted(t["name"] for t in topics if t["decodable"]),
            "notes": list(r.notes),
            "problems": list(r.problems),
        }


def _size(p: Path) -> int:
    try:
        return Path(p).stat().st_size
    except OSError:
        return 0


def _encoding(r: BagReader, name: str) -> str:
    for st in r._storages:
        for t in st.topics.values():
            if t.topic == name:
                return t.encoding
    mt = r.layout.topics.get(name)
    return mt.serialization_format if mt else ""


def _mcap_channel(r: BagReader, name: str) -> dict | None:
    for st in r._storages:
        if st.storage != "mcap":
            continue
        for t in st.topics.values():
            if t.topic == name:
                e = t.extra
                return {"channel_id": e["channel_id"], "schema_id": e["schema_id"],
                        "message_encoding": e["message_encoding"], "schema_name": e["schema_name"],
                        "schema_encoding": e["schema_encoding"], "metadata": e["metadata"]}
    return None


def _decode_all(r: BagReader, progress) -> dict[str, Counter]:
    out: dict[str, Counter] = {}
    total = sum(r.counts.values())
    done, last, t0 = 0, time.monotonic(), time.monotonic()
    for m in r.messages():
        c = out.setdefault(m.topic, Counter())
        try:
            r.decode(m)
            c[""] += 1
        except UndecodableError as exc:
            c[exc.reason] += 1
        done += 1
        if progress is not None and time.monotonic() - last > 0.5:
            last = time.monotonic()
            print(f"exo bag info: decoded {done}/{total} messages ({100 * done / max(total, 1):.0f} %, "
                  f"{done / (last - t0):.0f}/s)", end="\r", file=progress, flush=True)
    if progress is not None and done:
        print(f"exo bag info: decoded {done}/{total} messages", file=progress, flush=True)
    return out


def _qos_text(profiles: list) -> str:
    if not profiles:
        return "-"
    q = profiles[0]
    more = f" (+{len(profiles) - 1})" if len(profiles) > 1 else ""
    return f"{q.get('reliability', '?')}/{q.get('durability', '?')}/{q.get('history', '?')} {q.get('depth', '?')}{more}"


def format_info(info: dict) -> str:
    """Human-readable text of a ``bag_info`` dictionary."""
    lines = [f"Bag:          {info['path']}"]
    ver = f"metadata.yaml version {info['version']}" if info["metadata"] else "no metadata.yaml (storage only)"
    lines.append(f"Storage:      {info['storage']} ({ver})" + (f", ROS distro {info['ros_distro']}"
                                                               if info["ros_distro"] else ""))
    comp = info["compression"]
    lines.append(f"Compression:  {comp['format']} ({comp['mode']})" if comp["mode"] else "Compression:  none")
    lines.append("Files:        " + ", ".join(
        f"{Path(f['path']).name} ({f['messages']} msgs, {f['size_bytes']} B"
        + (f", {f['profile'] or 'no'} profile" if f["storage"] == "mcap" else "")
        + (", chunks " + "/".join(f["chunk_compression"]) if f.get("chunk_compression") else "") + ")"
        for f in info["files"]))
    if info["start_ns"] is not None:
        lines.append(f"Duration:     {info['duration_ns'] / 1e9:.3f} s")
        lines.append(f"Start:        {info['start']} ({info['start_ns']} ns)")
        lines.append(f"End:          {info['end']} ({info['end_ns']} ns)")
    meta = info["metadata_messages"]
    lines.append(f"Messages:     {info['messages']}" + (f" (metadata.yaml says {meta})"
                                                        if meta is not None and meta != info["messages"] else ""))
    if info["custom_data"]:
        lines.append("Custom data:  " + ", ".join(f"{k}={v}" for k, v in sorted(info["custom_data"].items())))
    lines.append(f"Topics ({len(info['topics'])}, {len(info['decodable_topics'])} decodable):")
    width = max([len(t["name"]) for t in info["topics"]] + [5])
    twidth = max([len(t["type"] or "-") for t in info["topics"]] + [4])
    for t in info["topics"]:
        if t["decodable"]:
            how = f"decodable ({t['definition']} definition"
            how += ", as here)" if t["same_as_environment"] else ", differs from this environment's)"
        else:
            how = f"NOT decodable: {t['reason']}"
        counts = f"{t['messages']:>7} msgs"
        if "decoded" in t:
            counts += f" ({t['decoded']} decoded, {t['undecodable']} not)"
        lines.append(f"  {t['name']:<{width}}  {t['type'] or '-':<{twidth}}  {counts}  QoS {_qos_text(t['qos'])}  {how}")
    for key, title in (("notes", "Notes"), ("problems", "Problems")):
        if info[key]:
            lines.append(f"{title}:")
            lines.extend(f"  - {n}" for n in info[key])
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """``exo bag info BAG [--json] [--decode-all] [--typestore DISTRO] [--msg-dir DIR]...``."""
    import argparse
    import json

    from .errors import BagError

    ap = argparse.ArgumentParser(prog="exo bag info", description=__doc__.splitlines()[0])
    ap.add_argument("bag", help="bag folder, or a .db3 / .mcap storage file")
    ap.add_argument("--json", action="store_true", help="print the exo-bag-info/1 JSON document")
    ap.add_argument("--decode-all", action="store_true", help="decode every message (counts per topic)")
    ap.add_argument("--typestore", default=None, help="distribution of the definitions used when the bag has "
                    "none (default ros2_jazzy; e.g. humble)")
    ap.add_argument("--msg-dir", action="append", default=[], help="folder of <pkg>/msg/<Name>.msg files "
                    "(repeatable)")
    args = ap.parse_args(argv)
    try:
        info = bag_info(args.bag, typestore=args.typestore, msg_dirs=args.msg_dir, decode_all=args.decode_all,
                        progress=sys.stderr if args.decode_all else None)
    except BagError as exc:
        print(f"exo bag info: {exc}", file=sys.stderr)
        return 1
    try:
        print(json.dumps(info, indent=1, sort_keys=False) if args.json else format_info(info), flush=True)
    except BrokenPipeError:  # `exo bag info BAG | head`: the reader stopped reading, not an error
        import os
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return 0
