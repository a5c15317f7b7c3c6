"""Failures become SimRipError with the API's status and code, or a clear one of the client's own."""

from __future__ import annotations

import http.server
import math
import socket
import threading
from typing import Any

from simrip_client import SimRipClient, SimRipError
from client_cases import SECONDS, RecordedEpisodeCase


class ErrorTests(RecordedEpisodeCase):
    """API errors, and failures outside the API, as SimRipError."""

    def test_unknown_object(self) -> None:
        self.assertError(404, "unknown_object", self.client.object, "o999", 2)
        self.assertError(404, "unknown_object", self.client.object, "ball", 2)
        self.assertError(404, "unknown_object", self.client.track, "o999")
        self.assertError(404, "unknown_object", self.client.events, object_id="o999")
        self.assertError(
            404,
            "unknown_object",
            self.client.simulate,
            1,
            3,
            changes=[{"action": "remove", "object": "o999"}],
        )

    def test_an_object_before_it_appeared_is_not_yet_seen(self) -> None:
        object_id = self.present_ids("latest")[0]
        self.assertError(404, "not_yet_seen", self.client.object, object_id, 0)

    def test_times_outside_the_episode(self) -> None:
        error = self.assertError(416, "after_latest", self.client.objects, SECONDS + 5)
        self.assertIn("4.00", error.message)
        self.assertError(416, "after_latest", self.client.world, SECONDS + 0.5)
        self.assertError(416, "before_history", self.client.objects, -1)

    def test_bad_parameters(self) -> None:
        self.assertError(400, "bad_request", self.client.objects, "soon")
        self.assertError(400, "bad_request", self.client.relations, "sideways", 3, viewer="user")
        self.assertError(400, "bad_request", self.client.events, type_="exploded")
        self.assertError(400, "bad_request", self.client.track, "o1", from_=3, to=2)
        self.assertError(400, "bad_request", self.client.track, "o1", step=0)
        self.assertError(400, "bad_request", self.client.render, 3, width=5)
        self.assertError(400, "bad_request", self.client.simulate, 31, 3)

    def test_unknown_episode(self) -> None:
        self.assertError(404, "unknown_episode", self.client.health, episode="no-such-episode")
        self.assertError(404, "unknown_episode", self.client.objects, 1, episode="no-such-episode")

    def test_commands_on_a_server_without_a_robot_are_not_found(self) -> None:
        object_id = self.present_ids("latest")[0]
        self.assertError(404, "not_found", self.client.command, "touch", object_id)

    def test_values_the_client_refuses_before_asking(self) -> None:
        with self.assertRaises(ValueError):
            self.client.objects(math.nan)
        with self.assertRaises(ValueError):
            self.client.render(eye=(0, 0), look=(0, 0, 0))
        with self.assertRaises(TypeError):
            self.client.objects(True)

    def test_connection_refused(self) -> None:
        with socket.socket() as bound:
            bound.bind(("127.0.0.1", 0))  # bound and not listening: connections are refused
            client = SimRipClient(f"http://127.0.0.1:{bound.getsockname()[1]}", timeout=5)
            with self.assertRaises(SimRipError) as caught:
                client.health()
        self.assertEqual(
            (caught.exception.status, caught.exception.code), (None, "connection_failed")
        )

    def test_a_server_that_never_answers_times_out(self) -> None:
        with socket.socket() as silent:
            silent.bind(("127.0.0.1", 0))
            silent.listen()
            client = SimRipClient(f"http://127.0.0.1:{silent.getsockname()[1]}", timeout=0.5)
            with self.assertRaises(SimRipError) as caught:
                client.health()
        self.assertEqual((caught.exception.status, caught.exception.code), (None, "timeout"))

    def test_answers_that_are_not_the_api_json(self) -> None:
        with PlainTextServer() as url:
            client = SimRipClient(url, timeout=5)
            with self.assertRaises(SimRipError) as ok_but_text:
                client.health()
            with self.assertRaises(SimRipError) as error_but_text:
                client.episodes()
        self.assertEqual(
            (ok_but_text.exception.status, ok_but_text.exception.code), (200, "invalid_response")
        )
        self.assertEqual(
            (error_but_text.exception.status, error_but_text.exception.code),
            (502, "invalid_response"),
        )


class PlainTextServer:
    """A local HTTP server answering text: 200 on /v1/health, 502 elsewhere; its URL on entry."""

    class Handler(http.server.BaseHTTPRequestHandler):
        """Plain text, never JSON."""

        def do_GET(self) -> None:  # noqa: N802 (the stdlib's name)
            status = 200 if self.path.startswith("/v1/health") else 502
            body = b"not json"
            self.send_response(status)
            self.send_header("Content-Type", "text/plain")
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, *args: Any) -> None:
            """Quiet."""

    def __enter__(self) -> str:
        self.server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), self.Handler)
        self.thread = threading.Thread(target=self.server.serve_forever, daemon=True)
        self.thread.start()
        return f"http://127.0.0.1:{self.server.server_address[1]}"

    def __exit__(self, *exc: object) -> None:
        self.server.shutdown()
        self.server.server_close()
        self.thread.join()
