"""Where a bag's storage files are and what its ``metadata.yaml`` says (rosbag2 versions 1-9).

A bag is opened from one of:

- a bag folder with ``metadata.yaml`` (any version 1-9; unknown keys ignored, missing optional
  keys defaulted, each defaulted key is named in ``notes``);
- a bag folder without ``metadata.yaml``: its ``*.db3`` / ``*.mcap`` files (and ``*.zstd``
  file-compressed ones) in split order ``<name>_0``, ``<name>_1``, ... (storage-only open);
- a lone storage file (``.db3``, ``.mcap``, ``.db3.zstd``, ``.mcap.zstd``).

``relative_file_paths`` are resolved as rosbag2's ``SequentialReader`` does
(``rosbag2_cpp/readers/sequential_reader.cpp``, ``resolve_relative_paths``): an absolute path is
kept, a relative one is joined to the bag folder (version >= 4, subfolders allowed: ``ros2 bag
reindex`` writes ``file_compression/x_0.db3.zstd``) or to the folder above it (version <= 3, whose
paths start with the bag folder's name). Decision (bags moved between machines): when that path
does not exist, the file of the same name in the bag folder is used and the substitution is named
in ``notes``; a file found nowhere is a :class:`BagNotFoundError` naming every place looked at.

QoS profiles are normalized to the version-9 form (enum names: ``reliability: reliable``) with
rosbags' ``parse_qos`` / ``dump_qos_v9``; versions <= 8 store them as a YAML string with rmw's
integer enums (``reliability: 1``).

Own code rather than rosbags' ``DirectoryReader`` (why): that reader resolves the paths by base
name (a subfolder is reported missing), requires ``metadata.yaml`` and, when reading, keeps only
the storage topics whose name, type, serialization format, QoS and hash all equal metadata's: the
SQLite3 bags ``ros2 bag`` wrote with a QoS spelling that differs between ``metadata.yaml`` and the
``topics`` table gave 0 messages and no error.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath

from rosbags.rosbag2.errors import ReaderError
from rosbags.rosbag2.metadata import dump_qos_v9, parse_qos
from rosbags.typesys.msg import normalize_msgtype
from ruamel.yaml import YAML
from ruamel.yaml.error import YAMLError

from .errors import BagCorruptError, BagNotFoundError

STORAGE_SUFFIXES = {".db3": "sqlite3", ".mcap": "mcap"}
FILE_COMPRESSION_SUFFIX = ".zstd"
SUPPORTED_VERSIONS = range(1, 10)


def storage_kind(path: Path) -> str | None:
    """``'sqlite3'`` / ``'mcap'`` from a storage file name (``x.db3``, ``x.mcap.zstd``), else None."""
    name = path.name
    if name.endswith(FILE_COMPRESSION_SUFFIX):
        name = name[: -len(FILE_COMPRESSION_SUFFIX)]
    return STORAGE_SUFFIXES.get(Path(name).suffix)


def split_order(path: Path):
    """Sort key of split storage files: the trailing ``_<index>`` of the stem, then the name."""
    stem = path.name.split(".", 1)[0]
    tail = stem.rsplit("_", 1)[-1]
    return (int(tail) if tail.isdigit() else 1 << 30, path.name)


def message_type_name(name: str) -> str:
    """``pkg/msg/Name`` spelling of a type name (``pkg/Name`` -> ``pkg/msg/Name``; srv/action kept)."""
    name = str(name).strip()
    parts = name.split("/")
    if len(parts) == 3:
        return name
    if len(parts) == 2 and all(parts):
        return normalize_msgtype(name)
    return name


def normalize_qos(value) -> tuple[list[dict], str]:
    """(QoS profiles in the version-9 dict form, problem text or '') of a stored QoS value.

    ``value``: a YAML string (storage, metadata <= 8), a list of dicts (metadata 9) or empty.
    """
    if value in (None, "", []):
        return [], ""
    try:
        return [dict(q) for q in dump_qos_v9(parse_qos(value))], ""
    except (ReaderError, KeyError, TypeError, AttributeError, ValueError) as exc:
        return [], f"offered_qos_profiles not understood ({exc!r})"


@dataclass
class MetaTopic:
    """A topic as ``metadata.yaml`` lists it."""

    name: str
    msgtype: str
    serialization_format: str
    qos: list = field(default_factory=list)
    type_hash: str = ""
    count: int = 0


@dataclass
class BagLayout:
    """The storage files of a bag and its metadata (empty when there is no ``metadata.yaml``)."""

    path: Path
    folder: Path
    storage: str
    files: list[Path]
    metadata_path: Path | None = None
    version: int | None = None
    compression_format: str = ""
    compression_mode: str = ""  # '', 'file' or 'message'
    ros_distro: str = ""
    custom_data: dict = field(default_factory=dict)
    starting_time_ns: int | None = None
    duration_ns: int | None = None
    message_count: int | None = None
    topics: dict[str, MetaTopic] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)


def open_layout(path: str | Path) -> BagLayout:
    """Locate the storage files of the bag at ``path`` (folder or storage file) and read its metadata."""
    path = Path(path)
    if not path.exists():
        raise BagNotFoundError(f"no bag at {path}", path)
    if path.is_file():
        kind = storage_kind(path)
        if kind is None:
            raise BagNotFoundError(f"{path} is not a bag storage file (.db3, .mcap, .db3.zstd, .mcap.zstd)", path)
        layout = BagLayout(path, path.parent, kind, [path])
        if path.name.endswith(FILE_COMPRESSION_SUFFIX):
            layout.compression_format, layout.compression_mode = "zstd", "file"
        return layout
    meta = path / "metadata.yaml"
    if meta.is_file():
        return _from_metadata(path, meta)
    return _storage_only(path)


def _storage_only(folder: Path) -> BagLayout:
    found = [p for p in folder.iterdir() if p.is_file() and storage_kind(p)]
    kinds = {storage_kind(p) for p in found}
    if not found:
        raise BagNotFoundError(f"{folder} has neither metadata.yaml nor .db3/.mcap storage files", folder)
    if len(kinds) > 1:
        raise BagCorruptError(f"{folder} has no metadata.yaml and both .db3 and .mcap files: which bag is it?", folder)
    files = sorted(found, key=split_order)
    layout = BagLayout(folder, folder, kinds.pop(), files)
    layout.notes.append(f"no metadata.yaml in {folder}: opened from its {len(files)} storage file(s)")
    if any(p.name.endswith(FILE_COMPRESSION_SUFFIX) for p in files):
        layout.compression_format, layout.compression_mode = "zstd", "file"
    return layout


def _resolve(folder: Path, entry: str, version: int, notes: list[str]) -> Path | list[Path]:
    """rosbag2's resolution of one ``relative_file_paths`` entry; the looked-at paths if not found."""
    rel = Path(str(entry))
    if rel.is_absolute():
        primary = rel
    else:
        primary = (folder.parent if version < 4 else folder) / rel
    if primary.is_file():
        return primary
    tried = [primary]
    fallback = folder / PurePosixPath(str(entry)).name
    if fallback not in tried and fallback.is_file():
        notes.append(f"storage file {entry!r} resolved as {fallback} (not at {primary})")
        return fallback
    tried.append(fallback)
    return tried


def _from_metadata(folder: Path, meta_path: Path) -> BagLayout:
    try:
        doc = YAML(typ="safe").load(meta_path.read_text("utf8"))
    except (YAMLError, UnicodeDecodeError) as exc:
        raise BagCorruptError(f"{meta_path}: not YAML ({exc})", meta_path) from None
    except OSError as exc:
        raise BagNotFoundError(f"{meta_path}: {exc.strerror}", meta_path) from None
    if not isinstance(doc, dict) or not isinstance(doc.get("rosbag2_bagfile_information"), dict):
        raise BagCorruptError(f"{meta_path}: no 'rosbag2_bagfile_information' mapping", meta_path)
    info = doc["rosbag2_bagfile_information"]
    notes: list[str] = []
    version = info.get("version")
    if not isinstance(version, int):
        notes.append(f"{meta_path}: version missing or not an integer ({version!r}): read as version 9")
        version = 9
    elif version not in SUPPORTED_VERSIONS:
        notes.append(f"{meta_path}: version {version} is newer than 9 (Jazzy): read as version 9")
    entries = info.get("relative_file_paths") or []
    if not isinstance(entries, list):
        raise BagCorruptError(f"{meta_path}: relative_file_paths is not a list", meta_path)
    files: list[Path] = []
    missing: list[str] = []
    for entry in entries:
        got = _resolve(folder, entry, version, notes)
        if isinstance(got, list):
            missing.append(f"{entry!r} (looked at {', '.join(str(p) for p in got)})")
        else:
            files.append(got)
    if missing:
        raise BagNotFoundError(f"bag {folder}: storage files listed in metadata.yaml are missing: "
                               + "; ".join(missing), folder)
    storage = str(info.get("storage_identifier") or "")
    kinds = {storage_kind(p) for p in files} - {None}
    if not files:
        layout = _storage_only(folder)
        layout.notes[-1] = f"{meta_path} lists no storage files: opened from the folder's {len(layout.files)} file(s)"
        files, kinds = layout.files, {layout.storage}
    if storage not in STORAGE_SUFFIXES.values():
        if len(kinds) != 1:
            raise BagCorruptError(f"{meta_path}: storage_identifier {storage!r} not supported (sqlite3, mcap)", meta_path)
        inferred = kinds.pop()
        notes.append(f"{meta_path}: storage_identifier {storage!r}: read as {inferred} from the file names")
        storage = inferred
    mode = str(info.get("compression_mode") or "").strip().lower()
    mode = "" if mode == "none" else mode
    fmt = str(info.get("compression_format") or "").strip().lower()
    if mode and mode not in ("file", "message"):
        raise BagCorruptError(f"{meta_path}: compression_mode {info.get('compression_mode')!r} unknown (FILE, MESSAGE)", meta_path)
    if mode and fmt != "zstd":
        raise BagCorruptError(f"{meta_path}: compression_format {fmt!r} not supported (zstd)", meta_path)
    layout = BagLayout(folder, folder, storage, files, meta_path, version, fmt if mode else "", mode,
                       str(info.get("ros_distro") or ""), notes=notes)
    custom = info.get("custom_data")
    layout.custom_data = {str(k): str(v) for k, v in custom.items()} if isinstance(custom, dict) else {}
    layout.starting_time_ns = _nested_int(info, "starting_time", "nanoseconds_since_epoch")
    layout.duration_ns = _nested_int(info, "duration", "nanoseconds")
    layout.message_count = info.get("message_count") if isinstance(info.get("message_count"), int) else None
    for k, entry in enumerate(info.get("topics_with_message_count") or []):
        try:
            tm = entry["topic_metadata"]
            name = str(tm["name"])
        except (KeyError, TypeError):
            notes.append(f"{meta_path}: topics_with_message_count[{k}] has no topic_metadata.name: ignored")
            continue
        qos, problem = normalize_qos(tm.get("offered_qos_profiles"))
        if problem:
            notes.append(f"{meta_path}: topic {name}: {problem}")
        count = entry.get("message_count")
        layout.topics[name] = MetaTopic(name, message_type_name(tm.get("type", "")),
                                        str(tm.get("serialization_format") or "cdr"), qos,
                                        str(tm.get("type_description_hash") or ""),
                                        int(count) if isinstance(count, int) else 0)
    return layout


def _nested_int(info: dict, key: str, sub: str) -> int | None:
    v = info.get(key)
    v = v.get(sub) if isinstance(v, dict) else None
    return int(v) if isinstance(v, int) else None

