"""A rosbag2-compatible MCAP bag writer (no rclpy: it takes serialized CDR bytes).

A bag is a directory ``<bag>/`` holding ``metadata.yaml`` (rosbag2_bagfile_information, version 9)
and ``<bag>_0.mcap``: profile ``ros2``; one schema per type (name ``pkg/msg/Type``, encoding
``ros2msg``, the full rosbag2 definition); channels with ``message_encoding`` ``cdr`` and metadata
``offered_qos_profiles`` (YAML) and ``topic_type_hash``; zstd chunks (64 KiB by default, so a crash
loses few messages). log_time is the receive time on the recorder's clock (sim time), publish_time
the publisher's source timestamp.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import yaml
from mcap.writer import CompressionType, Writer

from .schema import full_definition, type_hash

DISTRO = "jazzy"
METADATA_VERSION = 9
#: custom_data key of metadata.yaml: JSON {topic: messages lost before the recorder, or null}.
LOST_KEY = "errand.lost_messages"
_INF = {"sec": 2147483647, "nsec": 4294967295}  # rmw's "unspecified" duration


def qos_yaml(
    reliability: str = "reliable",
    durability: str = "volatile",
    depth: int = 10,
    history: str = "keep_last",
) -> str:
    """offered_qos_profiles as rosbag2 writes it: a YAML list with one profile per publisher."""
    profile = {
        "history": history,
        "depth": int(depth),
        "reliability": reliability,
        "durability": durability,
        "deadline": dict(_INF),
        "lifespan": dict(_INF),
        "liveliness": "automatic",
        "liveliness_lease_duration": dict(_INF),
        "avoid_ros_namespace_conventions": False,
    }
    return yaml.safe_dump([profile], sort_keys=False)


@dataclass
class TopicRecord:
    name: str
    type: str  # pkg/msg/Type
    offered_qos_profiles: str
    type_hash: str
    channel_id: int = -1
    count: int = 0


class BagWriter:
    """Write one rosbag2 MCAP bag. ``close()`` (also on ``with`` exit) writes the footer and
    metadata.yaml; until then ``metadata.yaml`` is absent, which ``errand bag info`` reports."""

    def __init__(self, bag_dir: str | Path, chunk_size: int = 64 * 1024, library: str = "errand"):
        self.dir = Path(bag_dir)
        if self.dir.exists() and any(self.dir.iterdir()):
            raise FileExistsError(f"bag directory '{self.dir}' exists and is not empty")
        self.dir.mkdir(parents=True, exist_ok=True)
        self.file = self.dir / f"{self.dir.name}_0.mcap"
        self._f = open(self.file, "wb")
        self._w = Writer(self._f, chunk_size=chunk_size, compression=CompressionType.ZSTD)
        self._w.start(profile="ros2", library=library)
        self._schemas: dict[str, int] = {}
        self.topics: dict[str, TopicRecord] = {}
        self.start_ns: int | None = None
        self.end_ns: int | None = None
        self.closed = False

    def add_topic(
        self, name: str, type_name: str, offered_qos_profiles: str | None = None
    ) -> TopicRecord:
        if name in self.topics:
            return self.topics[name]
        if type_name not in self._schemas:
            self._schemas[type_name] = self._w.register_schema(
                type_name, "ros2msg", full_definition(type_name).encode()
            )
        rec = TopicRecord(
            name, type_name, offered_qos_profiles or qos_yaml(), type_hash(type_name)
        )
        rec.channel_id = self._w.register_channel(
            name,
            "cdr",
            self._schemas[type_name],
            {"offered_qos_profiles": rec.offered_qos_profiles, "topic_type_hash": rec.type_hash},
        )
        self.topics[name] = rec
        return rec

    def write(self, topic: str, data: bytes, log_time_ns: int, publish_time_ns: int | None = None):
        rec = self.topics[topic]
        self._w.add_message(
            rec.channel_id,
            int(log_time_ns),
            data,
            int(publish_time_ns if publish_time_ns is not None else log_time_ns),
            rec.count,
        )
        rec.count += 1
        self.start_ns = log_time_ns if self.start_ns is None else min(self.start_ns, log_time_ns)
        self.end_ns = log_time_ns if self.end_ns is None else max(self.end_ns, log_time_ns)

    def close(self, lost: dict[str, int | None] | None = None) -> Path:
        """Finish the file and write metadata.yaml; ``lost`` ({topic: messages lost before the
        recorder, None = unknown}, from :class:`~errand.bags.loss.LossCounter`) goes into its
        custom_data."""
        if self.closed:
            return self.dir
        self._w.finish()
        self._f.close()
        write_metadata(
            self.dir,
            self.file.name,
            list(self.topics.values()),
            self.start_ns or 0,
            self.end_ns or 0,
            lost,
        )
        self.closed = True
        return self.dir

    def abandon(self) -> None:
        """Close the file as far as it was written, with no footer and no metadata.yaml (after
        a write failed: a full disk); ``errand bag recover`` keeps every complete message."""
        if self.closed:
            return
        self.closed = True
        try:
            self._f.close()
        except OSError:
            pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def write_metadata(
    bag_dir: Path,
    file_name: str,
    topics: list[TopicRecord],
    start_ns: int,
    end_ns: int,
    lost: dict[str, int | None] | None = None,
):
    total = sum(t.count for t in topics)
    duration = max(0, end_ns - start_ns)
    info = {
        "rosbag2_bagfile_information": {
            "version": METADATA_VERSION,
            "storage_identifier": "mcap",
            "duration": {"nanoseconds": duration},
            "starting_time": {"nanoseconds_since_epoch": start_ns},
            "message_count": total,
            "topics_with_message_count": [
                {
                    "topic_metadata": {
                        "name": t.name,
                        "type": t.type,
                        "serialization_format": "cdr",
                        "offered_qos_profiles": t.offered_qos_profiles,
                        "type_description_hash": t.type_hash,
                    },
                    "message_count": t.count,
                }
                for t in topics
            ],
            "compression_format": "",
            "compression_mode": "",
            "relative_file_paths": [file_name],
            "files": [
                {
                    "path": file_name,
                    "starting_time": {"nanoseconds_since_epoch": start_ns},
                    "duration": {"nanoseconds": duration},
                    "message_count": total,
                }
            ],
            "custom_data": {LOST_KEY: json.dumps(lost, sort_keys=True)} if lost else {},
            "ros_distro": DISTRO,
        }
    }
    (bag_dir / "metadata.yaml").write_text(yaml.safe_dump(info, sort_keys=False))
