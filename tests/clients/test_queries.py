"""Every query method of the client against a recorded glance_and_drag episode."""

from __future__ import annotations

import math
from pathlib import Path

from simrip_client import listening_url
from client_cases import (
    STATUSES,
    OBJECT_FIELDS,
    EPISODE_FIELDS,
    SECONDS,
    DT,
    png_size,
    RecordedEpisodeCase,
)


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
