"""Requests the task queue refuses, and the words its reason must contain: one table for
errand.tasks' core tests and task_queue_node's service tests. Each is made to a queue that knows
the objects mug and book and the people alice and dave, where 'book' already has task 1 open."""

import math

#: (object_id, person_id, priority, reason)
BAD_REQUESTS = [
    ("teapot", "alice", 1.0, "unknown object 'teapot'"),
    ("mug", "zed", 1.0, "unknown person 'zed'"),
    ("", "alice", 1.0, "must not be empty"),
    ("mug", "", 1.0, "must not be empty"),
    ("mug", "alice", 0.0, "priority must be a finite number > 0, got 0.0"),
    ("mug", "alice", -2.0, "priority must be a finite number > 0, got -2.0"),
    ("mug", "alice", math.inf, "priority must be a finite number > 0, got inf"),
    ("mug", "alice", math.nan, "priority must be a finite number > 0, got nan"),
    ("book", "dave", 1.0, "'book' already has an open task (1)"),
]
