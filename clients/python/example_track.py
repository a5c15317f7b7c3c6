"""Record a tabletop episode, serve it, and plot the red ball's track.

Runs ``simrip record --scenario glance_and_drag`` into a temporary episode file, starts
``simrip serve`` over it on a free port, asks the server (through simrip_client) for the
episodes, the red ball's id and its track, and writes the track to the output folder: a PNG
plot when matplotlib is importable, else a CSV file. Says which on stdout, then stops the server.

    python3 example_track.py --simrip path/to/simrip --out-dir plots
"""

from __future__ import annotations

import argparse
import csv
import importlib.util
import os
import subprocess
import sys
import tempfile
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from simrip_client import SimRipClient, listening_url

SCENARIO = "glance_and_drag"
START_TIMEOUT = 30.0
STOP_TIMEOUT = 10.0
TRACK_STEP = 0.1


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    """The command line: where simrip is and where the plot goes."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--simrip",
        default=os.environ.get("SIMRIP", "simrip"),
        help="the simrip executable (default: $SIMRIP, else simrip on PATH)",
    )
    parser.add_argument(
        "--out-dir", type=Path, default=Path("."), help="where the plot or CSV goes (default: .)"
    )
    return parser.parse_args(argv)


def record(simrip: str, episode: Path) -> None:
    """Record the scenario headless into the episode file; exits on failure."""
    try:
        done = subprocess.run(
            [simrip, "record", "--scenario", SCENARIO, "--out", str(episode)],
            capture_output=True,
            text=True,
            check=False,
        )
    except FileNotFoundError:
        sys.exit(f"cannot run {simrip!r}: give the executable with --simrip or $SIMRIP")
    if done.returncode != 0:
        sys.exit(f"simrip record failed ({done.returncode}): {done.stderr.strip()}")


def wait_for_url(server: subprocess.Popen[str]) -> str:
    """The URL from the server's listening line, read within START_TIMEOUT seconds."""
    found: list[str] = []

    def read_lines() -> None:
        for line in server.stdout:
            url = listening_url(line)
            if url is not None:
                found.append(url)
                return

    reader = threading.Thread(target=read_lines, daemon=True)
    reader.start()
    reader.join(START_TIMEOUT)
    if not found:
        raise RuntimeError(f"simrip serve printed no listening line within {START_TIMEOUT:g} s")
    return found[0]


@contextmanager
def serve(simrip: str, episode: Path) -> Iterator[SimRipClient]:
    """A client of ``simrip serve`` over the episode, stopped on leaving."""
    server = subprocess.Popen(
        [simrip, "serve", "--db", str(episode), "--port", "0"],
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
    )
    try:
        yield SimRipClient(wait_for_url(server))
    finally:
        server.terminate()
        try:
            server.wait(STOP_TIMEOUT)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait()


def red_ball(client: SimRipClient) -> dict[str, Any]:
    """The red ball among the objects at the latest time."""
    for candidate in client.objects("latest")["objects"]:
        if candidate["shape"] == "ball" and candidate["color"]["name"] == "red":
            return candidate
    raise RuntimeError("the episode has no red ball")


def write_png(samples: list[dict[str, Any]], path: Path, title: str) -> None:
    """The track's x and y over time, and its path on the table, as a PNG plot."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    times = [sample["t"] for sample in samples]
    xs = [sample["position"][0] for sample in samples]
    ys = [sample["position"][1] for sample in samples]
    figure, (over_time, on_table) = plt.subplots(1, 2, figsize=(10, 4))
    over_time.plot(times, xs, label="x")
    over_time.plot(times, ys, label="y")
    over_time.set_xlabel("t (s)")
    over_time.set_ylabel("metres")
    over_time.legend()
    on_table.plot(ys, xs, marker=".")
    on_table.set_xlabel("y (m, robot's left)")
    on_table.set_ylabel("x (m, toward the user)")
    on_table.set_aspect("equal", adjustable="datalim")
    figure.suptitle(title)
    figure.tight_layout()
    figure.savefig(path)
    plt.close(figure)


def write_csv(samples: list[dict[str, Any]], path: Path) -> None:
    """The track as CSV: t, tick, x, y, z, status."""
    with path.open("w", newline="") as file:
        writer = csv.writer(file)
        writer.writerow(["t", "tick", "x", "y", "z", "status"])
        for sample in samples:
            writer.writerow([sample["t"], sample["tick"], *sample["position"], sample["status"]])


def main(argv: list[str] | None = None) -> int:
    """Record, serve, query and write the red ball's track; 0 on success."""
    args = parse_args(argv)
    args.out_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="simrip-example-") as folder:
        episode = Path(folder) / f"{SCENARIO}.db"
        record(args.simrip, episode)
        with serve(args.simrip, episode) as client:
            (episode_info,) = client.episodes()["episodes"]
            print(
                f"episode {episode_info['id']}: {episode_info['t_latest']:.2f} s,"
                f" {episode_info['object_count']} objects"
            )
            ball = red_ball(client)
            samples = client.track(ball["id"], from_=0, to="latest", step=TRACK_STEP)["samples"]
    print(f"red ball {ball['id']}: {len(samples)} samples every {TRACK_STEP} s")
    if importlib.util.find_spec("matplotlib") is not None:
        path = args.out_dir / "red_ball_track.png"
        write_png(samples, path, f"{SCENARIO}: red ball {ball['id']}")
        print(f"wrote the plot {path}")
    else:
        path = args.out_dir / "red_ball_track.csv"
        write_csv(samples, path)
        print(f"matplotlib is not installed; wrote CSV {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
