"""errand.bags: rosbag2-compatible MCAP bags (directory + metadata.yaml + <name>_0.mcap), written,
checked, recovered and read without rclpy (messages are CDR bytes; the nodes serialize)."""

from .loss import LossCounter
from .reader import BagError, BagInfo, bag_info, find_mcap, iter_messages, recover, scan
from .schema import SchemaError, full_definition, type_hash
from .writer import BagWriter, qos_yaml

__all__ = [
    "BagError",
    "BagInfo",
    "BagWriter",
    "LossCounter",
    "SchemaError",
    "bag_info",
    "find_mcap",
    "full_definition",
    "iter_messages",
    "qos_yaml",
    "recover",
    "scan",
    "type_hash",
]
