"""Test support: record episodes and run simrip servers on free ports.

The simrip executable is $SIMRIP (ctest sets it to the built target), else simrip on PATH.
"""

from __future__ import annotations

import os
import queue
import subprocess
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

from simrip_client import SimRipClient, listening_url

SIMRIP = os.environ.get("SIMRIP", "simrip")
START_TIMEOUT = 60.0
STOP_TIMEOUT = 10.0
RECORD_TIMEOUT = 120.0

T = TypeVar("T")


def record(scenario: str, out: Path, seconds: float) -> Path:
    """Record a built-in scenario headless into out; the file's path."""
    command = [
        SIMRIP,
        "record",
        "--scenario",
        scenario,
        "--seconds",
        str(seconds),
        "--out",
        str(out),
    ]
    done = subprocess.run(
        command, capture_output=True, text=True, timeout=RECORD_TIMEOUT, check=False
    )
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed ({done.returncode}): {done.stderr.strip()}")
    return out


class Server:
    """A simrip command that serves (serve, demo, ingest --serve), started on port 0.

    Its stdout is drained by a thread; the listening line gives the URL. Stop it with stop().
    """

    def __init__(self, *args: str, token: str | None = None) -> None:
        """Start ``simrip ARGS... --port 0`` and wait for its listening line."""
        self.command = [SIMRIP, *args, "--port", "0"]
        self.process = subprocess.Popen(
            self.command,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        self._lines: queue.Queue[str | None] = queue.Queue()
        self._stderr: list[str] = []
        self._drains = [
            threading.Thread(target=self._drain_stdout, daemon=True),
            threading.Thread(target=self._drain_stderr, daemon=True),
        ]
        for drain in self._drains:
            drain.start()
        self.url = self._wait_for_url()
        self.client = SimRipClient(self.url, token=token)

    def _drain_stdout(self) -> None:
        """Queue stdout's lines, then None at its end."""
        for line in self.process.stdout:
            self._lines.put(line)
        self._lines.put(None)

    def _drain_stderr(self) -> None:
        """Keep stderr for the failure message."""
        self._stderr.extend(self.process.stderr)

    def _wait_for_url(self) -> str:
        """The URL of the listening line; stops the server if none comes in time."""
        deadline = time.monotonic() + START_TIMEOUT
        while (remaining := deadline - time.monotonic()) > 0:
            try:
                line = self._lines.get(timeout=remaining)
            except queue.Empty:
                break
            if line is None:
                break
            if (url := listening_url(line)) is not None:
                return url
        self.stop()
        raise RuntimeError(
            f"{' '.join(self.command)} printed no listening line: {''.join(self._stderr)}"
        )

    def stop(self) -> None:
        """Stop the server (SIGTERM, then SIGKILL if it lingers) and reap it."""
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(STOP_TIMEOUT)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        for drain in self._drains:
            drain.join(STOP_TIMEOUT)
        self.process.stdout.close()
        self.process.stderr.close()


def poll(probe: Callable[[], T | None], timeout: float, what: str) -> T:
    """The first non-None answer of probe, asked repeatedly until timeout seconds have passed."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if (answer := probe()) is not None:
            return answer
        time.sleep(0.05)
    raise AssertionError(f"timed out after {timeout:g} s waiting for {what}")
