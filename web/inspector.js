// SimRip — the inspector page: an episode's mental model over time, seen from a chosen viewpoint,
// with its objects, events and tracks, and a live mode that follows a recording.
//
// State for tests and tools, kept current in window.inspectorState:
//   episode     the episode id every request is about
//   t           the time the slider stands at (seconds)
//   tLatest     the episode's latest time the page knows of (the slider's end)
//   viewer      "robot" | "user" | "top" | "orbit"
//   renderUrl   the /v1/render URL of the picture shown (or refused) in #render
//   renderError the server's message when it refused that picture (e.g. no user tracked), else null
//   objects     the rows of #objects: [{id, color, rgb, shape, status, position, weight}]
//   objectsT    the time (seconds) the shown objects are about
//   events      how many event marks #events holds
//   tracks      how many tracks the #tracks canvas shows
//   topView     the camera of the #tracks background: {eye, look, width, height, hfov}
//   live        whether the page follows the recording over /v1/live
//   playing     whether the timeline plays
//   settled     no request in flight or waiting
//   lastError   the message of the last failed request, or null
// DOM: #episode-select, #slider, #time, #play, #speed, buttons [data-viewer], #render (img),
// #render-message, #objects (tbody; rows carry data-id, data-status), #events (marks carry
// data-t, data-type, data-object), #tracks (canvas), #live (button, aria-pressed), #status.

import { ApiError, LatestWins, apiUrl, getImage, getJson } from "/web/api.js";
import { TOP_VIEW, drawTracks, topViewParams } from "/web/top_view.js";

const RENDER_WIDTH = 640;
const RENDER_HEIGHT = 480;
const LIVE_RATE = 10; // states per second
const LIVE_EVENTS_PERIOD_MS = 1000; // how often live mode refreshes the event marks
const TRACK_STEP = 0.1;

const $ = (selector) => document.querySelector(selector);
const elements = {
  episodeSelect: $("#episode-select"),
  slider: $("#slider"),
  time: $("#time"),
  play: $("#play"),
  speed: $("#speed"),
  viewerButtons: [...document.querySelectorAll("[data-viewer]")],
  orbitControls: $("#orbit-controls"),
  azimuth: $("#orbit-azimuth"),
  elevation: $("#orbit-elevation"),
  distance: $("#orbit-distance"),
  render: $("#render"),
  renderMessage: $("#render-message"),
  renderBox: $("#render-box"),
  objects: $("#objects"),
  events: $("#events"),
  tracks: $("#tracks"),
  live: $("#live"),
  status: $("#status"),
};

const state = {
  episode: null,
  t: 0,
  tLatest: 0,
  viewer: "top",
  renderUrl: null,
  renderError: null,
  objects: [],
  objectsT: null,
  events: 0,
  tracks: 0,
  topView: TOP_VIEW,
  live: false,
  playing: false,
  settled: true,
  lastError: null,
};
window.inspectorState = state;

const session = {
  episodes: [],
  dt: 0.1,
  events: [],
  socket: null,
  lastEventsFetch: 0,
  orbit: { azimuth: 30, elevation: 40, distance: 1.8 }, // degrees, degrees, metres
  playClock: null, // performance.now() of the last played frame
  tracksBusy: false,
};

// --- status -------------------------------------------------------------------------------

function report(error) {
  state.lastError = error.message;
  elements.status.textContent = error.message;
  elements.status.className = "error";
}

function note(message) {
  elements.status.textContent = message;
  elements.status.className = "";
}

// --- time ---------------------------------------------------------------------------------

function decimals() {
  return Math.max(0, Math.ceil(-Math.log10(session.dt) - 1e-9));
}

//! The time as the API takes it: rounded to the episode's ticks so URLs stay stable.
function timeParam(t) {
  return Number(t.toFixed(decimals()));
}

function showTime() {
  const digits = decimals();
  elements.time.textContent = `t = ${state.t.toFixed(digits)} s of ${state.tLatest.toFixed(digits)} s`;
  elements.slider.value = String(state.t);
}

function setTimeline(tLatest) {
  state.tLatest = tLatest;
  elements.slider.max = String(tLatest);
  elements.slider.step = String(session.dt);
  placeEventMarks();
}

//! Moves the page to time t: the slider, the text, the objects and the picture.
function seek(t) {
  state.t = Math.min(Math.max(timeParam(t), 0), state.tLatest);
  showTime();
  askObjects();
  askRender();
}

// --- requests in flight -------------------------------------------------------------------

const loaders = [];

function updateSettled() {
  state.settled = loaders.every((slot) => slot.idle) && !session.tracksBusy;
}

//! A request slot whose answers `show` and whose failures go to the status line.
function loader(run, show) {
  const slot = new LatestWins({ run, show, fail: (key, error) => report(error), changed: updateSettled });
  loaders.push(slot);
  return slot;
}

// --- the picture --------------------------------------------------------------------------

function orbitEye() {
  const { azimuth, elevation, distance } = session.orbit;
  const az = (azimuth * Math.PI) / 180;
  const el = (elevation * Math.PI) / 180;
  return [distance * Math.cos(el) * Math.cos(az), distance * Math.cos(el) * Math.sin(az), distance * Math.sin(el)];
}

function renderUrl() {
  const params = { episode: state.episode, t: timeParam(state.t), width: RENDER_WIDTH, height: RENDER_HEIGHT };
  if (state.viewer === "orbit") {
    params.eye = orbitEye().map((value) => value.toFixed(3)).join(",");
    params.look = "0,0,0";
  } else {
    params.viewer = state.viewer;
  }
  return apiUrl("/v1/render", params);
}

let shownPicture = null; // the object URL #render shows, revoked when replaced

const renders = loader(
  async (url) => {
    try {
      return { url, blob: await getImage(url) };
    } catch (error) {
      if (error instanceof ApiError && error.status < 500) return { url, refusal: error.message };
      throw error;
    }
  },
  (url, answer) => {
    state.renderUrl = url;
    if (answer.refusal) {
      state.renderError = answer.refusal;
      elements.renderMessage.textContent = answer.refusal;
      elements.renderBox.classList.add("refused");
      return;
    }
    state.renderError = null;
    elements.renderBox.classList.remove("refused");
    if (shownPicture) URL.revokeObjectURL(shownPicture);
    shownPicture = URL.createObjectURL(answer.blob);
    elements.render.src = shownPicture;
  },
);

function askRender() {
  if (state.episode) renders.ask(renderUrl());
}

function chooseViewer(viewer) {
  state.viewer = viewer;
  for (const button of elements.viewerButtons) button.setAttribute("aria-pressed", String(button.dataset.viewer === viewer));
  elements.orbitControls.hidden = viewer !== "orbit";
  elements.renderBox.classList.toggle("orbit", viewer === "orbit");
  askRender();
}

function setOrbit(change) {
  Object.assign(session.orbit, change);
  session.orbit.elevation = Math.min(Math.max(session.orbit.elevation, 5), 89);
  session.orbit.azimuth = ((((session.orbit.azimuth + 180) % 360) + 360) % 360) - 180;
  session.orbit.distance = Math.min(Math.max(session.orbit.distance, 0.5), 4);
  elements.azimuth.value = String(session.orbit.azimuth);
  elements.elevation.value = String(session.orbit.elevation);
  elements.distance.value = String(session.orbit.distance);
  askRender();
}

//! Dragging the orbit picture turns the eye around the table centre: across for azimuth,
//! up and down for elevation; the wheel changes the distance.
function enableOrbitDrag() {
  let last = null;
  elements.renderBox.addEventListener("pointerdown", (event) => {
    if (state.viewer !== "orbit") return;
    last = [event.clientX, event.clientY];
    elements.renderBox.setPointerCapture(event.pointerId);
    event.preventDefault();
  });
  elements.renderBox.addEventListener("pointermove", (event) => {
    if (!last) return;
    const [x, y] = last;
    last = [event.clientX, event.clientY];
    setOrbit({
      azimuth: session.orbit.azimuth - (event.clientX - x) * 0.5,
      elevation: session.orbit.elevation + (event.clientY - y) * 0.5,
    });
  });
  const release = () => (last = null);
  elements.renderBox.addEventListener("pointerup", release);
  elements.renderBox.addEventListener("pointercancel", release);
  elements.renderBox.addEventListener(
    "wheel",
    (event) => {
      if (state.viewer !== "orbit") return;
      event.preventDefault();
      setOrbit({ distance: session.orbit.distance * Math.exp(event.deltaY * 0.001) });
    },
    { passive: false },
  );
}

// --- the objects --------------------------------------------------------------------------

function sizeText(object) {
  const cm = (metres) => (metres * 100).toFixed(1);
  if (object.size.radius !== undefined) return `r ${cm(object.size.radius)} cm`;
  return `${cm(object.size.x)} × ${cm(object.size.y)} × ${cm(object.size.z)} cm`;
}

function weightText(weight) {
  return weight ? `${weight.value.toFixed(3)} kg (${weight.category})` : "—";
}

function cell(row, text, className) {
  const td = row.insertCell();
  td.textContent = text;
  if (className) td.className = className;
  return td;
}

function showObjects(t, objects) {
  state.objectsT = t;
  state.objects = objects.map((object) => ({
    id: object.id,
    color: object.color.name,
    rgb: object.color.rgb,
    shape: object.shape,
    status: object.status,
    position: object.position,
    weight: object.weight,
  }));
  elements.objects.replaceChildren();
  for (const object of objects) {
    const row = elements.objects.insertRow();
    row.dataset.id = object.id;
    row.dataset.status = object.status;
    row.className = `status-${object.status}`;
    cell(row, object.id);
    const colour = cell(row, object.color.name);
    const swatch = document.createElement("span");
    swatch.className = "swatch";
    swatch.style.background = `rgb(${object.color.rgb.join(",")})`;
    colour.prepend(swatch);
    cell(row, object.shape);
    cell(row, sizeText(object));
    const status = cell(row, object.status.replace(/_/g, " "), "status");
    status.title = `last seen at t = ${object.last_seen.toFixed(2)} s`;
    cell(row, object.position.map((value) => value.toFixed(3)).join(", "), "number");
    cell(row, weightText(object.weight), "number");
  }
  if (objects.length === 0) {
    const row = elements.objects.insertRow();
    const td = cell(row, "The model holds no objects at this time.", "empty");
    td.colSpan = 7;
  }
}

const objectRequests = loader(
  (url) => getJson(url),
  (url, answer) => {
    if (!state.live) showObjects(answer.t, answer.objects);
  },
);

function askObjects() {
  if (state.episode) objectRequests.ask(apiUrl("/v1/objects", { episode: state.episode, t: timeParam(state.t) }));
}

// --- events -------------------------------------------------------------------------------

function placeEventMarks() {
  elements.events.replaceChildren();
  const lanes = new Map(); // marks at the same tick stack upwards
  for (const event of session.events) {
    const lane = lanes.get(event.tick) ?? 0;
    lanes.set(event.tick, lane + 1);
    const mark = document.createElement("button");
    mark.type = "button";
    mark.className = `mark type-${event.type}`;
    mark.dataset.t = String(event.t);
    mark.dataset.type = event.type;
    mark.dataset.object = event.object ?? "";
    mark.title = `t = ${event.t.toFixed(2)} s: ${event.type}${event.object ? " " + event.object : ""}`;
    const fraction = state.tLatest > 0 ? Math.min(event.t / state.tLatest, 1) : 0;
    mark.style.left = `${(fraction * 100).toFixed(3)}%`;
    mark.style.bottom = `${Math.min(lane, 4) * 6}px`;
    mark.addEventListener("click", () => {
      pause();
      seek(event.t);
    });
    elements.events.append(mark);
  }
  state.events = session.events.length;
}

const eventRequests = loader(
  (url) => getJson(url),
  (url, answer) => {
    session.events = answer.events;
    placeEventMarks();
  },
);

function askEvents() {
  session.lastEventsFetch = performance.now();
  eventRequests.ask(apiUrl("/v1/events", { episode: state.episode }));
}

// --- tracks -------------------------------------------------------------------------------

async function loadTracks() {
  const episode = state.episode;
  session.tracksBusy = true;
  updateSettled();
  try {
    const params = { episode, t: "latest" };
    const [{ objects }, picture] = await Promise.all([
      getJson(apiUrl("/v1/objects", params)),
      getImage(apiUrl("/v1/render", { ...params, ...topViewParams() })),
    ]);
    const tracks = await Promise.all(
      objects.map(async (object) => {
        const url = apiUrl(`/v1/objects/${object.id}/track`, { episode, from: 0, to: "latest", step: TRACK_STEP });
        const { samples } = await getJson(url);
        return { id: object.id, rgb: object.color.rgb, samples };
      }),
    );
    if (episode !== state.episode) return;
    drawTracks(elements.tracks, await createImageBitmap(picture), tracks);
    state.tracks = tracks.length;
  } catch (error) {
    report(error);
  } finally {
    session.tracksBusy = false;
    updateSettled();
  }
}

// --- playing ------------------------------------------------------------------------------

function frame(now) {
  if (!state.playing) return;
  const elapsed = (now - session.playClock) / 1000;
  session.playClock = now;
  const t = state.t + elapsed * Number(elements.speed.value);
  seek(t);
  if (t >= state.tLatest) {
    pause();
    return;
  }
  requestAnimationFrame(frame);
}

function play() {
  if (state.live || state.tLatest <= 0) return;
  if (state.t >= state.tLatest) seek(0);
  state.playing = true;
  elements.play.textContent = "Pause";
  session.playClock = performance.now();
  requestAnimationFrame(frame);
}

function pause() {
  state.playing = false;
  elements.play.textContent = "Play";
}

// --- live ---------------------------------------------------------------------------------

function showLive(on) {
  state.live = on;
  elements.live.setAttribute("aria-pressed", String(on));
  elements.live.textContent = on ? "Live: on" : "Live";
  elements.slider.disabled = on;
  elements.play.disabled = on;
}

function startLive() {
  pause();
  const scheme = location.protocol === "https:" ? "wss" : "ws";
  const url = `${scheme}://${location.host}${apiUrl("/v1/live", { episode: state.episode, rate: LIVE_RATE })}`;
  const socket = new WebSocket(url);
  session.socket = socket;
  showLive(true);
  note("following the recording live");
  socket.addEventListener("message", (message) => {
    if (socket !== session.socket) return;
    const world = JSON.parse(message.data);
    setTimeline(Math.max(world.t, state.tLatest));
    state.t = world.t;
    showTime();
    showObjects(world.t, world.objects);
    askRender();
    if (performance.now() - session.lastEventsFetch > LIVE_EVENTS_PERIOD_MS) askEvents();
  });
  socket.addEventListener("close", (event) => {
    if (socket !== session.socket) return;
    session.socket = null;
    showLive(false);
    const closed = `live stream closed (${event.code}${event.reason ? ": " + event.reason : ""})`;
    // 1000 is the server's "recording ended"; anything else cut the stream short.
    if (event.code === 1000) note(closed);
    else report(new Error(closed));
    refreshEpisode();
  });
}

function stopLive() {
  const socket = session.socket;
  session.socket = null;
  if (socket) socket.close(1000, "inspector stopped following");
  showLive(false);
}

// --- episodes -----------------------------------------------------------------------------

function episodeLabel(episode) {
  const recording = episode.recording ? ", recording" : "";
  return `${episode.scenario} — ${episode.id} (${episode.t_latest.toFixed(2)} s${recording})`;
}

async function fetchEpisodes() {
  const answer = await getJson("/v1/episodes");
  session.episodes = answer.episodes;
  elements.episodeSelect.replaceChildren(
    ...answer.episodes.map((episode) => new Option(episodeLabel(episode), episode.id)),
  );
  return answer;
}

//! Live mode is offered only while the episode records.
function showRecording(episode) {
  elements.live.disabled = !episode.recording;
  elements.live.title = episode.recording ? "follow the recording as it grows" : "this episode is not recording";
}

function currentEpisode() {
  return session.episodes.find((episode) => episode.id === state.episode);
}

//! After a live stream ends: the episode's final length, its events and tracks.
async function refreshEpisode() {
  try {
    await fetchEpisodes();
    elements.episodeSelect.value = state.episode;
    const episode = currentEpisode();
    if (!episode) return;
    setTimeline(episode.t_latest);
    showRecording(episode);
    seek(state.t);
    askEvents();
    loadTracks();
  } catch (error) {
    report(error);
  }
}

function openEpisode(id) {
  stopLive();
  pause();
  state.episode = id;
  const episode = currentEpisode();
  session.dt = episode.dt > 0 ? episode.dt : 0.1;
  session.events = [];
  setTimeline(episode.t_latest);
  showRecording(episode);
  seek(episode.t_latest);
  askEvents();
  loadTracks();
}

// --- wiring -------------------------------------------------------------------------------

function wire() {
  elements.episodeSelect.addEventListener("change", () => openEpisode(elements.episodeSelect.value));
  elements.slider.addEventListener("input", () => {
    pause();
    seek(Number(elements.slider.value));
  });
  elements.play.addEventListener("click", () => (state.playing ? pause() : play()));
  for (const button of elements.viewerButtons) {
    button.addEventListener("click", () => chooseViewer(button.dataset.viewer));
  }
  elements.azimuth.addEventListener("input", () => setOrbit({ azimuth: Number(elements.azimuth.value) }));
  elements.elevation.addEventListener("input", () => setOrbit({ elevation: Number(elements.elevation.value) }));
  elements.distance.addEventListener("input", () => setOrbit({ distance: Number(elements.distance.value) }));
  elements.live.addEventListener("click", () => (state.live ? stopLive() : startLive()));
  enableOrbitDrag();
}

async function start() {
  wire();
  setOrbit({});
  chooseViewer(state.viewer);
  try {
    const answer = await fetchEpisodes();
    elements.episodeSelect.value = answer.default;
    openEpisode(answer.default);
  } catch (error) {
    report(error);
  }
}

start();
