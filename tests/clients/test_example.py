"""example_track.py end to end: record, serve, query, plot or CSV."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import simrip_client
from simrip_servers import SIMRIP
from client_cases import STATUSES, PNG_SIGNATURE, DT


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
