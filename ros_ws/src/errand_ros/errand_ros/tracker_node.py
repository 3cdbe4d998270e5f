"""tracker_node: where every person and object probably is (thesis 7.4)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from errand_interfaces.msg import EntityObservations, OfficeMap, RobotEvent
from errand_interfaces.srv import SmoothedBeliefs
from rclpy.node import Node

from errand.tracking import FILTER_TYPES, FilterConfig, Tracker
from errand_ros import graph, health_reports
from errand_ros.health import Stopwatch
from errand_ros.msg_beliefs import belief_array_msg
from errand_ros.msg_common import to_sec, to_time
from errand_ros.msg_observations import tracker_observation
from errand_ros.msg_office import tracking_models_from_msg
from errand_ros.params import Param, build, declare
from errand_ros.runtime import drain_until_quiet, spin_node

PARAMS = [
    Param(
        "filter_type",
        "region",
        "region (thesis 7.4) or bootstrap (the Fig. 7.5 baseline)",
        choices=FILTER_TYPES,
    ),
    *(Param.from_field(FilterConfig, f.name) for f in dataclasses.fields(FilterConfig)),
    Param(
        "lag_s",
        0.0,
        "region ancestry kept, sim s, for /tracker/smoothed_at (0 = lag updates only)",
        (0.0, 600.0),
    ),
    Param("update_period_s", 0.5, "the observations' period (lag_s in updates)", (0.01, 10.0)),
    Param("particle_subsample", 100, "particles per entity published in /beliefs", (0, 100_000)),
    Param("seed", 0, "seed of the filter's random draws", (0, 2**31 - 1)),
]


class TrackerNode(Node):
    """One filter over every entity of /office, updated by each /observations message.

    ROS Parameters: see ``PARAMS`` (read-only).
    Subscribers: /office (transient local), /observations, /robot/events (held and delivered
    objects).
    Publishers: /beliefs (filtered, at the observation's stamp), /beliefs/smoothed (fixed-lag
    smoothed, stamped with the time ``lag`` updates back), /diagnostics (health_reports).
    Services: /tracker/smoothed_at (errand_interfaces/SmoothedBeliefs): the smoothed belief at a
    past stamp given everything observed so far, within ``max(lag, lag_s / update_period_s)``
    updates (the policy's delayed backups).
    """

    def __init__(self, **kwargs):
        super().__init__("tracker", **kwargs)
        p = declare(self, PARAMS)
        self.config = build(FilterConfig, p)
        self.publish_lag = self.config.lag  # /beliefs/smoothed; the history may be longer
        keep = math.ceil(p["lag_s"] / p["update_period_s"] - 1e-9)
        self.config = dataclasses.replace(self.config, lag=min(1000, max(self.config.lag, keep)))
        self._p = p
        self.tracker: Tracker | None = None
        self.waiting_for_office = 0
        self.observations_taken = 0  # every /observations message the callback got
        self.update_time = Stopwatch()  # wall time of the filter's updates
        self._pub = graph.publisher(self, "/beliefs")
        self._pub_smoothed = graph.publisher(self, "/beliefs/smoothed")
        graph.subscribe(self, "/office", self._on_office)
        graph.subscribe(self, "/observations", self._on_observations, depth=50)
        graph.subscribe(self, "/robot/events", self._on_event)
        self.create_service(SmoothedBeliefs, "/tracker/smoothed_at", self._on_smoothed_at)
        self.health = health_reports.tracker(self)
        self.get_logger().info(
            f"{p['filter_type']} filter, {p['particles_per_entity']} particles per "
            f"entity, lag {p['lag']} ({self.config.lag} updates kept); waiting for /office"
        )

    def _on_office(self, msg: OfficeMap):
        regions, priors = tracking_models_from_msg(msg)
        self.tracker = Tracker(
            regions,
            priors,
            self._p["filter_type"],
            self.config,
            rng=np.random.default_rng(self._p["seed"]),
        )
        self.get_logger().info(
            f"tracking {len(priors)} entities over {regions.size} regions of "
            f"'{msg.name}' ({self.tracker.filter.num_particles} particles each)"
        )

    def _on_event(self, msg):
        """PICKED_UP: the object is with the robot; DELIVERED: with its person (thesis 7.5)."""
        if self.tracker is None:
            return
        t = to_sec(msg.header.stamp)
        if msg.type == RobotEvent.PICKED_UP and self.tracker.picked_up(msg.object_id, t):
            self.get_logger().info(f"'{msg.object_id}' is with the robot")
        elif msg.type == RobotEvent.DELIVERED and self.tracker.delivered_to(msg.object_id, t):
            self.get_logger().info(f"'{msg.object_id}' is with '{msg.person_id}'")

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
        tr, names = self.tracker, self.tracker.regions.names
        n = self._p["particle_subsample"]
        sub = tr.filter.subsample(n) if n > 0 else None
        self._pub.publish(
            belief_array_msg(
                stamp=msg.header.stamp,
                newest=msg.header.stamp,
                lag=0,
                ids=tr.ids,
                names=names,
                probabilities=res.probabilities,
                subsample=sub,
                last_seen=tr.last_seen,
                held=tr.held,
                delivered=tr.delivered,
            )
        )
        sm = tr.smoothed(self.publish_lag)
        if sm is not None:
            self._pub_smoothed.publish(
                belief_array_msg(
                    stamp=to_time(sm[0]),
                    newest=msg.header.stamp,
                    lag=self.publish_lag,
                    ids=tr.ids,
                    names=names,
                    probabilities=sm[1],
                    held=tr.held,
                    delivered=tr.delivered,
                )
            )

    def _on_smoothed_at(self, request, response):
        tr, t = self.tracker, to_sec(request.stamp)
        at = tr.smoothed_at(t) if tr is not None else None
        response.found = at is not None
        if at is not None:  # stamped with the update in force at t, k updates back
            stamp, k = tr.update_in_force(t)
            response.beliefs = belief_array_msg(
                stamp=to_time(stamp), newest=to_time(tr.update_times[-1]), lag=k, ids=tr.ids,
                names=tr.regions.names, probabilities=[at[e] for e in tr.ids], held=tr.held,
                delivered=tr.delivered,
            )  # fmt: skip
        return response


def main(args=None):
    raise SystemExit(spin_node(TrackerNode, args))


if __name__ == "__main__":
    main()
