"""``./errand bag`` and ``./errand rerun``: record, inspect, recover and play bags; a bag to a
Rerun recording.

errand bag record BAG [--topics T ...] [--chunk-kib N]   record the graph (Ctrl-C finalises)
errand bag info BAG                                       topics, counts, duration, problems
errand bag recover BAG [--out DIR]                        a cut-off recording -> a valid bag
errand bag play BAG [--rate X] [--start S] [--topics T ...] [--loop]
errand bag markers BAG [--at S] [-o FILE.png]             the bag's markers at sim s S, drawn
errand rerun BAG [-o FILE.rrd]                            a bag -> a Rerun recording
"""

from __future__ import annotations

import sys

from errand.bags import BagError, bag_info, recover


def decode(type_name: str, data: bytes):
    """A bag's serialised message of ``pkg/msg/Type`` as its Python message."""
    from rclpy.serialization import deserialize_message

    from errand_ros.graph import message_class

    return deserialize_message(data, message_class(type_name))


def _spin(node_class, params: dict) -> int:
    """Run ``node_class`` in this process with ``params`` as its ROS parameters, until Ctrl-C
    (or the node stops); its exit status."""
    from errand_ros.runtime import spin_node

    args = ["--ros-args"]
    for k, v in params.items():
        if isinstance(v, list):
            v = "[" + ",".join(f"'{x}'" for x in v) + "]"
        elif isinstance(v, bool):
            v = "true" if v else "false"
        args += ["-p", f"{k}:={v}"]
    return spin_node(node_class, args)


def _with_messages(verb: str, bag):
    """The BagInfo of ``bag``, or None when it holds no messages (then ``errand VERB`` has said
    why on stderr)."""
    info = bag_info(bag)
    if not info.topics:
        print(f"errand {verb}: {'; '.join(info.problems) or 'no messages'}", file=sys.stderr)
        return None
    return info


def cmd_info(a) -> int:
    info = bag_info(a.bag)
    print(f"bag:       {info.path}")
    if info.mcap:
        print(f"file:      {info.mcap.name} ({info.mcap.stat().st_size / 1e6:.2f} MB)")
    print(f"duration:  {info.duration_s:.3f} s   messages: {info.message_count}")
    if info.topics:
        width = max(len(t) for t in info.topics)
        counted = any(t.lost is not None for t in info.topics.values())
        print(
            f"  {'topic':<{width}}  {'messages':>8}  " + ("    lost  " if counted else "") + "type"
        )
        for t in sorted(info.topics.values(), key=lambda t: t.name):
            lost = (f"{t.lost:>8}  " if t.lost is not None else f"{'?':>8}  ") if counted else ""
            print(f"  {t.name:<{width}}  {t.count:>8}  {lost}{t.type}")
    for p in info.problems:
        print(f"problem:   {p}")
    return 0 if info.ok else 1


def cmd_recover(a) -> int:
    try:
        dst, n, stop = recover(a.bag, a.out)
    except BagError as exc:
        print(f"errand bag recover: {exc}", file=sys.stderr)
        return 1
    print(
        f"recovered {n} complete messages into {dst}"
        + (f" (the scan stopped at: {stop})" if stop else "")
    )
    return 0


def cmd_record(a) -> int:
    from errand_ros.nodes.recorder_node import RecorderNode

    params = {
        "bag": a.bag,
        "topics": a.topics or ["graph"],
        "chunk_size_kib": a.chunk_kib,
        "use_sim_time": True,
    }
    return _spin(RecorderNode, params)


def cmd_play(a) -> int:
    if _with_messages("bag play", a.bag) is None:
        return 1
    from errand_ros.nodes.player_node import PlayerNode

    params = {
        "bag": a.bag,
        "rate": float(a.rate),
        "start_offset_s": float(a.start),
        "topics": a.topics or ["all"],
        "loop": a.loop,
    }
    if a.stats:
        params["stats_file"] = a.stats
    return _spin(PlayerNode, params)


def cmd_rerun(a) -> int:
    """Offline conversion: every loggable topic of the bag, at its recorded log time."""

    from errand.bags import iter_messages
    from errand_ros.rerun_bridge.blueprint import blueprint, office_bounds
    from errand_ros.rerun_bridge.topic_logger import LOGGED, RerunLogger, recording

    info = _with_messages("rerun", a.bag)
    if info is None:
        return 1
    out = a.output or str(info.path.parent / f"{info.path.name}.rrd")
    ids, bounds = [], None
    try:
        for _, ty, data, _, _ in iter_messages(a.bag, {"/office"}):
            office = decode(ty, data)
            ids, bounds = [e.id for e in office.entities], office_bounds(office)
            break
        rec = recording()
        rec.save(out, default_blueprint=blueprint(ids, bounds))
        logger = RerunLogger(rec)
        for topic, ty, data, log_ns, _ in iter_messages(a.bag, set(LOGGED)):
            logger.log(topic, decode(ty, data), log_ns * 1e-9)
        rec.flush()
        rec.disconnect()  # writes the .rrd footer
    except BagError as exc:
        print(f"errand rerun: {exc}", file=sys.stderr)
        return 1
    print(f"wrote {out}: {sum(logger.counts.values())} messages {logger.counts}")
    return 0


def cmd_markers(a) -> int:
    """The markers on screen at sim second ``--at`` (default: the bag's end), over /map."""
    from errand.bags import iter_messages
    from errand_ros.command_line.marker_png import MARKER_TOPICS, draw

    info = _with_messages("bag markers", a.bag)
    if info is None:
        return 1
    out = a.output or str(info.path.parent / f"{info.path.name}-markers.png")
    arrays, grid, t = [], None, 0.0
    try:
        for topic, ty, data, log_ns, _ in iter_messages(a.bag, {*MARKER_TOPICS, "/map"}):
            if a.at is not None and log_ns * 1e-9 > a.at:
                break
            if topic == "/map":
                grid = decode(ty, data)
            else:
                arrays.append((topic, decode(ty, data)))
                t = log_ns * 1e-9
    except BagError as exc:
        print(f"errand bag markers: {exc}", file=sys.stderr)
        return 1
    if not arrays:
        print(f"errand bag markers: no {' or '.join(MARKER_TOPICS)} in {a.bag}"
              + (f" by {a.at:g} s" if a.at is not None else ""), file=sys.stderr)  # fmt: skip
        return 1
    n = draw(out, arrays, grid, f"{info.path.name}: markers at {t:.1f} s")
    print(f"wrote {out}: {n} markers at {t:.1f} s (of {len(arrays)} arrays)")
    return 0


def add_parsers(sub, formatter) -> None:
    """``bag record|info|recover|play|markers`` and ``rerun`` under the ``errand`` parser."""
    bag = sub.add_parser(
        "bag", help="record, inspect, recover and play bags", formatter_class=formatter
    ).add_subparsers(dest="verb", required=True)
    p = bag.add_parser("info", help="topics, counts, duration and problems of a bag",
                       formatter_class=formatter)  # fmt: skip
    p.add_argument("bag", help="a bag directory (or its .mcap file)")
    p.set_defaults(fn=cmd_info)
    p = bag.add_parser("recover", help="make a cut-off recording a valid bag",
                       formatter_class=formatter)  # fmt: skip
    p.add_argument("bag", help="the cut-off bag directory")
    p.add_argument("--out", help="directory of the recovered bag (default: BAG_recovered)")
    p.set_defaults(fn=cmd_recover)
    p = bag.add_parser("record", help="record the graph's topics", formatter_class=formatter)
    p.add_argument("bag", help="the bag directory to create")
    p.add_argument(
        "--topics",
        nargs="+",
        help="'graph' (every graph topic; the default), 'all', or topic names",
    )
    p.add_argument("--chunk-kib", type=int, default=64,
                   help="MCAP chunk size, KiB (what a crash can lose)")  # fmt: skip
    p.set_defaults(fn=cmd_record)
    p = bag.add_parser("play", help="replay a bag with its recorded timing",
                       formatter_class=formatter)  # fmt: skip
    p.add_argument("bag", help="the bag directory")
    p.add_argument("--rate", type=float, default=1.0, help="playback speed, x recorded time")
    p.add_argument("--start", type=float, default=0.0, help="start offset, recorded seconds")
    p.add_argument("--topics", nargs="+", help="play only these topics (default: all)")
    p.add_argument("--loop", action="store_true", help="start again at the end")
    p.add_argument("--stats", help="write playback timing statistics (JSON) here")
    p.set_defaults(fn=cmd_play)
    p = bag.add_parser("markers", help="draw the bag's marker arrays (the map beneath) to a PNG",
                       formatter_class=formatter)  # fmt: skip
    p.add_argument("bag", help="the bag directory")
    p.add_argument("--at", type=float, help="sim s: the markers on screen then (default: the end)")
    p.add_argument("-o", "--output", help="the PNG to write (default: BAG-markers.png)")
    p.set_defaults(fn=cmd_markers)
    p = sub.add_parser("rerun", help="convert a bag to a Rerun recording (.rrd)",
                       formatter_class=formatter)  # fmt: skip
    p.add_argument("bag", help="the bag directory")
    p.add_argument("-o", "--output", help="the .rrd to write (default: BAG.rrd beside the bag)")
    p.set_defaults(fn=cmd_rerun)
