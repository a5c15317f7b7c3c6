"""What the client's test modules share: the API's field sets, PNG helpers and a
class-wide server over one recorded episode."""

from __future__ import annotations

import struct
import tempfile
import unittest
import zlib
from pathlib import Path
from typing import Any

from simrip_client import SimRipClient, SimRipError
from simrip_servers import Server, record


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


class ServerCase(unittest.TestCase):
    """A class-wide simrip server with its files in a temporary folder; start_server says which."""

    folder: tempfile.TemporaryDirectory[str]
    server: Server
    client: SimRipClient

    @classmethod
    def start_server(cls, folder: Path) -> Server:
        """The server the class's tests talk to, its files in `folder`."""
        raise NotImplementedError

    @classmethod
    def setUpClass(cls) -> None:
        cls.folder = tempfile.TemporaryDirectory(prefix="simrip-client-test-")
        cls.server = cls.start_server(Path(cls.folder.name))
        cls.client = cls.server.client

    @classmethod
    def tearDownClass(cls) -> None:
        cls.server.stop()
        cls.folder.cleanup()


class RecordedEpisodeCase(ServerCase):
    """A class-wide server over one short glance_and_drag episode."""

    @classmethod
    def start_server(cls, folder: Path) -> Server:
        return Server(
            "serve", "--db", str(record("glance_and_drag", folder / "glance.db", SECONDS))
        )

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
