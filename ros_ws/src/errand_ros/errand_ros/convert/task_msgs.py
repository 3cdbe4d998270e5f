"""The task family: TaskQueue from errand.tasks' queue, and the policy's TaskViews from it."""

from __future__ import annotations

from builtin_interfaces.msg import Time
from errand_interfaces.msg import Task as TaskMsg, TaskQueue as TaskQueueMsg

from errand_ros.convert.stamps_frames import MAP_FRAME, to_time


def task_queue_msg(tasks, stamp: Time) -> TaskQueueMsg:
    """errand.tasks tasks (in order of acceptance) -> TaskQueue; times of 0 stay unset."""
    msg = TaskQueueMsg()
    msg.header.stamp = stamp
    msg.header.frame_id = MAP_FRAME
    msg.tasks = [
        TaskMsg(
            id=int(t.id),
            object_id=t.object_id,
            person_id=t.person_id,
            priority=float(t.priority),
            status=int(t.status),
            created=to_time(t.created_s),
            picked_up=to_time(t.picked_up_s),
            finished=to_time(t.finished_s),
            reason=t.reason,
        )
        for t in tasks
    ]
    return msg


def task_views(msg: TaskQueueMsg):
    """The open tasks of a TaskQueue as errand.policy TaskViews."""
    from errand.policy import TaskView
    from errand.tasks import OPEN, PICKED_UP

    return tuple(
        TaskView(int(t.id), t.object_id, t.person_id, float(t.priority), t.status == PICKED_UP)
        for t in msg.tasks
        if t.status in OPEN
    )
