"""rerun_node: the live Rerun bridge (the same logging module as the offline conversion)."""

from __future__ import annotations

from rclpy.node import Node

from errand_ros import graph
from errand_ros.convert.stamps_frames import to_sec
from errand_ros.health import node_reports
from errand_ros.params.descriptors import ParameterError, declare
from errand_ros.params.rerun_params import PARAMS, config_from
from errand_ros.rerun_bridge.blueprint import blueprint
from errand_ros.rerun_bridge.topic_logger import LOGGED, RerunLogger, recording
from errand_ros.runtime import now_s, spin_node


class RerunNode(Node):
    """Logs the graph's topics to Rerun on the ``sim_time`` timeline (message stamps).

    ROS Parameters: see ``PARAMS``, read once into ``config`` (RerunNodeConfig).
    Subscribers: each graph topic with a Rerun logger (``topic_logger.LOGGED``).
    """

    def __init__(self, **kwargs):
        super().__init__("rerun", **kwargs)
        self.config = c = config_from(declare(self, PARAMS))
        self.rec = recording()
        bp = blueprint()
        try:
            if c.mode == "save":
                self.rec.save(c.file, default_blueprint=bp)
            elif c.mode == "viewer":
                self.rec.spawn(default_blueprint=bp)
            else:
                self.rec.connect_grpc(c.url, default_blueprint=bp)
        except Exception as exc:  # noqa: BLE001 - a viewer that cannot start, a bad path
            raise ParameterError(f"parameter 'mode' = {c.mode}: {exc}") from None
        self.logger = RerunLogger(self.rec)
        for topic in LOGGED:
            graph.subscribe(self, topic, lambda m, t=topic: self._on(t, m), depth=50)
        self.health = node_reports.rerun(self)
        self.get_logger().info(f"logging {len(LOGGED)} topics to Rerun ({c.mode}: {c.where})")

    def _on(self, topic, msg):
        stamp = getattr(getattr(msg, "header", None), "stamp", None)
        t = to_sec(stamp) if stamp is not None else now_s(self)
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
