"""tracker_node: where every person and object probably is (thesis 7.4)."""

from __future__ import annotations

import numpy as np
from errand_interfaces.msg import EntityObservations, OfficeMap, RobotEvent
from errand_interfaces.srv import SmoothedBeliefs
from rclpy.node import Node

from errand.tracking import Tracker
from errand_ros import graph
from errand_ros.convert.belief_msgs import belief_array_msg
from errand_ros.convert.marker_msgs import BeliefMarkers
from errand_ros.convert.observation_msgs import tracker_observation
from errand_ros.convert.office_msgs import tracking_models_from_msg
from errand_ros.convert.robot_msgs import handovers
from errand_ros.convert.stamps_frames import to_ns, to_sec, to_time
from errand_ros.health import node_reports
from errand_ros.health.diagnostics import Stopwatch
from errand_ros.params.descriptors import declare
from errand_ros.params.tracker_params import PARAMS, config_from
from errand_ros.quiet_input import INPUT_LOST, QuietInput
from errand_ros.runtime import drain_until_quiet, spin_node


class TrackerNode(Node):
    """One filter over every entity of /office, updated by each /observations message.

    ROS Parameters: see ``PARAMS`` (read-only), read once into ``config`` (TrackerNodeConfig).
    Subscribers: /office (transient local), /observations (rebuilt when it goes quiet while the
    clock runs, and the node ends with INPUT_LOST if that brings nothing: QuietInput),
    /robot/events (held and delivered objects), /robot/state (the same from the robot's own
    report, latched: a respawned tracker learns them at once), /plan (the robot's route, drawn
    in /beliefs/markers).
    Publishers: /beliefs (filtered, at the observation's stamp), /beliefs/smoothed (fixed-lag
    smoothed, stamped with the time ``lag`` updates back), /beliefs/markers (the filtered
    beliefs as a MarkerArray, every ``markers_period_s``), /diagnostics (node_reports).
    Services: /tracker/smoothed_at (errand_interfaces/SmoothedBeliefs): the smoothed belief at a
    past stamp given everything observed so far, within ``max(lag, lag_s / update_period_s)``
    updates (the policy's delayed backups).
    """

    def __init__(self, **kwargs):
        super().__init__("tracker", **kwargs)
        self.config = c = config_from(declare(self, PARAMS))
        self.tracker: Tracker | None = None
        self.waiting_for_office = 0
        self.observations_taken = 0  # every /observations message the callback got
        self.update_time = Stopwatch()  # wall time of the filter's updates
        self._pub = graph.publisher(self, "/beliefs")
        self._pub_smoothed = graph.publisher(self, "/beliefs/smoothed")
        self._pub_markers = graph.publisher(self, "/beliefs/markers")
        self.markers, self._markers_at = None, None  # BeliefMarkers, when last drawn (ns)
        graph.subscribe(self, "/office", self._on_office)
        self.observations = QuietInput(
            self, "/observations", self._on_observations, 50, c.resubscribe_after_s,
            on_lost=self._lost,
        )  # fmt: skip
        graph.subscribe(self, "/robot/events", self._on_event)
        self._robot, self._reported = None, False  # the latest /robot/state; taken in yet?
        graph.subscribe(self, "/robot/state", self._on_robot_state)
        self._plan = None  # the latest /plan: the route the markers draw
        graph.subscribe(self, "/plan", self._on_plan)
        self.create_service(SmoothedBeliefs, "/tracker/smoothed_at", self._on_smoothed_at)
        self.health = node_reports.tracker(self)
        self.get_logger().info(
            f"{c.filter_type} filter, {c.filter.particles_per_entity} particles per "
            f"entity, lag {c.filter.lag} ({c.kept_filter.lag} updates kept); waiting for /office"
        )

    def _on_plan(self, msg):
        self._plan = msg
        if self.markers is not None:
            self.markers.plan = msg

    def _on_office(self, msg: OfficeMap):
        regions, priors = tracking_models_from_msg(msg)
        c = self.config
        self.tracker = Tracker(
            regions, priors, c.filter_type, c.kept_filter, rng=np.random.default_rng(c.seed)
        )
        self.markers, self._markers_at = BeliefMarkers(msg), None
        self.markers.plan = self._plan
        self.get_logger().info(
            f"tracking {len(priors)} entities over {regions.size} regions of "
            f"'{msg.name}' ({self.tracker.filter.num_particles} particles each)"
        )
        if self._robot is not None:
            self._on_robot_state(self._robot)

    def _on_robot_state(self, msg):
        """What the robot holds and has handed over when this tracker starts, from its own report
        (once: afterwards the events say it, at their stamps)."""
        self._robot = msg
        if self.tracker is None or self._reported:
            return
        self._reported = True
        delivered = list(handovers(msg))  # those given back are in the office again
        if changed := self.tracker.robot_reported(list(msg.held), delivered):
            self.get_logger().info(f"from the robot's report: {', '.join(changed)} with the "
                                   "robot or its person")  # fmt: skip

    def _on_event(self, msg):
        """PICKED_UP: the object is with the robot; DELIVERED: with its person (thesis 7.5);
        PLACED: in the event's region; RETURNED: back in the office, where its prior says."""
        if self.tracker is None:
            return
        t = to_sec(msg.header.stamp)
        if msg.type == RobotEvent.PICKED_UP and self.tracker.picked_up(msg.object_id, t):
            self.get_logger().info(f"'{msg.object_id}' is with the robot")
        elif msg.type == RobotEvent.DELIVERED and self.tracker.delivered_to(msg.object_id, t):
            self.get_logger().info(f"'{msg.object_id}' is with '{msg.person_id}'")
        elif msg.type == RobotEvent.PLACED and self.tracker.placed(msg.object_id, msg.region, t):
            self.get_logger().info(f"'{msg.object_id}' was put down in '{msg.region}'")
        elif msg.type == RobotEvent.RETURNED and self.tracker.returned(msg.object_id, t):
            self.get_logger().info(f"'{msg.object_id}' is back in the office")

    def _lost(self, quiet_s: float):
        """No /observations through rebuilt readers: end, for a fresh DDS participant."""
        self.get_logger().error(
            f"no /observations for {quiet_s:.1f} s after {self.observations.rebuilt} rebuilt "
            f"subscriptions: ending with status {INPUT_LOST} to be started afresh"
        )
        raise SystemExit(INPUT_LOST)

    def drain(self, executor) -> None:
        """After the stop signal: process the observations still queued (a replay that ended
        just before the stop must not lose its last ones)."""
        drain_until_quiet(executor, lambda: self.observations_taken, quiet_s=0.3, limit_s=3.0)

    def _on_observations(self, msg: EntityObservations):
        self.observations_taken += 1
        if self.tracker is None:
            self.waiting_for_office += 1
            return
        try:
            with self.update_time:
                res = self.tracker.process(tracker_observation(msg))
        except ValueError as exc:
            self.get_logger().warn(str(exc))
            return
        if res is None:
            self.get_logger().warn(
                f"dropped an observation older than the last one "
                f"({self.tracker.stale_dropped} so far)"
            )
            return
        for w in res.warnings:
            self.get_logger().warn(w)
        tr, n = self.tracker, self.config.particle_subsample
        sub = tr.filter.subsample(n) if n > 0 else None
        beliefs = self._beliefs(msg.header.stamp, msg.header.stamp, 0, res.probabilities,
                                subsample=sub, last_seen=tr.last_seen)  # fmt: skip
        self._pub.publish(beliefs)
        lag = self.config.filter.lag  # /beliefs/smoothed's; the history kept may be longer
        sm = tr.smoothed(lag)
        if sm is not None:
            self._pub_smoothed.publish(self._beliefs(to_time(sm[0]), msg.header.stamp, lag, sm[1]))
        t, period = to_ns(msg.header.stamp), round(self.config.markers_period_s * 1e9)
        if self._markers_at is None or not 0 <= t - self._markers_at < period:  # or time went back
            self._markers_at = t
            self._pub_markers.publish(self.markers(beliefs))

    def _on_smoothed_at(self, request, response):
        tr, t = self.tracker, to_sec(request.stamp)
        at = tr.smoothed_at(t) if tr is not None else None
        response.found = at is not None
        if at is not None:  # stamped with the update in force at t, k updates back
            stamp, k = tr.update_in_force(t)
            response.beliefs = self._beliefs(
                to_time(stamp), to_time(tr.update_times[-1]), k, [at[e] for e in tr.ids]
            )
        return response

    def _beliefs(self, stamp, newest, lag: int, probabilities, **more):
        """The tracker's beliefs at ``stamp`` (``lag`` updates before ``newest``) as a
        BeliefArray, with what each entity is known to be with (held, delivered)."""
        tr = self.tracker
        return belief_array_msg(
            stamp=stamp, newest=newest, lag=lag, ids=tr.ids, names=tr.regions.names,
            probabilities=probabilities, held=tr.held, delivered=tr.delivered, **more,
        )  # fmt: skip


def main(args=None):
    raise SystemExit(spin_node(TrackerNode, args))


if __name__ == "__main__":
    main()
