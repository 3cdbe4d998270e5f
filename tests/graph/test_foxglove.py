"""./run.sh --foxglove: the graph live over the Foxglove WebSocket protocol, read by a client of
that protocol (websocket-client) and decoded by a reader we did not write (rosbags) from the
schemas the server advertised."""

import json
import socket
import struct
import time

import pytest
import websocket
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from errand_ros import graph

pytestmark = pytest.mark.graph


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def connect(port: int, timeout_s: float = 60.0) -> websocket.WebSocket:
    deadline = time.monotonic() + timeout_s
    while True:
        try:
            return websocket.create_connection(
                f"ws://127.0.0.1:{port}", subprotocols=["foxglove.sdk.v1"], timeout=5
            )
        except OSError:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.5)


def typestore_of(channels: dict):
    """A rosbags type store of every advertised ros2msg schema."""
    store = get_typestore(Stores.EMPTY)
    for ch in channels.values():
        store.register(get_types_from_msg(ch["schema"], ch["schemaName"]))
    return store


@pytest.mark.timeout(300)
def test_a_protocol_client_subscribes_and_decodes_markers_and_scans(run_sh, tmp_path):
    port = free_port()
    run = run_sh("--foxglove", str(port), "--rtf", "2", "--run-dir", str(tmp_path / "logs"))
    run.wait_for(r"started foxglove", 60.0)
    ws = connect(port, timeout_s=120.0)
    channels = {}
    # every graph topic, advertised as the node makes its channels
    expected = set(graph.TOPICS)
    deadline = time.monotonic() + 30.0
    while not expected <= set(channels) and time.monotonic() < deadline:
        try:
            msg = json.loads(ws.recv())
        except websocket.WebSocketTimeoutException:  # a quiet moment of a loaded machine
            continue
        if msg.get("op") == "advertise":
            channels.update({c["topic"]: c for c in msg["channels"]})
    assert set(channels) == expected
    for topic in ("/beliefs/markers", "/scan"):
        assert channels[topic]["encoding"] == "cdr"
        assert channels[topic]["schemaEncoding"] == "ros2msg"
    store = typestore_of(channels)
    # /map and /tf_static were published once, before this client came: a latched topic's last
    # message is sent again on subscribe
    wanted = {1: "/beliefs/markers", 2: "/scan", 3: "/map", 4: "/tf_static"}
    ws.send(json.dumps({"op": "subscribe", "subscriptions": [
        {"id": i, "channelId": channels[t]["id"]} for i, t in wanted.items()]}))  # fmt: skip
    got = {t: [] for t in wanted.values()}
    deadline = time.monotonic() + 30.0
    while time.monotonic() < deadline and (len(got["/scan"]) < 10 or not all(got.values())):
        try:
            frame = ws.recv()
        except websocket.WebSocketTimeoutException:
            continue
        if isinstance(frame, str) or frame[0] != 0x01:  # status, more adverts; not message data
            continue
        sub, _log_ns = struct.unpack_from("<IQ", frame, 1)
        topic = wanted[sub]
        got[topic].append(store.deserialize_cdr(frame[13:], channels[topic]["schemaName"]))
    ws.close()
    assert len(got["/scan"]) >= 10 and all(got.values()), {t: len(v) for t, v in got.items()}
    assert got["/map"][0].info.width > 0 and got["/map"][0].header.frame_id == "map"
    frames = {(t.header.frame_id, t.child_frame_id) for t in got["/tf_static"][0].transforms}
    assert ("base_link", "laser_link") in frames, frames
    assert all(s.header.frame_id == "laser_link" and len(s.ranges) > 0 for s in got["/scan"])
    markers = got["/beliefs/markers"][-1].markers
    # every marker named, but the DELETEALL a tracker's first array begins with (action 3)
    assert markers and all(m.header.frame_id == "map" and (m.ns or m.action == 3) for m in markers)
    assert {"regions", "particles", "label"} <= {m.ns for m in markers}
    log = (tmp_path / "logs" / "foxglove.log").read_text()
    assert f"topics to Foxglove on ws://127.0.0.1:{port}" in log


def test_a_port_in_use_is_refused_by_run_sh_and_by_the_node_naming_it(run_sh, tmp_path):
    import rclpy
    from rclpy.parameter import Parameter

    from errand_ros.nodes.foxglove_node import FoxgloveNode
    from errand_ros.params.descriptors import ParameterError

    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        run = run_sh("--foxglove", str(port), "--run-dir", str(tmp_path / "logs"))
        assert run.proc.wait(timeout=60) == 2
        assert f"port {port} on 127.0.0.1 is in use" in run.output(), run.output()
        # the node itself, started another way (a race run.sh's check cannot see)
        ctx = rclpy.Context()
        rclpy.init(context=ctx)
        try:
            with pytest.raises(ParameterError, match=f"parameter 'port' = {port}: .*in use"):
                FoxgloveNode(context=ctx, parameter_overrides=[Parameter("port", value=port)])
        finally:
            rclpy.try_shutdown(context=ctx)
