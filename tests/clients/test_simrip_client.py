"""Tests of clients/python/simrip_client.py against real simrip servers.

Each class starts its own server over episodes it records (or a live demo, or an ingesting
server) and checks each client method's answer against what the API documents.
"""

from __future__ import annotations

import http.server
import importlib.util
import math
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import unittest
import zlib
from pathlib import Path
from typing import Any

import simrip_client
from simrip_client import SimRipClient, SimRipError, listening_url
from simrip_servers import SIMRIP, Server, poll, record

STATUSES = {"visible", "out_of_view", "occluded", "gone"}
OBJECT_FIELDS = {
    "id",
    "shape",
    "color",
    "size",
    "mass",
    "position",
    "velocity",
    "status",
    "last_seen",
    "weight",
}
EPISODE_FIELDS = {
    "id",
    "scenario",
    "seed",
    "started_at",
    "dt",
    "t_first",
    "t_latest",
    "tick_latest",
    "recording",
    "finished",
    "object_count",
    "size_bytes",
    "scene_file",
}
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
SECONDS = 4.0
DT = 0.01


def png_size(image: bytes) -> tuple[int, int]:
    """Width and height from a PNG's IHDR chunk, which must come first."""
    assert image[:8] == PNG_SIGNATURE, image[:8]
    length, kind = struct.unpack(">I4s", image[8:16])
    assert kind == b"IHDR" and length == 13, (kind, length)
    return struct.unpack(">II", image[16:24])


def grey_png(width: int, height: int) -> bytes:
    """A uniform grey RGB PNG, for frames to ingest."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        return (
            struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
        )

    rows = b"".join(b"\x00" + b"\x40\x40\x40" * width for _ in range(height))
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (
        PNG_SIGNATURE
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", zlib.compress(rows))
        + chunk(b"IEND", b"")
    )


class RecordedEpisodeCase(unittest.TestCase):
    """A class-wide server over one short glance_and_drag episode."""

    folder: tempfile.TemporaryDirectory[str]
    server: Server
    client: SimRipClient

    @classmethod
    def setUpClass(cls) -> None:
        cls.folder = tempfile.TemporaryDirectory(prefix="simrip-client-test-")
        episode = record("glance_and_drag", Path(cls.folder.name) / "glance.db", SECONDS)
        cls.server = Server("serve", "--db", str(episode))
        cls.client = cls.server.client

    @classmethod
    def tearDownClass(cls) -> None:
        cls.server.stop()
        cls.folder.cleanup()

    def assertError(
        self, status: int, code: str, call: Any, *args: Any, **kwargs: Any
    ) -> SimRipError:
        """call(*args, **kwargs) raises SimRipError with this status and code; the error."""
        with self.assertRaises(SimRipError) as caught:
            call(*args, **kwargs)
        self.assertEqual(
            (caught.exception.status, caught.exception.code), (status, code), caught.exception
        )
        self.assertTrue(caught.exception.message)
        return caught.exception

    def present_ids(self, t: float) -> list[str]:
        """The ids of the objects not gone at t."""
        return [o["id"] for o in self.client.objects(t)["objects"] if o["status"] != "gone"]


class QueryTests(RecordedEpisodeCase):
    """Every read endpoint's answer over a recorded episode."""

    def test_health_describes_the_only_episode(self) -> None:
        health = self.client.health()
        listing = self.client.episodes()
        self.assertEqual(health["status"], "ok")
        self.assertEqual(health["episodes"], 1)
        self.assertFalse(health["recording"])
        self.assertEqual(health["episode"], listing["default"])
        self.assertAlmostEqual(health["t_latest"], SECONDS)

    def test_episodes_lists_the_recording(self) -> None:
        listing = self.client.episodes()
        (episode,) = listing["episodes"]
        self.assertLessEqual(EPISODE_FIELDS, set(episode))
        self.assertEqual(episode["id"], listing["default"])
        self.assertEqual(episode["scenario"], "glance_and_drag")
        self.assertIsNone(episode["scene_file"])
        self.assertEqual(episode["t_first"], 0)
        self.assertAlmostEqual(episode["t_latest"], SECONDS)
        self.assertEqual(episode["tick_latest"], round(SECONDS / episode["dt"]))
        self.assertTrue(episode["finished"])
        self.assertEqual(episode["object_count"], len(self.client.objects("latest")["objects"]))

    def test_objects_have_the_documented_fields(self) -> None:
        answer = self.client.objects(3)
        self.assertEqual((answer["t"], answer["tick"]), (3.0, 300))
        self.assertTrue(answer["objects"])
        for item in answer["objects"]:
            self.assertLessEqual(OBJECT_FIELDS, set(item))
            self.assertRegex(item["id"], r"^o[0-9]+$")
            self.assertIn(item["shape"], {"ball", "block"})
            self.assertIn(item["status"], STATUSES)
            self.assertEqual(len(item["position"]), 3)
            self.assertEqual(len(item["color"]["rgb"]), 3)
            self.assertIn("radius" if item["shape"] == "ball" else "x", item["size"])

    def test_a_time_between_ticks_answers_the_tick_before(self) -> None:
        answer = self.client.objects(2.005)
        self.assertEqual((answer["t"], answer["tick"]), (2.0, 200))
        self.assertEqual(self.client.objects(2)["objects"], answer["objects"])

    def test_latest_is_the_last_tick(self) -> None:
        latest = self.client.objects("latest")
        self.assertAlmostEqual(latest["t"], SECONDS)
        self.assertEqual(latest, self.client.objects(SECONDS))

    def test_object_at_t_equals_its_entry_in_objects_at_t(self) -> None:
        for t in (2.0, 3.5):
            everything = self.client.objects(t)
            for entry in everything["objects"]:
                one = self.client.object(entry["id"], t)
                self.assertEqual(
                    (one.pop("t"), one.pop("tick")), (everything["t"], everything["tick"])
                )
                self.assertEqual(one, entry)

    def test_world_holds_objects_robot_and_user(self) -> None:
        world = self.client.world(3)
        self.assertEqual((world["t"], world["tick"]), (3.0, 300))
        self.assertEqual(world["objects"], self.client.objects(3)["objects"])
        robot = world["robot"]
        self.assertEqual(len(robot["joints"]), 7)
        self.assertEqual(len(robot["forces"]), 7)
        self.assertTrue(-0.1 <= robot["gripper"] <= 1.1, robot["gripper"])
        self.assertEqual(len(robot["head_pose"]["position"]), 3)
        quaternion = robot["head_pose"]["quaternion"]
        self.assertAlmostEqual(math.fsum(q * q for q in quaternion), 1.0, places=5)
        self.assertIn("holding", robot)
        self.assertEqual(len(world["user"]["head"]), 3)

    def test_world_track_replays_world_at_each_step(self) -> None:
        replay = self.client.world_track(from_=2, to=3, step=0.5)
        self.assertEqual((replay["from"], replay["to"], replay["step"]), (2.0, 3.0, 0.5))
        self.assertEqual([state["t"] for state in replay["states"]], [2.0, 2.5, 3.0])
        for state in replay["states"]:
            self.assertEqual(state, self.client.world(state["t"]))

    def test_track_samples_start_at_from_and_are_spaced_by_step(self) -> None:
        object_id = self.present_ids(2)[0]
        track = self.client.track(object_id, from_=2, to=3, step=0.25)
        self.assertEqual(track["id"], object_id)
        times = [sample["t"] for sample in track["samples"]]
        self.assertEqual(times, [2.0, 2.25, 2.5, 2.75, 3.0])
        for sample in track["samples"]:
            self.assertEqual(sample["tick"], round(sample["t"] / DT))
            self.assertIn(sample["status"], STATUSES)
            self.assertEqual(
                sample["position"], self.client.object(object_id, sample["t"])["position"]
            )

    def test_track_skips_the_ticks_before_the_object_appeared(self) -> None:
        object_id = self.present_ids("latest")[0]
        appeared = self.client.events(type_="appeared", object_id=object_id)["events"][0]["t"]
        samples = self.client.track(object_id, step=0.1)["samples"]
        self.assertGreater(appeared, 0)
        self.assertGreaterEqual(samples[0]["t"], appeared)
        self.assertAlmostEqual(samples[-1]["t"], SECONDS)

    def test_events_are_oldest_first_and_every_object_appeared(self) -> None:
        events = self.client.events()["events"]
        times = [event["t"] for event in events]
        self.assertEqual(times, sorted(times))
        appeared = {event["object"] for event in events if event["type"] == "appeared"}
        self.assertEqual(appeared, {o["id"] for o in self.client.objects("latest")["objects"]})

    def test_events_filtered_by_type_object_and_time(self) -> None:
        everything = self.client.events()["events"]
        only = self.client.events(type_="appeared")["events"]
        self.assertTrue(only)
        self.assertEqual(only, [event for event in everything if event["type"] == "appeared"])
        object_id = only[-1]["object"]
        concerning = self.client.events(object_id=object_id)["events"]
        self.assertTrue(concerning)
        for event in concerning:
            self.assertIn(object_id, (event.get("object"), event.get("other")))
        start, end = only[0]["t"], only[-1]["t"]
        window = self.client.events(from_=start, to=end)["events"]
        self.assertEqual(window, [event for event in everything if start <= event["t"] <= end])

    def test_relations_are_sorted_by_score(self) -> None:
        answer = self.client.relations("left_of", 3, viewer="user")
        self.assertEqual(
            (answer["viewer"], answer["relation"], answer["ref"]), ("user", "left_of", "viewer")
        )
        self.assertEqual((answer["t"], answer["tick"]), (3.0, 300))
        scores = [item["score"] for item in answer["objects"]]
        self.assertTrue(scores)
        self.assertEqual(scores, sorted(scores, reverse=True))
        self.assertTrue(all(0 <= score <= 1 for score in scores))

    def test_left_and_right_of_an_object_are_disjoint_and_exclude_it(self) -> None:
        ref = self.present_ids(3)[0]
        left = self.client.relations("left_of", 3, viewer="robot", ref=ref)
        right = self.client.relations("right_of", 3, viewer="robot", ref=ref)
        self.assertEqual(left["ref"], ref)
        left_ids = {item["id"] for item in left["objects"]}
        right_ids = {item["id"] for item in right["objects"]}
        self.assertFalse(left_ids & right_ids)
        self.assertNotIn(ref, left_ids | right_ids)

    def test_relations_between_two_refs_and_from_a_free_eye(self) -> None:
        first, second = self.present_ids(3)[:2]
        between = self.client.relations("between", 3, viewer="top", ref=first, ref2=second)
        self.assertEqual((between["ref"], between["ref2"]), (first, second))
        free = self.client.relations("near", 3, ref=first, eye=[0, 0, 1.5], look=[0, 0, 0])
        self.assertEqual(free["frame"]["origin"], [0, 0, 1.5])

    def test_render_answers_a_png_of_the_asked_size(self) -> None:
        self.assertEqual(
            png_size(self.client.render(3, viewer="user", width=100, height=50)), (100, 50)
        )
        self.assertEqual(
            png_size(self.client.render(3, viewer="robot", width=64, height=48)), (64, 48)
        )
        self.assertEqual(png_size(self.client.render(3)), (320, 240))

    def test_render_from_a_free_eye_saved_to_a_file(self) -> None:
        path = Path(self.folder.name) / "above.png"
        image = self.client.render(
            3, eye=(0, 0, 1.5), look=(0, 0, 0), width=40, height=30, path=path
        )
        self.assertEqual(path.read_bytes(), image)
        self.assertEqual(png_size(image), (40, 30))

    def test_simulate_predicts_a_push_and_never_changes_the_episode(self) -> None:
        pushed, *others = self.present_ids(3)
        before = self.client.world(3.5)
        push = {"action": "push", "object": pushed, "velocity": [0.4, 0, 0]}
        prediction = self.client.simulate(0.5, 3, step=0.25, changes=[push])
        self.assertEqual(self.client.world(3.5), before)
        self.assertEqual(
            (prediction["t"], prediction["tick"], prediction["step"]), (3.0, 300, 0.25)
        )
        self.assertAlmostEqual(prediction["horizon"], 0.5)
        tracks = {track["id"]: track["samples"] for track in prediction["tracks"]}
        self.assertEqual(set(tracks), {pushed, *others})
        for samples in tracks.values():
            self.assertEqual([sample["t"] for sample in samples], [3.25, 3.5])
        stored = {o["id"]: o["position"] for o in before["objects"]}
        self.assertNotEqual(tracks[pushed][-1]["position"], stored[pushed])
        self.assertIn(pushed, {event.get("object") for event in prediction["events"]})

    def test_simulate_without_the_removed_object(self) -> None:
        removed, *others = self.present_ids(3)
        prediction = self.client.simulate(0.2, 3, changes=[{"action": "remove", "object": removed}])
        self.assertEqual({track["id"] for track in prediction["tracks"]}, set(others))

    def test_openapi_documents_every_path_the_client_asks(self) -> None:
        document = self.client.openapi()
        self.assertTrue(document["openapi"].startswith("3."))
        paths = {
            "/v1/health",
            "/v1/episodes",
            "/v1/world",
            "/v1/world/track",
            "/v1/objects",
            "/v1/objects/{id}",
            "/v1/objects/{id}/track",
            "/v1/events",
            "/v1/relations",
            "/v1/render",
            "/v1/simulate",
            "/v1/commands",
            "/v1/live",
            "/v1/openapi.json",
            "/v1/frames",
        }
        self.assertLessEqual(paths, set(document["paths"]))

    def test_integer_and_float_times_ask_the_same(self) -> None:
        self.assertEqual(self.client.objects(3), self.client.objects(3.0))
        self.assertEqual(self.client.objects(3), self.client.objects("3"))

    def test_listening_url_reads_the_serving_line(self) -> None:
        self.assertEqual(
            listening_url("listening on http://127.0.0.1:4242\n"), "http://127.0.0.1:4242"
        )
        self.assertIsNone(listening_url("serving 1 episode"))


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


class EpisodeSelectionTests(unittest.TestCase):
    """episode= picks among the episodes of a served folder."""

    folder: tempfile.TemporaryDirectory[str]
    server: Server
    client: SimRipClient

    @classmethod
    def setUpClass(cls) -> None:
        cls.folder = tempfile.TemporaryDirectory(prefix="simrip-client-test-")
        library = Path(cls.folder.name) / "library"
        library.mkdir()
        record("glance_and_drag", library / "glance.db", SECONDS)
        record("bounce", library / "bounce.db", 2)
        cls.server = Server("serve", str(library))
        cls.client = cls.server.client

    @classmethod
    def tearDownClass(cls) -> None:
        cls.server.stop()
        cls.folder.cleanup()

    def by_scenario(self) -> dict[str, dict[str, Any]]:
        """The listed episodes by scenario name."""
        return {episode["scenario"]: episode for episode in self.client.episodes()["episodes"]}

    def test_the_folder_serves_both_episodes_and_skips_the_truth(self) -> None:
        listing = self.client.episodes()
        ids = [episode["id"] for episode in listing["episodes"]]
        self.assertEqual(ids, sorted(ids))
        self.assertEqual(set(self.by_scenario()), {"glance_and_drag", "bounce"})
        self.assertIn(listing["default"], ids)
        self.assertEqual(self.client.health()["episodes"], 2)
        self.assertEqual(self.client.health()["episode"], listing["default"])

    def test_episode_selects_what_each_query_is_about(self) -> None:
        for scenario, episode in self.by_scenario().items():
            with self.subTest(scenario=scenario):
                health = self.client.health(episode=episode["id"])
                self.assertEqual(health["episode"], episode["id"])
                self.assertAlmostEqual(health["t_latest"], episode["t_latest"])
                objects = self.client.objects("latest", episode=episode["id"])
                self.assertEqual(len(objects["objects"]), episode["object_count"])
                self.assertEqual(
                    self.client.world("latest", episode=episode["id"])["objects"],
                    objects["objects"],
                )

    def test_the_two_episodes_answer_differently(self) -> None:
        episodes = self.by_scenario()
        bounce, glance = episodes["bounce"]["id"], episodes["glance_and_drag"]["id"]
        self.assertAlmostEqual(self.client.objects("latest", episode=bounce)["t"], 2.0)
        self.assertAlmostEqual(self.client.objects("latest", episode=glance)["t"], SECONDS)
        with self.assertRaises(SimRipError) as caught:
            self.client.objects(3, episode=bounce)
        self.assertEqual((caught.exception.status, caught.exception.code), (416, "after_latest"))

    def test_every_endpoint_takes_episode(self) -> None:
        bounce = self.by_scenario()["bounce"]["id"]
        ball = self.client.objects("latest", episode=bounce)["objects"][0]["id"]
        self.assertEqual(self.client.object(ball, 1, episode=bounce)["id"], ball)
        self.assertEqual(self.client.track(ball, 1, 2, 0.5, episode=bounce)["id"], ball)
        self.assertEqual(len(self.client.world_track(0, 1, 0.5, episode=bounce)["states"]), 3)
        self.assertIsInstance(self.client.events(episode=bounce)["events"], list)
        self.assertEqual(
            self.client.relations("near", 1, viewer="top", ref=ball, episode=bounce)["ref"], ball
        )
        self.assertEqual(
            png_size(self.client.render(1, width=32, height=32, episode=bounce)), (32, 32)
        )
        self.assertEqual(self.client.simulate(0.1, 1, episode=bounce)["t"], 1.0)
        with self.assertRaises(SimRipError) as caught:
            self.client.simulate(0.1, 1, episode="no-such-episode")
        self.assertEqual(caught.exception.code, "unknown_episode")


class CommandTests(unittest.TestCase):
    """POST /v1/commands on a live `simrip demo`."""

    folder: tempfile.TemporaryDirectory[str]
    server: Server
    client: SimRipClient

    @classmethod
    def setUpClass(cls) -> None:
        cls.folder = tempfile.TemporaryDirectory(prefix="simrip-client-test-")
        episode = Path(cls.folder.name) / "demo.db"
        cls.server = Server("demo", "--seconds", "3", "--db", str(episode))
        cls.client = cls.server.client

    @classmethod
    def tearDownClass(cls) -> None:
        cls.server.stop()
        cls.folder.cleanup()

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


class FrameTests(unittest.TestCase):
    """POST /v1/frames with a bearer token on `simrip ingest --serve --token`."""

    TOKEN = "client-test-token"

    folder: tempfile.TemporaryDirectory[str]
    server: Server

    @classmethod
    def setUpClass(cls) -> None:
        cls.folder = tempfile.TemporaryDirectory(prefix="simrip-client-test-")
        episode = Path(cls.folder.name) / "ingest.db"
        cls.server = Server(
            "ingest", "--serve", "--out", str(episode), "--token", cls.TOKEN, token=cls.TOKEN
        )

    @classmethod
    def tearDownClass(cls) -> None:
        cls.server.stop()
        cls.folder.cleanup()

    def test_frames_need_the_token_and_are_counted(self) -> None:
        frame = grey_png(640, 480)
        anonymous = SimRipClient(self.server.url)
        with self.assertRaises(SimRipError) as caught:
            anonymous.frame(0.1, [0] * 7, frame)
        self.assertEqual((caught.exception.status, caught.exception.code), (401, "unauthorized"))
        accepted = self.server.client.frame(0.1, [0] * 7, frame, gripper=0)
        self.assertEqual(
            (accepted["accepted"], accepted["frame_t"], accepted["tick"]), (True, 0.1, 11)
        )
        self.assertAlmostEqual(accepted["t"], 0.11)
        with self.assertRaises(SimRipError) as mismatched:
            self.server.client.frame(0.2, [0] * 7, frame, content_type="image/jpeg")
        self.assertEqual(
            (mismatched.exception.status, mismatched.exception.code),
            (415, "unsupported_media_type"),
        )
        with self.assertRaises(SimRipError) as not_an_image:
            self.server.client.frame(0.2, [0] * 7, b"not an image")
        self.assertEqual(
            (not_an_image.exception.status, not_an_image.exception.code), (400, "bad_request")
        )
        counts = self.server.client.health()["ingest"]
        self.assertEqual(counts["accepted"], 1)
        self.assertEqual(counts["rejected"], 3)
        self.assertEqual(counts["rejected_by"].get("unauthorized"), 1)


class ExampleTests(unittest.TestCase):
    """clients/python/example_track.py end to end."""

    def test_example_writes_the_red_ball_track(self) -> None:
        script = Path(simrip_client.__file__).with_name("example_track.py")
        with tempfile.TemporaryDirectory(prefix="simrip-example-test-") as out_dir:
            done = subprocess.run(
                [sys.executable, str(script), "--simrip", SIMRIP, "--out-dir", out_dir],
                capture_output=True,
                text=True,
                timeout=300,
                check=False,
            )
            self.assertEqual(done.returncode, 0, done.stderr)
            if importlib.util.find_spec("matplotlib") is not None:
                self.assertIn("wrote the plot", done.stdout)
                image = (Path(out_dir) / "red_ball_track.png").read_bytes()
                self.assertEqual(image[:8], PNG_SIGNATURE)
            else:
                self.assertIn("wrote CSV", done.stdout)
                self.check_csv(Path(out_dir) / "red_ball_track.csv")

    def check_csv(self, path: Path) -> None:
        """The CSV has its header and samples every 0.1 s with tabletop positions."""
        header, *rows = [line.split(",") for line in path.read_text().splitlines()]
        self.assertEqual(header, ["t", "tick", "x", "y", "z", "status"])
        self.assertGreater(len(rows), 10)
        times = [float(row[0]) for row in rows]
        for earlier, later in zip(times, times[1:]):
            self.assertAlmostEqual(later - earlier, 0.1, places=6)
        for row in rows:
            self.assertEqual(int(row[1]), round(float(row[0]) / DT))
            self.assertTrue(all(abs(float(value)) < 2 for value in row[2:5]), row)
            self.assertIn(row[5], STATUSES)


if __name__ == "__main__":
    unittest.main()
