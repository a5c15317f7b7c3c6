"""POST /v1/commands through the client on a live `simrip demo --lock-step`.

In lock-step time passes only while the scene's script plays or the robot carries a command
out, so every answer here is the same on an idle machine and a loaded one.
"""

from __future__ import annotations

import time
from pathlib import Path

from simrip_client import SimRipError
from simrip_servers import Server, poll
from client_cases import ServerCase


class CommandTests(ServerCase):
    """Commands on a lock-step demo that records until it is stopped."""

    @classmethod
    def start_server(cls, folder: Path) -> Server:
        return Server("demo", "--lock-step", "--db", str(folder / "demo.db"))

    def first_object(self) -> str:
        """An object the live model holds, once the scene's script has shown it one."""

        def probe() -> str | None:
            present = [
                o["id"] for o in self.client.objects("latest")["objects"] if o["status"] != "gone"
            ]
            return present[0] if present else None

        return poll(probe, 60, "the demo's model to see an object")

    def test_the_health_says_time_is_lock_step(self) -> None:
        self.assertEqual(self.client.health()["clock"], "lock_step")

    def test_touch_is_carried_out_and_its_tick_is_committed(self) -> None:
        object_id = self.first_object()
        outcome = self.client.command("touch", object_id)
        self.assertEqual((outcome["action"], outcome["object"]), ("touch", object_id))
        self.assertIn(outcome["outcome"], {"succeeded", "failed"})
        self.assertLess(outcome["t_start"], outcome["t_end"])
        poll(
            lambda: True if self.client.health()["t_latest"] >= outcome["tick"] * 0.01 - 1e-9 else None,
            30,
            "the touch's tick to be committed",
        )

    def test_a_wait_lets_exactly_its_time_pass_and_then_time_stands_still(self) -> None:
        self.first_object()
        outcome = self.client.command("wait", seconds=0.5)
        self.assertEqual(outcome["outcome"], "succeeded")
        self.assertAlmostEqual(outcome["t_end"] - outcome["t_start"], 0.5, delta=0.011)
        end = outcome["tick"] * 0.01
        poll(lambda: True if abs(self.client.health()["t_latest"] - end) < 1e-9 else None, 30, "the wait's end")
        time.sleep(0.3)
        self.assertAlmostEqual(self.client.health()["t_latest"], end, delta=1e-9)

    def test_a_stop_with_nothing_to_stop_succeeds(self) -> None:
        self.first_object()
        self.assertEqual(self.client.command("stop")["outcome"], "succeeded")

    def test_malformed_commands_are_bad_requests(self) -> None:
        object_id = self.first_object()
        for action, kwargs in [
            ("juggle", {"object_id": object_id}),
            ("touch", {}),
            ("put", {"object_id": object_id}),
            ("lift", {"object_id": object_id, "height": 0.5}),
            ("point_at", {"object_id": object_id, "point": (0, 0, 0)}),
            ("wait", {"seconds": 0}),
            ("wait", {"seconds": 601}),
        ]:
            with self.subTest(action=action, **kwargs), self.assertRaises(SimRipError) as caught:
                self.client.command(action, **kwargs)
            self.assertEqual((caught.exception.status, caught.exception.code), (400, "bad_request"))

    def test_placements_reach_the_robot_and_bad_ones_are_refused_first(self) -> None:
        object_id = self.first_object()
        with self.assertRaises(SimRipError) as same:
            self.client.command("put", between=(object_id, object_id))
        self.assertEqual((same.exception.status, same.exception.code), (400, "bad_request"))
        with self.assertRaises(SimRipError) as sides:
            self.client.command("put", on=object_id, viewer="robot")
        self.assertEqual((sides.exception.status, sides.exception.code), (400, "bad_request"))
        # Well formed, but the robot holds nothing: the robot's own refusal.
        with self.assertRaises(SimRipError) as empty:
            self.client.command("put", left_of=object_id, viewer="robot")
        self.assertEqual((empty.exception.status, empty.exception.code), (409, "not_holding"))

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


class RecordingEndTests(ServerCase):
    """Commands on a lock-step demo whose recording stops after two seconds of episode."""

    @classmethod
    def start_server(cls, folder: Path) -> Server:
        return Server("demo", "--lock-step", "--seconds", "2", "--db", str(folder / "demo.db"))

    def test_a_command_the_recording_ends_during_and_every_later_one_are_robot_stopped(self) -> None:
        with self.assertRaises(SimRipError) as caught:
            self.client.command("wait", seconds=30)
        self.assertEqual((caught.exception.status, caught.exception.code), (409, "robot_stopped"))
        poll(lambda: True if not self.client.health()["recording"] else None, 60, "the demo to stop recording")
        with self.assertRaises(SimRipError) as caught:
            self.client.command("wait", seconds=1)
        self.assertEqual((caught.exception.status, caught.exception.code), (409, "robot_stopped"))
