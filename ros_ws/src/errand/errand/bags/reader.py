"""Reading, checking and recovering bags. Every problem is reported, never raised as a traceback:
``bag_info`` returns a :class:`BagInfo` whose ``problems`` say what is wrong."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import yaml
from mcap.reader import make_reader
from mcap.records import Channel, Message, Schema
from mcap.stream_reader import StreamReader

from .writer import LOST_KEY, TopicRecord, write_metadata


class BagError(ValueError):
    """A path that is not a usable bag: the message says why."""


@dataclass
class TopicInfo:
    name: str
    type: str
    count: int
    offered_qos_profiles: str = ""
    lost: int | None = None  # messages lost before the recorder; None = not counted


@dataclass
class BagInfo:
    path: Path
    mcap: Path | None = None
    topics: dict[str, TopicInfo] = field(default_factory=dict)
    start_ns: int = 0
    end_ns: int = 0
    message_count: int = 0
    metadata: dict | None = None
    problems: list[str] = field(default_factory=list)

    @property
    def duration_s(self) -> float:
        return max(0, self.end_ns - self.start_ns) * 1e-9

    @property
    def ok(self) -> bool:
        return not self.problems


def find_mcap(path: str | Path) -> tuple[Path, Path]:
    """(bag directory, its .mcap file) for a bag directory or an .mcap path; BagError if
    neither."""
    p = Path(path)
    if not p.exists():
        raise BagError(f"'{p}' does not exist")
    if p.is_file():
        if p.suffix != ".mcap":
            raise BagError(f"'{p}' is not a bag: expected a bag directory or an .mcap file")
        return p.parent, p
    meta = p / "metadata.yaml"
    files = sorted(p.glob("*.mcap"))
    if meta.is_file():
        try:
            rel = yaml.safe_load(meta.read_text())["rosbag2_bagfile_information"][
                "relative_file_paths"
            ]
            if rel and (p / rel[0]).is_file():
                return p, p / rel[0]
        except Exception:  # noqa: BLE001 - reported by bag_info
            pass
    if files:
        return p, files[0]
    raise BagError(f"'{p}' is not a bag: no metadata.yaml and no .mcap file in it")


def bag_info(path: str | Path) -> BagInfo:
    """Topics, counts, duration and problems of a bag (directory or .mcap)."""
    try:
        bag_dir, mcap_path = find_mcap(path)
    except BagError as exc:
        return BagInfo(Path(path), problems=[str(exc)])
    info = BagInfo(bag_dir, mcap_path)
    meta = bag_dir / "metadata.yaml"
    if mcap_path.parent == bag_dir and meta.is_file():
        try:
            info.metadata = yaml.safe_load(meta.read_text())["rosbag2_bagfile_information"]
        except Exception as exc:  # noqa: BLE001
            info.problems.append(f"metadata.yaml is unreadable: {exc}")
    elif mcap_path.parent == bag_dir:
        info.problems.append(
            "no metadata.yaml (the recording did not finish; try 'errand bag recover')"
        )
    try:
        with open(mcap_path, "rb") as f:
            reader = make_reader(f)
            summary = reader.get_summary()
            if summary is None:
                raise ValueError("no summary section")
            counts = summary.statistics.channel_message_counts if summary.statistics else {}
            for cid, ch in summary.channels.items():
                sch = summary.schemas.get(ch.schema_id)
                info.topics[ch.topic] = TopicInfo(
                    ch.topic,
                    sch.name if sch else "?",
                    counts.get(cid, 0),
                    ch.metadata.get("offered_qos_profiles", ""),
                )
            if summary.statistics:
                info.start_ns = summary.statistics.message_start_time
                info.end_ns = summary.statistics.message_end_time
                info.message_count = summary.statistics.message_count
    except Exception as exc:  # noqa: BLE001 - truncated or corrupt: scan what is there
        info.problems.append(
            f"{mcap_path.name} has no valid footer or summary ({type(exc).__name__}: "
            f"{exc}); it was cut off or is corrupt — 'errand bag recover' keeps every "
            f"complete message"
        )
        scanned = scan(mcap_path)
        info.topics = {t: TopicInfo(t, ty, n) for t, (ty, n) in scanned.counts.items()}
        info.message_count = sum(n for _, n in scanned.counts.values())
        info.start_ns, info.end_ns = scanned.start_ns, scanned.end_ns
        if scanned.error:
            info.problems.append(f"readable up to byte {scanned.good_bytes}: {scanned.error}")
    if info.metadata is not None:
        _read_losses(info)
        declared = {
            t["topic_metadata"]["name"]: t["message_count"]
            for t in info.metadata.get("topics_with_message_count", [])
        }
        for name, n in declared.items():
            have = info.topics.get(name).count if name in info.topics else 0
            if have != n:
                info.problems.append(
                    f"topic {name}: metadata.yaml says {n} messages, the file has {have}"
                )
    return info


def _read_losses(info: BagInfo) -> None:
    """Per-topic losses the recorder counted (metadata.yaml custom_data), each a problem."""
    text = (info.metadata.get("custom_data") or {}).get(LOST_KEY)
    if not text:
        return
    try:
        lost = json.loads(text)
    except ValueError as exc:
        info.problems.append(f"metadata.yaml custom_data {LOST_KEY} is not JSON: {exc}")
        return
    for name, n in sorted(lost.items()):
        if name in info.topics:
            info.topics[name].lost = n
        if n:
            info.problems.append(
                f"topic {name}: {n} messages lost before reaching the recorder "
                f"(gaps in the publisher's sequence numbers)"
            )


@dataclass
class Scan:
    schemas: dict = field(default_factory=dict)
    channels: dict = field(default_factory=dict)
    messages: list = field(default_factory=list)
    counts: dict = field(default_factory=dict)
    start_ns: int = 0
    end_ns: int = 0
    good_bytes: int = 0
    error: str = ""


def scan(mcap_path: Path, keep_messages: bool = False) -> Scan:
    """Read an MCAP file front to back without its index, stopping at the first broken record."""
    out = Scan()
    with open(mcap_path, "rb") as f:
        try:
            for rec in StreamReader(f, emit_chunks=False).records:
                if isinstance(rec, Schema):
                    out.schemas[rec.id] = rec
                elif isinstance(rec, Channel):
                    out.channels[rec.id] = rec
                elif isinstance(rec, Message):
                    ch = out.channels.get(rec.channel_id)
                    if ch is None:
                        continue
                    sch = out.schemas.get(ch.schema_id)
                    ty, n = out.counts.get(ch.topic, (sch.name if sch else "?", 0))
                    out.counts[ch.topic] = (ty, n + 1)
                    first = sum(n for _, n in out.counts.values()) == 1
                    out.start_ns = rec.log_time if first else min(out.start_ns, rec.log_time)
                    out.end_ns = rec.log_time if first else max(out.end_ns, rec.log_time)
                    if keep_messages:
                        out.messages.append(rec)
                out.good_bytes = f.tell()
        except Exception as exc:  # noqa: BLE001 - the truncation point
            out.error = f"{type(exc).__name__}: {exc}" if str(exc) else type(exc).__name__
    return out


def recover(path: str | Path, out_dir: str | Path | None = None) -> tuple[Path, int, str]:
    """Rewrite a cut-off recording as a valid bag with every complete message.

    Returns (the recovered bag directory, messages kept, what stopped the scan). The original is
    left alone; the recovered bag goes to ``out_dir`` (default ``<bag>_recovered``)."""
    from mcap.writer import CompressionType, Writer

    bag_dir, mcap_path = find_mcap(path)
    s = scan(mcap_path, keep_messages=True)
    if not s.channels:
        raise BagError(f"'{mcap_path}' holds no channel records: nothing to recover")
    dst = Path(out_dir) if out_dir else bag_dir.with_name(bag_dir.name + "_recovered")
    if dst.exists() and any(dst.iterdir()):
        raise BagError(f"'{dst}' exists and is not empty")
    dst.mkdir(parents=True, exist_ok=True)
    dst_file = dst / f"{dst.name}_0.mcap"
    topics = {}
    with open(dst_file, "wb") as f:
        w = Writer(f, chunk_size=64 * 1024, compression=CompressionType.ZSTD)
        w.start(profile="ros2", library="errand recover")
        sid = {k: w.register_schema(v.name, v.encoding, v.data) for k, v in s.schemas.items()}
        cid = {}
        for k, ch in s.channels.items():
            cid[k] = w.register_channel(
                ch.topic, ch.message_encoding, sid.get(ch.schema_id, 0), ch.metadata
            )
            sch = s.schemas.get(ch.schema_id)
            topics[k] = TopicRecord(
                ch.topic,
                sch.name if sch else "?",
                ch.metadata.get("offered_qos_profiles", ""),
                ch.metadata.get("topic_type_hash", ""),
                cid[k],
            )
        for m in sorted(s.messages, key=lambda m: m.log_time):
            w.add_message(cid[m.channel_id], m.log_time, m.data, m.publish_time, m.sequence)
            topics[m.channel_id].count += 1
        w.finish()
    write_metadata(dst, dst_file.name, list(topics.values()), s.start_ns, s.end_ns)
    return dst, len(s.messages), s.error


def iter_messages(path: str | Path, topics: set[str] | None = None, start_ns: int | None = None):
    """(topic, type, cdr bytes, log_time_ns, publish_time_ns) in log-time order; BagError when the
    path is not a readable bag, or when a damaged part is reached (after the messages before
    it)."""
    bag_dir, mcap_path = find_mcap(path)
    try:
        f = open(mcap_path, "rb")
        reader = make_reader(f)
        summary = reader.get_summary()
        if summary is None:
            raise ValueError("no summary")
    except Exception as exc:  # noqa: BLE001
        if "f" in locals():
            f.close()
        raise BagError(
            f"'{mcap_path}' cannot be read as a finished bag ({exc}); "
            f"run 'errand bag recover {bag_dir}' first"
        ) from None
    n = 0
    with f:
        records = reader.iter_messages(
            topics=list(topics) if topics else None, start_time=start_ns, log_time_order=True
        )
        while True:
            try:
                schema, channel, msg = next(records)
            except StopIteration:
                return
            except Exception as exc:  # noqa: BLE001 - a damaged chunk, index or record
                raise BagError(
                    f"'{mcap_path}' is damaged after {n} messages ({type(exc).__name__}: {exc}); "
                    f"'errand bag recover {bag_dir}' keeps every complete message"
                ) from None
            n += 1
            yield (
                channel.topic,
                schema.name if schema else "?",
                msg.data,
                msg.log_time,
                msg.publish_time,
            )
