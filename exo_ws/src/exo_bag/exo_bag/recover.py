"""Recovery of a killed recorder's MCAP bag; ``exo recover-bag BAG...``.

Procedure (``recover_bag(path)``):
  1. every ``*.mcap`` file of the bag folder is read record by record (``storage_mcap``); the
     messages of all complete chunks are kept (the recorder flushes its chunk every
     ``flush_period``, 1 s by default, so at most that much is lost); a cut last chunk is dropped;
  2. each damaged file is rewritten as a complete MCAP (summary + footer) with the same schemas
     and channels; the original is kept next to it as ``<file>.mcap.damaged``;
  3. ``metadata.yaml`` is rebuilt from the messages found, with ``custom_data`` taken from the
     ``exo_session`` metadata record the writer puts at the start of every file.
The result opens with ``BagReader``, rosbags' ``Reader`` and the ``mcap`` library.
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

from mcap.records import Message
from mcap.writer import CompressionType, Writer as McapWriter

from .bag_layout import normalize_qos, split_order
from .errors import BagError, BagNotFoundError
from .storage_mcap import SESSION_METADATA_NAME, McapFile, has_footer
from .writer import TopicInfo, _FileInfo, build_metadata, dump_yaml


@dataclass
class RecoveryReport:
    """What ``recover_bag`` did: files rewritten, messages kept per topic, problems found."""

    path: Path
    rewritten: list[Path]
    counts: dict[str, int]
    problems: list[str]

    @property
    def message_count(self) -> int:
        return sum(self.counts.values())


def recover_bag(path: str | Path) -> RecoveryReport:
    """Make a killed recorder's bag readable again (see the module docstring for the procedure).

    Idempotent: a complete bag is left as it is (only ``metadata.yaml`` is rebuilt).
    """
    path = Path(path)
    if not path.is_dir():
        raise BagNotFoundError(f"no bag directory at {path}", path)
    mcaps = sorted(path.glob("*.mcap"), key=split_order)
    if not mcaps:
        raise BagNotFoundError(f"{path}: no .mcap storage files to recover", path)
    topics: dict[str, TopicInfo] = {}
    files: list[_FileInfo] = []
    rewritten: list[Path] = []
    problems: list[str] = []
    custom: dict[str, str] = {}
    for f in mcaps:
        mf = McapFile(f)
        found: list[str] = []
        msgs = [r for r in mf.records(lambda what, n: found.append(what)) if isinstance(r, Message)]
        problems.extend(found)
        custom = custom or dict(mf.session)
        info = _FileInfo(f)
        for ch in mf.channels.values():
            sc = mf.schemas.get(ch.schema_id)
            topics.setdefault(ch.topic, TopicInfo(
                ch.topic, sc.name if sc else "", sc.data.decode("utf8", "replace") if sc else "",
                ch.metadata.get("topic_type_hash", ""), normalize_qos(ch.metadata.get("offered_qos_profiles", ""))[0]))
        for m in msgs:
            ch = mf.channels.get(m.channel_id)
            if ch is None:
                continue
            topics[ch.topic].count += 1
            info.count += 1
            info.start_ns = min(info.start_ns, m.log_time)
            info.end_ns = max(info.end_ns, m.log_time)
        if found or not has_footer(f):
            _rewrite_mcap(f, mf, msgs)
            rewritten.append(f)
        files.append(info)
    meta = build_metadata(files, topics.values(), custom)
    tmp = path / "metadata.yaml.tmp"
    tmp.write_text(dump_yaml(meta), "utf8")
    tmp.replace(path / "metadata.yaml")
    return RecoveryReport(path, rewritten, {t: i.count for t, i in topics.items()}, problems)


def _rewrite_mcap(path: Path, mf: McapFile, msgs: list) -> None:
    """Write the salvaged records of ``path`` as a complete MCAP; keep the original aside."""
    damaged = path.with_suffix(".mcap.damaged")
    path.replace(damaged)
    with open(path, "xb") as fh:
        w = McapWriter(fh, compression=CompressionType.NONE, enable_data_crcs=True)
        w.start(profile=mf.profile or "ros2", library="exo_bag.recover")
        w.add_metadata(SESSION_METADATA_NAME, dict(mf.session))
        schema_ids = {sid: w.register_schema(sc.name, sc.encoding, sc.data) for sid, sc in mf.schemas.items()}
        chan_ids = {cid: w.register_channel(ch.topic, ch.message_encoding, schema_ids.get(ch.schema_id, 0),
                                            dict(ch.metadata))
                    for cid, ch in mf.channels.items()}
        for m in msgs:
            if m.channel_id in chan_ids:
                w.add_message(chan_ids[m.channel_id], log_time=m.log_time, data=m.data,
                              publish_time=m.publish_time, sequence=m.sequence)
        w.finish()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="exo recover-bag", description=__doc__.splitlines()[0])
    ap.add_argument("bags", nargs="+", help="bag directories")
    args = ap.parse_args(argv)
    code = 0
    for bag in args.bags:
        try:
            rep = recover_bag(bag)
        except BagError as exc:
            print(f"exo recover-bag: {exc}", file=sys.stderr)
            code = 1
            continue
        print(f"{bag}: {rep.message_count} messages kept, files rewritten: "
              f"{[p.name for p in rep.rewritten] or 'none'}")
        for topic, n in sorted(rep.counts.items()):
            print(f"  {topic}: {n}")
        for problem in rep.problems:
            print(f"  dropped: {problem}")
    return code


if __name__ == "__main__":
    sys.exit(main())
