"""rerun_node: the live Rerun bridge (the same logging module as the offline conversion)."""

from __future__ import annotations

import rerun as rr
from rclpy.node import Node

from errand_ros import graph, health_reports
from errand_ros.msg_common import to_sec
from errand_ros.params import Param, ParameterError, declare
from errand_ros.rerun_blueprint import blueprint
from errand_ros.rerun_log import LOGGED, RerunLogger
from errand_ros.runtime import spin_node

PARAMS = [
    Param(
        "mode",
        "save",
        "save: write an .rrd file; viewer: spawn the native viewer; connect: "
        "send to a running viewer or web server at url",
        choices=("save", "viewer", "connect"),
    ),
    Param("file", "errand.rrd", "the .rrd file of mode save"),
    Param("url", "rerun+http://127.0.0.1:9876/proxy", "gRPC address of mode connect"),
]


class RerunNode(Node):
    """Logs the graph's topics to Rerun on the ``sim_time`` timeline (message stamps).

    ROS Parameters: see ``PARAMS``. Subscribers: each graph topic with a Rerun logger
    (``rerun_log.LOGGED``).
    """

    def __init__(self, **kwargs):
        super().__init__("rerun", **kwargs)
        p = declare(self, PARAMS)
        self.rec = rr.RecordingStream("errand")
        bp = blueprint()
        try:
            if p["mode"] == "save":
                self.rec.save(p["file"], default_blueprint=bp)
            elif p["mode"] == "viewer":
                self.rec.spawn(default_blueprint=bp)
            else:
                self.rec.connect_grpc(p["url"], default_blueprint=bp)
        except Exception as exc:  # noqa: BLE001 - a viewer that cannot start, a bad path
            raise ParameterError(f"parameter 'mode' = {p['mode']}: {exc}") from None
        self.logger = RerunLogger(self.rec)
        self._p = p
        for topic in LOGGED:
            graph.subscribe(self, topic, lambda m, t=topic: self._on(t, m), depth=50)
        self.health = health_reports.rerun(self)
        where = {"save": p["file"], "connect": p["url"]}.get(p["mode"], "viewer")
        self.get_logger().info(f"logging {len(LOGGED)} topics to Rerun ({p['mode']}: {where})")

    def _on(self, topic, msg):
        stamp = getattr(getattr(msg, "header", None), "stamp", None)
        t = to_sec(stamp) if stamp is not None else self.get_clock().now().nanoseconds * 1e-9
        self.logger.log(topic, msg, t)
        if topic == "/office":
            self.rec.send_blueprint(blueprint(self.logger.entity_ids, self.logger.bounds))

    def destroy_node(self):
        try:
            self.rec.flush()
            self.rec.disconnect()  # writes the .rrd footer / closes the stream
        except RuntimeError as exc:  # the viewer went away first: what it got, it keeps
            self.get_logger().warn(f"could not flush to Rerun: {exc}")
        self.get_logger().info(f"logged {self.logger.counts}")
        return super().destroy_node()


def main(args=None):
    raise SystemExit(spin_node(RerunNode, args))


if __name__ == "__main__":
    main()
