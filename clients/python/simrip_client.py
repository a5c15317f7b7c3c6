"""A client for the SimRip episodic-memory HTTP API (contract v1), standard library only.

SimRip remembers every tick of a tabletop robot's mental model and answers questions about any
past moment: where an object was at time t, what the whole table looked like, what happened
between two times, what stood left of the user, what the table looked like through someone's
eyes, and what would have happened had an object been pushed. ``simrip demo`` also lets the
robot act on the table (``POST /v1/commands``).

Example::

    from simrip_client import SimRipClient, SimRipError

    client = SimRipClient("http://127.0.0.1:8080")
    print(client.health()["t_latest"])
    red = next(o for o in client.objects()["objects"] if o["color"]["name"] == "red")
    for sample in client.track(red["id"], from_=0, to="latest", step=0.5)["samples"]:
        print(sample["t"], sample["position"], sample["status"])
    try:
        client.object("o99", t=2.5)
    except SimRipError as error:
        print(error.status, error.code, error.message)   # 404 unknown_object ...

Times (``t``, ``from_``, ``to``) are seconds since the episode start, as numbers, or the string
``"latest"``. Positions are ``[x, y, z]`` metres in the table frame. Every query method takes an
optional ``episode=`` (an id from :meth:`SimRipClient.episodes`); without it the server answers
about its only episode, or the one that started latest. Answers are the server's JSON decoded
into dicts and lists, exactly as ``/v1/openapi.json`` describes them.

``GET /v1/live`` streams world states over a WebSocket while an episode records; the standard
library has no WebSocket client, so this module does not cover it: use one such as the
``websockets`` package (``ws://HOST:PORT/v1/live?rate=10``).
"""

from __future__ import annotations

import json
import math
import re
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Mapping, Sequence
from decimal import Decimal
from http.client import HTTPException
from pathlib import Path
from typing import Any

__all__ = ["SimRipClient", "SimRipError", "Time", "Vec3", "listening_url"]

Time = float | int | str
"""Seconds since the episode start, or ``"latest"``."""

Vec3 = Sequence[float]
"""``[x, y, z]`` in metres."""

DEFAULT_URL = "http://127.0.0.1:8080"
DEFAULT_TIMEOUT = 30.0
DEFAULT_COMMAND_TIMEOUT = 120.0

_LISTENING = re.compile(r"listening on (http://\S+)")


class SimRipError(Exception):
    """A request that did not get the answer it asked for.

    Attributes:
        status: the HTTP status (400, 404, 416, ...; 200 for a success whose body is not
            JSON), or None when no HTTP answer came (connection refused or dropped, timeout).
        code: the API's error code from the body's ``{"error": {"code", "message"}}``, such as
            ``unknown_object``, ``after_latest`` or ``bad_request``; for failures outside the
            API: ``connection_failed``, ``timeout`` or ``invalid_response`` (a body that is not
            the JSON the API promises).
        message: what went wrong and, from the server, what to do instead.
        url: the URL asked.
    """

    def __init__(self, status: int | None, code: str, message: str, url: str) -> None:
        super().__init__(
            f"{status if status is not None else 'no answer'} {code}: {message} ({url})"
        )
        self.status = status
        self.code = code
        self.message = message
        self.url = url


def listening_url(line: str) -> str | None:
    """The base URL in a serving command's ``listening on http://ADDR:PORT`` line, else None."""
    match = _LISTENING.search(line)
    return match.group(1) if match else None


def _format_number(value: float) -> str:
    """A plain decimal as the server's parameters take it: no exponent, no hex, no spaces."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise TypeError(f"expected a number, got {value!r}")
    if not math.isfinite(value):
        raise ValueError(f"expected a finite number, got {value!r}")
    text = format(Decimal(repr(float(value))), "f")
    return text.rstrip("0").rstrip(".") if "." in text else text


def _format_time(value: Time) -> str:
    """A time parameter: seconds as a plain decimal, or ``latest``."""
    if isinstance(value, str):
        return value
    return _format_number(value)


def _format_vec3(value: Vec3) -> str:
    """An ``x,y,z`` parameter such as eye or look."""
    if len(value) != 3:
        raise ValueError(f"expected [x, y, z], got {value!r}")
    return _format_numbers(value)


def _format_numbers(values: Sequence[float]) -> str:
    """Numbers as one comma-separated parameter."""
    return ",".join(_format_number(value) for value in values)


def _drop_none(fields: Mapping[str, Any]) -> dict[str, Any]:
    """The fields given a value: None means 'leave it to the server's default'."""
    return {key: value for key, value in fields.items() if value is not None}


class SimRipClient:
    """A SimRip server's API, one method per endpoint.

    Each method sends one request and returns the decoded JSON answer (or PNG bytes for
    :meth:`render`). Parameters left as None are not sent, so the server's defaults apply.
    Every failure raises :class:`SimRipError`: an API error with its status, code and message,
    or a connection failure, timeout or malformed answer. Invalid arguments the client can see
    itself (a NaN time, a point without three numbers) raise ValueError or TypeError before any
    request. The client uses no HTTP proxy and keeps no connection open between calls, so one
    instance may be shared by threads.
    """

    def __init__(
        self,
        base_url: str = DEFAULT_URL,
        *,
        token: str | None = None,
        timeout: float = DEFAULT_TIMEOUT,
        command_timeout: float = DEFAULT_COMMAND_TIMEOUT,
    ) -> None:
        """Talk to the server at ``base_url`` (``http://HOST:PORT``, as its listening line prints).

        Args:
            token: sent as ``Authorization: Bearer TOKEN`` with writes (commands, frames),
                for a server started with a token.
            timeout: seconds to wait for each answer.
            command_timeout: seconds to wait for a command, which answers when the robot is done.
        """
        self.base_url = base_url.rstrip("/")
        self.token = token
        self.timeout = timeout
        self.command_timeout = command_timeout
        self._opener = urllib.request.build_opener(urllib.request.ProxyHandler({}))

    # -- the server and its episodes ---------------------------------------------------------

    def health(self, *, episode: str | None = None) -> dict[str, Any]:
        """Is the server up, and how far does the episode reach.

        Returns ``{"status": "ok", "episode", "t_latest", "recording", "episodes"}`` (plus
        ``ingest`` counts on an ingesting server). Raises SimRipError 404 unknown_episode.
        """
        return self._get_json("/v1/health", {"episode": episode})

    def episodes(self) -> dict[str, Any]:
        """The episodes this server answers for.

        Returns ``{"default": ID, "episodes": [{"id", "scenario", "scene_file", "seed",
        "started_at", "dt", "t_first", "t_latest", "tick_latest", "recording", "finished",
        "object_count", "size_bytes"}, ...]}``, ordered by id. Takes no episode: it lists them all.
        """
        return self._get_json("/v1/episodes", {})

    def openapi(self) -> dict[str, Any]:
        """The server's OpenAPI 3 document: every endpoint, parameter, field and error."""
        return self._get_json("/v1/openapi.json", {})

    # -- the mental model at a time ----------------------------------------------------------

    def world(self, t: Time = "latest", *, episode: str | None = None) -> dict[str, Any]:
        """The whole mental model at time t.

        Returns ``{"t", "tick", "objects": [OBJECT, ...], "robot": {"joints", "forces",
        "gripper", "head_pose", "holding"} or None, "user": {"head"} or None}``.
        Raises SimRipError 416 before_history / after_latest, 400 bad_request, 404
        unknown_episode.
        """
        return self._get_json("/v1/world", {"t": _format_time(t), "episode": episode})

    def world_track(
        self,
        from_: Time | None = None,
        to: Time | None = None,
        step: float | None = None,
        *,
        episode: str | None = None,
    ) -> dict[str, Any]:
        """Replay: the whole world at from_, from_ + step, ... up to to inclusive.

        Defaults (server side): from 0 to latest every 0.1 s, at most 2000 states.
        Returns ``{"from", "to", "step", "states": [WORLD, ...]}``, each state as
        :meth:`world` answers it. Raises SimRipError 400 bad_request (to before from, a step
        that is not > 0, too many states), 416, 404 unknown_episode.
        """
        params = self._span_params(from_, to, step)
        return self._get_json("/v1/world/track", {**params, "episode": episode})

    def objects(self, t: Time = "latest", *, episode: str | None = None) -> dict[str, Any]:
        """Every object that has appeared by time t, gone ones included.

        Returns ``{"t", "tick", "objects": [OBJECT, ...]}``; an OBJECT has ``id``, ``shape``,
        ``color`` (``name``, ``rgb``), ``size``, ``mass``, ``position``, ``velocity``,
        ``status`` (visible, out_of_view, occluded, gone), ``last_seen`` and ``weight``.
        Raises SimRipError 416 before_history / after_latest, 400 bad_request, 404
        unknown_episode.
        """
        return self._get_json("/v1/objects", {"t": _format_time(t), "episode": episode})

    def object(
        self, object_id: str, t: Time = "latest", *, episode: str | None = None
    ) -> dict[str, Any]:
        """Where was object ``object_id`` (such as ``"o3"``) at time t.

        Returns the OBJECT (as in :meth:`objects`) with the ``t`` and ``tick`` it describes.
        Raises SimRipError 404 unknown_object (no such id), 404 not_yet_seen (it appears
        only later), 416 before_history / after_latest, 400 bad_request, 404 unknown_episode.
        """
        path = f"/v1/objects/{_quote(object_id)}"
        return self._get_json(path, {"t": _format_time(t), "episode": episode})

    def track(
        self,
        object_id: str,
        from_: Time | None = None,
        to: Time | None = None,
        step: float | None = None,
        *,
        episode: str | None = None,
    ) -> dict[str, Any]:
        """The object's positions at from_, from_ + step, ... up to to inclusive.

        Defaults (server side): from 0 to latest every 0.1 s. Samples before the object
        appeared are skipped. Returns ``{"id", "samples": [{"t", "tick", "position",
        "status"}, ...]}``. Raises SimRipError 404 unknown_object, 400 bad_request (to before
        from, a step that is not > 0), 416 before_history / after_latest, 404 unknown_episode.
        """
        path = f"/v1/objects/{_quote(object_id)}/track"
        params = self._span_params(from_, to, step)
        return self._get_json(path, {**params, "episode": episode})

    def events(
        self,
        from_: Time | None = None,
        to: Time | None = None,
        *,
        type_: str | None = None,
        object_id: str | None = None,
        episode: str | None = None,
    ) -> dict[str, Any]:
        """What the model noticed between two times, inclusive, oldest first.

        ``type_`` keeps one event type (appeared, entered_view, left_view, occluded,
        disappeared, started_moving, stopped_moving, collided, user_moved, grasped, released,
        touched, weighed, moved_by_user); ``object_id`` keeps the events concerning one object
        (either partner of a collision). Returns ``{"events": [{"t", "tick", "type",
        "object", ...}, ...]}``. Raises SimRipError 400 bad_request (an unknown type, more
        than 100000 events), 404 unknown_object, 416, 404 unknown_episode.
        """
        params = {
            "from": None if from_ is None else _format_time(from_),
            "to": None if to is None else _format_time(to),
            "type": type_,
            "object": object_id,
            "episode": episode,
        }
        return self._get_json("/v1/events", params)

    def relations(
        self,
        relation: str,
        t: Time = "latest",
        *,
        viewer: str | None = None,
        ref: str | None = None,
        ref2: str | None = None,
        eye: Vec3 | None = None,
        look: Vec3 | None = None,
        episode: str | None = None,
    ) -> dict[str, Any]:
        """Which objects stand in a spatial relation, seen by a viewer at time t.

        ``relation`` is left_of, right_of, in_front_of, behind, near, far, closest_to or
        between; ``viewer`` is user, robot, top, or an object id (with ``look``), or give
        ``eye`` and ``look`` for a free viewpoint; ``ref`` is ``"viewer"`` (the default: the
        viewer's own body) or an object id, ``ref2`` the second ref of between. "What is left of
        the user" is ``relations("left_of", viewer="user")``. Returns ``{"t", "tick", "viewer",
        "relation", "ref", "frame", "dead_band", "objects": [{"id", "score", ...}, ...]}``,
        best score first. Raises SimRipError 400 bad_request, 404 unknown_object, 416,
        404 unknown_episode.
        """
        params = {
            "t": _format_time(t),
            "viewer": viewer,
            "relation": relation,
            "ref": ref,
            "ref2": ref2,
            "eye": None if eye is None else _format_vec3(eye),
            "look": None if look is None else _format_vec3(look),
            "episode": episode,
        }
        return self._get_json("/v1/relations", params)

    def render(
        self,
        t: Time = "latest",
        *,
        viewer: str | None = None,
        width: int | None = None,
        height: int | None = None,
        eye: Vec3 | None = None,
        look: Vec3 | None = None,
        episode: str | None = None,
        path: str | Path | None = None,
    ) -> bytes:
        """Synthetic vision: the mental model at t as a PNG image.

        ``viewer`` is robot (the head camera), user (the user's eyes), top (the default), or an
        object id with ``look``; or give ``eye`` and ``look`` for a free camera. ``width`` is
        16..1280 (default 320), ``height`` 16..960 (default 240). Returns the PNG's bytes, and
        also writes them to ``path`` when one is given. Raises SimRipError 400 bad_request,
        404 not_yet_seen (viewer=user with no user tracked at t), 404 unknown_object, 416,
        404 unknown_episode.
        """
        params = {
            "t": _format_time(t),
            "viewer": viewer,
            "width": width,
            "height": height,
            "eye": None if eye is None else _format_vec3(eye),
            "look": None if look is None else _format_vec3(look),
            "episode": episode,
        }
        _, image = self._request("GET", self._url("/v1/render", params), None, {}, self.timeout)
        if path is not None:
            Path(path).write_bytes(image)
        return image

    # -- what if, and acting -----------------------------------------------------------------

    def simulate(
        self,
        horizon: float,
        t: Time = "latest",
        *,
        step: float | None = None,
        changes: Sequence[Mapping[str, Any]] = (),
        episode: str | None = None,
    ) -> dict[str, Any]:
        """What if: restore the world at t, apply changes, re-simulate ``horizon`` seconds.

        ``horizon`` is in (0, 30]; ``step`` the seconds between samples (default 0.1); each
        change is ``{"action": "remove" | "move" | "push", "object": ID}`` with ``position``
        (move) or ``velocity`` (push) as ``[x, y, z]``, at most 64 of them. The stored episode
        is never altered. Returns ``{"t", "tick", "horizon", "step", "tracks": [{"id",
        "samples": [{"t", "tick", "position", "velocity", "status"}, ...]}, ...], "events"}``.
        Raises SimRipError 400 bad_request, 404 unknown_object, 416, 404 unknown_episode.
        """
        body = _drop_none({"t": t, "horizon": horizon, "step": step, "changes": list(changes)})
        return self._post_json("/v1/simulate", {"episode": episode}, body, self.timeout)

    def command(
        self,
        action: str,
        object_id: str | None = None,
        *,
        point: Vec3 | None = None,
        place: Vec3 | None = None,
        on: str | None = None,
        next_to: str | None = None,
        left_of: str | None = None,
        right_of: str | None = None,
        in_front_of: str | None = None,
        behind: str | None = None,
        between: tuple[str, str] | None = None,
        away_from: str | None = None,
        other_side_of: str | None = None,
        viewer: str | None = None,
        height: float | None = None,
        seconds: float | None = None,
        manner: str | None = None,
        episode: str | None = None,
    ) -> dict[str, Any]:
        """The robot acts on an object of the mental model and answers when it is done.

        ``action`` is touch, look_at, grasp, lift, put, weigh, point_at, release, wait or stop.
        ``object_id`` is the object acted on (touch, grasp, weigh; look_at and point_at unless
        ``point``), or for lift, put and release the one in hand; put takes one of ``place``
        (``[x, y, z]``), ``between`` (two object ids) and ``on``, ``next_to``, ``left_of``,
        ``right_of``, ``in_front_of``, ``behind``, ``away_from``, ``other_side_of`` (an object
        id), the sided ones in ``viewer``'s view, "user" or "robot" (docs/PLACEMENT.md); lift takes ``height`` in metres,
        (0, 0.3]; wait takes ``seconds``, (0, 600], and lets that much time pass with the arm
        still (in ``simrip demo --lock-step`` the way to let time pass); stop halts the command
        in hand, which then answers failed, "stopped"; every action takes ``manner``, slow,
        normal (the server's default) or fast.
        The client's token, if any, is sent. Returns ``{"action", "manner", "object",
        "outcome": "succeeded" | "failed", "reason" (when failed), "weight" (weigh),
        "t_start", "t_end", "tick"}``. Raises SimRipError 400 bad_request, 401 unauthorized,
        404 unknown_object, 404 not_found (a server that drives no robot: only ``simrip demo``
        does), 409 robot_busy / object_gone / not_holding / robot_stopped / cannot_place /
        object_covered / user_unseen.
        """
        body = _drop_none(
            {
                "action": action,
                "object": object_id,
                "point": None if point is None else list(point),
                "place": None if place is None else list(place),
                "on": on,
                "next_to": next_to,
                "left_of": left_of,
                "right_of": right_of,
                "in_front_of": in_front_of,
                "behind": behind,
                "between": None if between is None else list(between),
                "away_from": away_from,
                "other_side_of": other_side_of,
                "viewer": viewer,
                "height": height,
                "seconds": seconds,
                "manner": manner,
            }
        )
        return self._post_json("/v1/commands", {"episode": episode}, body, self.command_timeout)

    def frame(
        self,
        t: float,
        joints: Sequence[float],
        image: bytes,
        *,
        content_type: str = "image/png",
        forces: Sequence[float] | None = None,
        gripper: float | None = None,
    ) -> dict[str, Any]:
        """Ingest one 640x480 camera frame of a real robot (``simrip ingest --serve`` only).

        ``t`` is when the frame was taken (increasing from frame to frame), ``joints`` the 7
        sensed joint angles, ``forces`` the 7 joint torques and ``gripper`` 0..1 (both held
        from the previous frame when omitted); ``image`` is PNG or JPEG bytes of the given
        ``content_type``. The client's token, if any, is sent. Returns ``{"t", "tick",
        "frame_t", "accepted": true, "objects"}``. Raises SimRipError 400 bad_request, 401
        unauthorized, 415 unsupported_media_type, 404 not_found (a server that does not ingest).
        """
        params = {
            "t": _format_number(t),
            "joints": _format_numbers(joints),
            "forces": None if forces is None else _format_numbers(forces),
            "gripper": None if gripper is None else _format_number(gripper),
        }
        headers = {"Content-Type": content_type, **self._auth_headers()}
        url = self._url("/v1/frames", params)
        return _decode_json(*self._request("POST", url, image, headers, self.timeout), url)

    # -- plumbing ----------------------------------------------------------------------------

    @staticmethod
    def _span_params(
        from_: Time | None, to: Time | None, step: float | None
    ) -> dict[str, str | None]:
        """The from, to and step parameters of a track, each left out when None."""
        return {
            "from": None if from_ is None else _format_time(from_),
            "to": None if to is None else _format_time(to),
            "step": None if step is None else _format_number(step),
        }

    def _auth_headers(self) -> dict[str, str]:
        """The Authorization header when the client has a token."""
        return {"Authorization": f"Bearer {self.token}"} if self.token is not None else {}

    def _url(self, path: str, params: Mapping[str, Any]) -> str:
        """The full URL of path with the given (non-None) query parameters."""
        query = urllib.parse.urlencode(_drop_none(params), safe=",")
        return f"{self.base_url}{path}?{query}" if query else f"{self.base_url}{path}"

    def _get_json(self, path: str, params: Mapping[str, Any]) -> dict[str, Any]:
        """GET path and decode its JSON answer."""
        url = self._url(path, params)
        return _decode_json(*self._request("GET", url, None, {}, self.timeout), url)

    def _post_json(
        self, path: str, params: Mapping[str, Any], body: Mapping[str, Any], timeout: float
    ) -> dict[str, Any]:
        """POST a JSON body to path and decode its JSON answer."""
        url = self._url(path, params)
        headers = {"Content-Type": "application/json", **self._auth_headers()}
        data = json.dumps(body, allow_nan=False).encode()
        return _decode_json(*self._request("POST", url, data, headers, timeout), url)

    def _request(
        self, method: str, url: str, data: bytes | None, headers: Mapping[str, str], timeout: float
    ) -> tuple[int, bytes]:
        """Send one request; the status and body of a 2xx answer, else SimRipError."""
        request = urllib.request.Request(url, data=data, headers=dict(headers), method=method)
        try:
            with self._opener.open(request, timeout=timeout) as response:
                return response.status, response.read()
        except urllib.error.HTTPError as error:
            with error:
                raise _api_error(error.code, error.read(), url) from None
        except urllib.error.URLError as error:
            if isinstance(error.reason, TimeoutError):
                raise SimRipError(None, "timeout", f"no answer within {timeout:g} s", url) from None
            raise SimRipError(
                None, "connection_failed", f"cannot reach the server: {error.reason}", url
            ) from None
        except TimeoutError:
            raise SimRipError(None, "timeout", f"no answer within {timeout:g} s", url) from None
        except (HTTPException, ConnectionError) as error:
            raise SimRipError(
                None, "connection_failed", f"the connection failed: {error!r}", url
            ) from None


def _quote(segment: str) -> str:
    """A path segment, percent-encoded."""
    return urllib.parse.quote(segment, safe="")


def _decode_json(status: int, body: bytes, url: str) -> dict[str, Any]:
    """A 2xx answer's JSON object, else SimRipError invalid_response with its status."""
    try:
        value = json.loads(body)
    except ValueError:
        raise SimRipError(
            status, "invalid_response", f"the answer is not JSON: {body[:80]!r}", url
        ) from None
    if not isinstance(value, dict):
        raise SimRipError(
            status, "invalid_response", f"the answer is not a JSON object: {body[:80]!r}", url
        )
    return value


def _api_error(status: int, body: bytes, url: str) -> SimRipError:
    """The SimRipError for an error answer, from its ``{"error": {"code", "message"}}`` body."""
    try:
        error = json.loads(body)["error"]
        return SimRipError(status, str(error["code"]), str(error["message"]), url)
    except (ValueError, TypeError, KeyError):
        return SimRipError(
            status,
            "invalid_response",
            f"HTTP {status} without a JSON error body: {body[:80]!r}",
            url,
        )
