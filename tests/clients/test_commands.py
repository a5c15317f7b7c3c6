"""POST /v1/commands through the client on a live `simrip demo`."""

from __future__ import annotations

from pathlib import Path

from simrip_client import SimRipError
from simrip_servers import Server, poll
from client_cases import ServerCase


class CommandTests(ServerCase):
    """POST /v1/commands on a live `simrip demo`."""

    @classmethod
    def start_server(cls, folder: Path) -> Server:
        return Server("demo", "--seconds", "3", "--db", str(folder / "demo.db"))

    def first_object(self) -> str:
        """An object the live model holds, once it has seen one."""

        def probe() -> str | None:
            present = [
                o["id"] for o in self.client.objects("latest")["objects"] if o["status"] != "gone"
            ]
            return present[0] if present else None

        return poll(probe, 60, "the demo's model to see an object")

    def wait_until_recording_ends(self) -> None:
        """Poll health until the demo has stopped recording."""
        poll(
            lambda: True if not self.client.health()["recording"] else None,
            60,
            "the demo to stop recording",
        )

    def test_touch_is_carried_out_or_refused_as_documented(self) -> None:
        object_id = self.first_object()
        try:
            outcome = self.client.command("touch", object_id)
        except SimRipError as error:
            self.assertEqual(error.status, 409, error)
            self.assertIn(error.code, {"robot_busy", "robot_stopped"})
            return
        self.assertEqual((outcome["action"], outcome["object"]), ("touch", object_id))
        self.assertIn(outcome["outcome"], {"succeeded", "failed"})
        self.assertLessEqual(outcome["t_start"], outcome["t_end"])

    def test_commands_after_the_recording_ended_are_robot_stopped(self) -> None:
        object_id = self.first_object()
        self.wait_until_recording_ends()
        with self.assertRaises(SimRipError) as caught:
            self.client.command("weigh", object_id)
        self.assertEqual((caught.exception.status, caught.exception.code), (409, "robot_stopped"))

    def test_malformed_commands_are_bad_requests(self) -> None:
        object_id = self.first_object()
        for action, kwargs in [
            ("juggle", {"object_id": object_id}),
            ("touch", {}),
            ("put", {"object_id": object_id}),
            ("lift", {"object_id": object_id, "height": 0.5}),
            ("point_at", {"object_id": object_id, "point": (0, 0, 0)}),
        ]:
            with self.subTest(action=action, **kwargs), self.assertRaises(SimRipError) as caught:
                self.client.command(action, **kwargs)
            self.assertEqual((caught.exception.status, caught.exception.code), (400, "bad_request"))

    def test_an_unknown_object_is_refused(self) -> None:
        self.first_object()
        with self.assertRaises(SimRipError) as caught:
            self.client.command("touch", "o999")
        self.assertEqual((caught.exception.status, caught.exception.code), (404, "unknown_object"))

    def test_the_live_episode_is_served_while_recording(self) -> None:
        self.first_object()
        health = self.client.health()
        self.assertEqual(health["episodes"], 1)
        self.assertGreater(health["t_latest"], 0)
