// SimRip — the tracks canvas: a straight-down render of the table as background and each
// object's track drawn over it, mapped from table coordinates W to pixels exactly as the
// server's renderer projects them (render/camera.cpp, query/mental_drawing.cpp).

//! The free camera the background is rendered with: straight down onto the table centre from
//! this height (metres), which frames the 0.9 × 1.2 m table with room around it.
export const TOP_VIEW = Object.freeze({
  eye: [0, 0, 1.4],
  look: [0, 0, 0],
  width: 640,
  height: 480,
  hfov: 1.0, // radians: the server's kViewHorizontalFov for eye/look renders
});

//! The pinhole of IntrinsicsFromHorizontalFov: one focal length, principal point at the
//! image centre with pixel centres on integers.
function intrinsics(view) {
  const f = view.width / 2 / Math.tan(view.hfov / 2);
  return { f, cx: (view.width - 1) / 2, cy: (view.height - 1) / 2 };
}

//! Canvas coordinates [x, y] of the point p = [x, y, z] in W, seen by TOP_VIEW.
//! Looking straight down, render::LookAt makes image-right −y of W and image-down −x of W,
//! and depth the height below the eye. Canvas pixel i spans [i, i+1), so its centre is i + 0.5.
export function topViewPixel(p, view = TOP_VIEW) {
  const { f, cx, cy } = intrinsics(view);
  const depth = view.eye[2] - p[2];
  const u = (f * -(p[1] - view.eye[1])) / depth + cx;
  const v = (f * -(p[0] - view.eye[0])) / depth + cy;
  return [u + 0.5, v + 0.5];
}

export function topViewParams(view = TOP_VIEW) {
  return {
    eye: view.eye.join(","),
    look: view.look.join(","),
    width: view.width,
    height: view.height,
  };
}

function rgbText(rgb) {
  return `rgb(${rgb[0]}, ${rgb[1]}, ${rgb[2]})`;
}

//! Draws `background` (an ImageBitmap or image) and every track: `tracks` is
//! [{id, rgb, samples: [{position, status}]}]; gone samples have no position the model stands by.
export function drawTracks(canvas, background, tracks, view = TOP_VIEW) {
  canvas.width = view.width;
  canvas.height = view.height;
  const context = canvas.getContext("2d");
  context.clearRect(0, 0, canvas.width, canvas.height);
  if (background) context.drawImage(background, 0, 0, canvas.width, canvas.height);
  context.lineWidth = 3;
  context.lineJoin = "round";
  context.lineCap = "round";
  for (const track of tracks) {
    const points = track.samples.filter((sample) => sample.status !== "gone").map((sample) => topViewPixel(sample.position, view));
    if (points.length === 0) continue;
    context.strokeStyle = rgbText(track.rgb);
    context.fillStyle = rgbText(track.rgb);
    context.beginPath();
    points.forEach(([x, y], i) => (i === 0 ? context.moveTo(x, y) : context.lineTo(x, y)));
    context.stroke();
    for (const [x, y] of [points[0], points[points.length - 1]]) {
      context.beginPath();
      context.arc(x, y, 4, 0, 2 * Math.PI);
      context.fill();
    }
    const [labelX, labelY] = points[points.length - 1];
    context.fillStyle = "#fff";
    context.font = "12px sans-serif";
    context.fillText(track.id, labelX + 6, labelY - 6);
  }
}
