"""The node processes' entry points (the package's console scripts).

A node imports rclpy, numpy and its modules before it can spin: seconds on a loaded machine. A
SIGINT or SIGTERM in that time (a supervisor stopping a graph that just started) must still be a
clean stop, so these entry points catch both signals first, with nothing but the standard library
imported: until ``errand_ros.runtime.spin_node`` installs its own handlers (before it creates
anything), the process has started nothing, and a signal ends it at once with status 0.
"""

from __future__ import annotations

import importlib
import os
import signal


def stop_before_start(_signum, _frame) -> None:
    os._exit(0)  # nothing was started: no participant, no file, nothing to flush


def _entry(module: str):
    def main(args=None):
        for s in (signal.SIGINT, signal.SIGTERM):
            signal.signal(s, stop_before_start)
        return importlib.import_module(f"errand_ros.nodes.{module}").main(args)

    main.__name__ = module
    return main


sim_node = _entry("sim_node")
observation_node = _entry("observation_node")
tracker_node = _entry("tracker_node")
recorder_node = _entry("recorder_node")
player_node = _entry("player_node")
rerun_node = _entry("rerun_node")
foxglove_node = _entry("foxglove_node")
task_queue_node = _entry("task_queue_node")
policy_node = _entry("policy_node")
nav2_adapter_node = _entry("nav2_adapter_node")
