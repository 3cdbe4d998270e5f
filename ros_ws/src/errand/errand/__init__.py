"""errand: task-level decisions for an office delivery robot (Ramachandran 2011). The core library:
numpy and scipy only, never rclpy or pymunk."""

__version__ = "0.1.0"
