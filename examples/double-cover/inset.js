// The inset of the double-cover page, drawn with the canvas 2D API: ordinary space R³ seen
// obliquely, in which the unit 3-sphere appears through the stereographic projection from −1
// (cover.js). The turns about u form one great circle through 1 and −1, which projects to the
// line through the origin along u; q runs out along it to infinity and back from the other side.
import { prepareCanvas2D } from '../common/canvas2d.js';
import { stereographic } from './cover.js';

const DEG = Math.PI / 180;
/** Points farther than this from the origin are off the inset (shown at the edge). */
const REACH = 2.2;

// The oblique view: looking at the origin from the direction (yaw 35°, pitch 22°).
const YAW = 35 * DEG;
const PITCH = 22 * DEG;
const RIGHT = [Math.cos(YAW), 0, -Math.sin(YAW)];
const UP = [-Math.sin(PITCH) * Math.sin(YAW), Math.cos(PITCH), -Math.sin(PITCH) * Math.cos(YAW)];

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/**
 * Draws the inset into `canvas` (sized to its CSS box times devicePixelRatio).
 * @param {HTMLCanvasElement} canvas
 * @param {{ u: number[], alpha: number, title: string,
 *   labels: { q: string, minusQ: string, one: string, sphere: string, infinity: string } }} o
 *   u the unit axis, alpha the angle in degrees (0 … 720)
 */
export function drawInset(canvas, { u, alpha, title, labels }) {
  const surface = prepareCanvas2D(canvas);
  if (!surface) return;
  const { g, width: cssW, height: cssH } = surface;

  const top = 22;
  const size = Math.min(cssW, cssH - top);
  const cx = cssW / 2;
  const cy = top + (cssH - top) / 2;
  const scale = (size / 2 - 6) / REACH;
  const X = (p) => cx + scale * dot(p, RIGHT);
  const Y = (p) => cy - scale * dot(p, UP);

  g.font = '12px system-ui, sans-serif';
  g.textBaseline = 'top';
  g.textAlign = 'center';
  g.fillStyle = '#1d2330';
  g.fillText(title, cssW / 2, 5, cssW - 8);

  // The unit sphere |p| = 1 (w = 0: the half turns), as its outline in this view.
  g.strokeStyle = '#9aa1ad';
  g.lineWidth = 1;
  g.beginPath();
  g.arc(cx, cy, scale, 0, 2 * Math.PI);
  g.stroke();
  g.fillStyle = '#5b6475';
  g.textAlign = 'left';
  g.fillText(labels.sphere, cx + scale * 0.72, cy + scale * 0.72);

  // The coordinate axes of R³ (the vector part x, y, z), in the scene's axis colours.
  const axes = [
    ['#d43c3c', [1, 0, 0], 'x'],
    ['#2f9e44', [0, 1, 0], 'y'],
    ['#2f6fd6', [0, 0, 1], 'z'],
  ];
  for (const [color, e, name] of axes) {
    const end = e.map((c) => c * 1.6);
    g.strokeStyle = color;
    g.beginPath();
    g.moveTo(cx, cy);
    g.lineTo(X(end), Y(end));
    g.stroke();
    g.fillStyle = color;
    g.fillText(name, X(end) + 2, Y(end) - 6);
  }

  // The whole great circle of turns about u: the line along u through the origin, dashed.
  const far = u.map((c) => c * REACH);
  g.strokeStyle = '#59606e';
  g.setLineDash([4, 4]);
  g.beginPath();
  g.moveTo(X(far.map((c) => -c)), Y(far.map((c) => -c)));
  g.lineTo(X(far), Y(far));
  g.stroke();
  g.setLineDash([]);

  // The path q has travelled from α = 0, with a break where it goes off to infinity.
  g.strokeStyle = '#00897b';
  g.lineWidth = 3;
  g.beginPath();
  let pen = false;
  const p = [0, 0, 0];
  const steps = Math.max(1, Math.ceil(alpha));
  for (let i = 0; i <= steps; i++) {
    const a = (alpha * i) / steps;
    const s = stereographic([u[0] * Math.sin((a * DEG) / 2), u[1] * Math.sin((a * DEG) / 2), u[2] * Math.sin((a * DEG) / 2), Math.cos((a * DEG) / 2)], p);
    if (!s || Math.hypot(s[0], s[1], s[2]) > REACH) {
      pen = false;
      continue;
    }
    if (pen) g.lineTo(X(s), Y(s));
    else g.moveTo(X(s), Y(s));
    pen = true;
  }
  g.stroke();
  g.lineWidth = 1;

  // 1 at the centre; q (filled) and −q (hollow), or an arrow to infinity.
  g.fillStyle = '#1d2330';
  g.beginPath();
  g.arc(cx, cy, 2.5, 0, 2 * Math.PI);
  g.fill();
  g.fillText(labels.one, cx - 10, cy + 2);
  const half = (alpha * DEG) / 2;
  const qv = [u[0] * Math.sin(half), u[1] * Math.sin(half), u[2] * Math.sin(half), Math.cos(half)];
  marker(g, stereographic(qv, [0, 0, 0]), qv, u, true, labels.q, X, Y, labels.infinity);
  const mq = qv.map((c) => -c);
  marker(g, stereographic(mq, [0, 0, 0]), mq, u, false, labels.minusQ, X, Y, labels.infinity);
}

function marker(g, p, quat, u, filled, label, X, Y, infinityLabel) {
  const color = '#00695c';
  let at = p;
  let atInfinity = false;
  if (!p || Math.hypot(p[0], p[1], p[2]) > REACH) {
    // Off the inset: drawn at the edge, in the direction it has gone (±u), marked ∞.
    const v = [quat[0], quat[1], quat[2]];
    const l = Math.hypot(...v);
    at = l > 0 ? v.map((c) => (c / l) * REACH) : u.map((c) => c * REACH);
    atInfinity = !p;
  }
  g.strokeStyle = color;
  g.fillStyle = color;
  g.lineWidth = 2;
  g.beginPath();
  g.arc(X(at), Y(at), 5, 0, 2 * Math.PI);
  if (filled) g.fill();
  else g.stroke();
  g.lineWidth = 1;
  g.fillText(atInfinity ? `${label}: ${infinityLabel}` : label, X(at) + 7, Y(at) - 14);
}
