"""What foxglove_node's server calls back: a subscribe to a latched topic."""

from __future__ import annotations

import foxglove


class Latched(foxglove.websocket.ServerListener):
    """On a client's subscribe (called on the server's thread), ``resend(topic)``: the topic's
    last latched message again, as a transient-local reader would get it on joining."""

    def __init__(self, resend):
        self.resend = resend

    def on_subscribe(self, client, channel) -> None:
        self.resend(channel.topic)
