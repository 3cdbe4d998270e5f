"""The belief family: BeliefArray from the tracker's filtered or smoothed beliefs, and back."""

from __future__ import annotations

import numpy as np
from builtin_interfaces.msg import Time
from errand_interfaces.msg import Belief, BeliefArray

from errand_ros.convert.stamps_frames import MAP_FRAME, to_time


def belief_array_msg(
    *,
    stamp: Time,
    newest: Time,
    lag: int,
    ids,
    names,
    probabilities,
    subsample=None,
    last_seen=None,
    held=None,
    delivered=None,
) -> BeliefArray:
    """Beliefs of every entity at ``stamp``, given the observations up to ``newest`` (``lag``
    updates later): probabilities (E, R); subsample = (xy (E, n, 2), region (E, n),
    weight (E, n)) or None; last_seen (E,) seconds, NaN = never; held, delivered (E,) bool."""
    msg = BeliefArray()
    msg.header.stamp = stamp
    msg.header.frame_id = MAP_FRAME
    msg.lag = int(lag)
    msg.observation_stamp = newest
    for e, eid in enumerate(ids):
        b = Belief()
        b.entity_id = eid
        p = np.asarray(probabilities[e], dtype=float)
        b.region_probabilities = p.tolist()
        b.most_likely_region_index = int(np.argmax(p))
        b.most_likely_region = names[b.most_likely_region_index]
        if subsample is not None:
            xy, reg, w = subsample
            b.particle_x = xy[e, :, 0].astype(np.float32).tolist()
            b.particle_y = xy[e, :, 1].astype(np.float32).tolist()
            b.particle_region = reg[e].astype(np.uint32).tolist()
            b.particle_weight = w[e].astype(np.float32).tolist()
        if last_seen is not None and np.isfinite(last_seen[e]):
            b.last_seen = to_time(float(last_seen[e]))
        b.held = bool(held[e]) if held is not None else False
        b.delivered = bool(delivered[e]) if delivered is not None else False
        msg.beliefs.append(b)
    return msg


def beliefs_dict(msg: BeliefArray) -> dict:
    """A BeliefArray as {entity: P(region)}."""
    return {b.entity_id: np.asarray(b.region_probabilities) for b in msg.beliefs}
