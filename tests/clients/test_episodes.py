"""episode= selects among the episodes of a served folder."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from simrip_client import SimRipError
from simrip_servers import Server, record
from client_cases import SECONDS, png_size, ServerCase


class EpisodeSelectionTests(ServerCase):
    """episode= picks among the episodes of a served folder."""

    @classmethod
    def start_server(cls, folder: Path) -> Server:
        library = folder / "library"
        library.mkdir()
        record("glance_and_drag", library / "glance.db", SECONDS)
        record("bounce", library / "bounce.db", 2)
        return Server("serve", str(library))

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
