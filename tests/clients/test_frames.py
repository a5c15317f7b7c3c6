"""POST /v1/frames through the client on `simrip ingest --serve`, with its bearer token."""

from __future__ import annotations

from pathlib import Path

from simrip_client import SimRipClient, SimRipError
from simrip_servers import Server
from client_cases import grey_png, ServerCase


class FrameTests(ServerCase):
    """POST /v1/frames with a bearer token on `simrip ingest --serve --token`."""

    TOKEN = "client-test-token"

    @classmethod
    def start_server(cls, folder: Path) -> Server:
        return Server(
            "ingest",
            "--serve",
            "--out",
            str(folder / "ingest.db"),
            "--token",
            cls.TOKEN,
            token=cls.TOKEN,
        )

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
