// Orbit: synthetic pointer/wheel input moves the camera where the closed forms say
// (spherical coordinates about the target; inertia sums to 1/(1 - inertia)), real mouse
// input moves it exactly as OGL's Orbit does, and remove() detaches everything.
import { describe, it, expect, beforeEach } from 'vitest';
import { useExtrasPage } from './setup/page.js';

const H = 300; // the canvas's CSS height: drag amounts are per element height
const ROTATE_SPEED = 0.1;
const PAN_SPEED = 0.1;
const INERTIA = 0.85;
const FOV = 35;

const h = useExtrasPage('orbit', { width: 820, height: 320 });
beforeEach(async () => {
  await h.page.evaluate(() => window.extras.reset());
});

const ev = (fn, ...args) => h.page.evaluate(fn, ...args);
const settle = (side = 'ours') => ev((s) => window.extras.update(400, s), side);

/** A drag on our canvas from (x, y) by (dx, dy) in `steps` moves, with a button/modifiers. */
async function drag({
  x = 200,
  y = 150,
  dx = 0,
  dy = 0,
  steps = 6,
  button = 0,
  shiftKey = false,
  pointerType = 'mouse',
}) {
  await ev(
    ({ x, y, dx, dy, steps, button, shiftKey, pointerType }) => {
      const p = window.extras.pointer;
      p('pointerdown', { clientX: x, clientY: y, button, buttons: 1 << button, shiftKey, pointerType });
      for (let i = 1; i <= steps; i++) {
        p('pointermove', {
          clientX: x + (dx * i) / steps,
          clientY: y + (dy * i) / steps,
          button: -1,
          shiftKey,
          pointerType,
        });
      }
      p('pointerup', { clientX: x + dx, clientY: y + dy, button, shiftKey, pointerType });
    },
    { x, y, dx, dy, steps, button, shiftKey, pointerType },
  );
}

/** Camera position for spherical (r, theta, phi) about target t: theta from +z toward +x, phi from +y. */
const spherical = (r, theta, phi, t = [0, 0, 0]) => [
  t[0] + r * Math.sin(phi) * Math.sin(theta),
  t[1] + r * Math.cos(phi),
  t[2] + r * Math.sin(phi) * Math.cos(theta),
];

function expectClose(a, b, tol = 1e-6) {
  expect(a.length).toBe(b.length);
  a.forEach((v, i) => expect(Math.abs(v - b[i]), `component ${i}: ${v} vs ${b[i]}`).toBeLessThan(tol));
}

describe('Orbit with synthetic events', () => {
  it('a horizontal drag turns the camera about +y by the closed-form angle', async () => {
    await drag({ dx: 60 });
    const s = await settle();
    const theta = -(2 * Math.PI * ROTATE_SPEED * 60) / H / (1 - INERTIA);
    expectClose(s.ours.position, spherical(10, theta, Math.PI / 2));
    expect(theta).toBeLessThan(-0.8); // a real turn, not a rounding
  });

  it('a vertical drag changes the polar angle; the camera keeps looking at the target', async () => {
    await drag({ dy: 30 });
    const s = await settle();
    const phi = Math.PI / 2 - (2 * Math.PI * ROTATE_SPEED * 30) / H / (1 - INERTIA);
    expectClose(s.ours.position, spherical(10, 0, phi));
    expect(s.ours.position[1]).toBeGreaterThan(3);
  });

  it('the polar angle is clamped to [minPolarAngle, maxPolarAngle]', async () => {
    await ev(() => window.extras.reset({ options: { minPolarAngle: 1.2, maxPolarAngle: 2 } }));
    await drag({ dy: 200 });
    let s = await settle();
    expectClose(s.ours.position, spherical(10, 0, 1.2));
    await drag({ dy: -600 });
    s = await settle();
    expectClose(s.ours.position, spherical(10, 0, 2));
  });

  it('one-finger touch rotates like the mouse', async () => {
    await drag({ dx: -45, pointerType: 'touch' });
    const s = await settle();
    const theta = (2 * Math.PI * ROTATE_SPEED * 45) / H / (1 - INERTIA);
    expectClose(s.ours.position, spherical(10, theta, Math.PI / 2));
  });

  it('the wheel dollies by 0.95 per step, in and out, and prevents page scrolling', async () => {
    expect(await ev(() => window.extras.wheel(-100))).toBe(true);
    let s = await settle();
    expectClose(s.ours.position, [0, 0, 9.5]);
    await ev(() => {
      for (let i = 0; i < 3; i++) window.extras.wheel(120);
    });
    s = await settle();
    expectClose(s.ours.position, [0, 0, 9.5 / 0.95 ** 3]);
  });

  it('minDistance and maxDistance clamp the dolly', async () => {
    await ev(() => window.extras.reset({ options: { minDistance: 9, maxDistance: 11 } }));
    await ev(() => {
      for (let i = 0; i < 10; i++) window.extras.wheel(-1);
    });
    let s = await settle();
    expectClose(s.ours.position, [0, 0, 9]);
    await ev(() => {
      for (let i = 0; i < 20; i++) window.extras.wheel(1);
    });
    s = await settle();
    expectClose(s.ours.position, [0, 0, 11]);
  });

  it('right-drag and shift+drag pan the target along the camera right/up axes', async () => {
    const perPixel = (2 * PAN_SPEED * 10 * Math.tan(((FOV / 2) * Math.PI) / 180)) / H / (1 - INERTIA);
    await drag({ dx: 30, button: 2 });
    let s = await settle();
    // Dragging right moves the target (and the camera with it) toward -x.
    expectClose(s.ours.target, [-30 * perPixel, 0, 0]);
    expectClose(s.ours.position, [-30 * perPixel, 0, 10]);
    expect(await ev(() => window.extras.contextmenu())).toBe(true);

    await ev(() => window.extras.reset());
    await drag({ dy: 20, shiftKey: true });
    s = await settle();
    expectClose(s.ours.target, [0, 20 * perPixel, 0]);
  });

  it('two-finger pinch zooms; moving both fingers pans', async () => {
    await ev(() => {
      const p = window.extras.pointer;
      const t = { pointerType: 'touch', button: 0 };
      p('pointerdown', { ...t, pointerId: 11, clientX: 150, clientY: 150 });
      p('pointerdown', { ...t, pointerId: 12, clientX: 250, clientY: 150, isPrimary: false });
      // Spread symmetrically from 100 px to 200 px apart: the midpoint returns to where it was.
      p('pointermove', { ...t, pointerId: 11, clientX: 100, clientY: 150 });
      p('pointermove', { ...t, pointerId: 12, clientX: 300, clientY: 150 });
      p('pointerup', { ...t, pointerId: 11, clientX: 100, clientY: 150 });
      p('pointerup', { ...t, pointerId: 12, clientX: 300, clientY: 150 });
    });
    let s = await settle();
    expectClose(s.ours.position, [0, 0, 5]);
    expectClose(s.ours.target, [0, 0, 0]);

    await ev(() => window.extras.reset());
    await ev(() => {
      const p = window.extras.pointer;
      const t = { pointerType: 'touch', button: 0 };
      p('pointerdown', { ...t, pointerId: 21, clientX: 150, clientY: 100 });
      p('pointerdown', { ...t, pointerId: 22, clientX: 250, clientY: 100 });
      // Both fingers 40 px down: the midpoint moves, the distance does not.
      p('pointermove', { ...t, pointerId: 21, clientX: 150, clientY: 140 });
      p('pointermove', { ...t, pointerId: 22, clientX: 250, clientY: 140 });
      p('pointerup', { ...t, pointerId: 21 });
      p('pointerup', { ...t, pointerId: 22 });
    });
    s = await settle();
    const perPixel = (2 * PAN_SPEED * 10 * Math.tan(((FOV / 2) * Math.PI) / 180)) / H / (1 - INERTIA);
    expectClose(s.ours.target, [0, 40 * perPixel, 0]);
    expectClose(s.ours.position, [0, 40 * perPixel, 10]);
  });

  it('enabled = false ignores input', async () => {
    await ev(() => window.extras.setEnabled(false));
    await drag({ dx: 80 });
    expect(await ev(() => window.extras.wheel(-100))).toBe(false);
    const s = await settle();
    expectClose(s.ours.position, [0, 0, 10]);
  });

  it('remove() detaches: later input does nothing, touch-action is restored', async () => {
    expect(await ev(() => window.extras.touchAction())).toBe('none');
    await ev(() => window.extras.remove());
    expect(await ev(() => window.extras.touchAction())).toBe('');
    await drag({ dx: 80 });
    await drag({ dx: 50, button: 2 });
    expect(await ev(() => window.extras.wheel(-100))).toBe(false);
    expect(await ev(() => window.extras.contextmenu())).toBe(false);
    const s = await settle();
    expectClose(s.ours.position, [0, 0, 10], 1e-12);
    expectClose(s.ours.target, [0, 0, 0], 1e-12);
  });

  it('remove() during a drag leaves no listener behind; pointer listeners are passive', async () => {
    const report = await ev(() => window.extras.audit());
    expect(report.left).toEqual([]);
    const types = report.added.map((a) => `${a.on}:${a.type}`).sort();
    expect(types).toEqual(
      [
        'element:contextmenu',
        'element:pointerdown',
        'element:wheel',
        'window:pointercancel',
        'window:pointermove',
        'window:pointerup',
      ].sort(),
    );
    for (const a of report.added) if (a.type.startsWith('pointer')) expect(a.passive, a.type).toBe(true);
    expect(report.added.find((a) => a.type === 'wheel').passive).toBe(false);
  });

  it('the constructor and forcePosition() adopt the camera position', async () => {
    let pos = await ev(() => {
      window.extras.reset({ position: [3, 4, 0] });
      return window.extras.update(50, 'ours').ours.position;
    });
    expectClose(pos, [3, 4, 0], 1e-9);
    // Moved by hand without forcePosition: update() pulls the camera back to its orbit.
    await ev(() => window.extras.place([0, 6, 8], false));
    pos = (await settle()).ours.position;
    expectClose(pos, [3, 4, 0], 1e-9);
    await ev(() => window.extras.place([0, 6, 8], true));
    pos = (await settle()).ours.position;
    expectClose(pos, [0, 6, 8], 1e-9);
  });
});

describe('Orbit vs OGL Orbit with real mouse input', () => {
  async function mouseDrag(x0, y0, dx, dy, button = 'left') {
    await h.page.mouse.move(x0, y0);
    await h.page.mouse.down({ button });
    await h.page.mouse.move(x0 + dx, y0 + dy, { steps: 8 });
    await h.page.mouse.up({ button });
  }

  it('rotate, pan and wheel give the same camera as OGL', async () => {
    for (const [ox, side] of [
      [0, 'ours'],
      [400, 'ogl'],
    ]) {
      await mouseDrag(ox + 200, 150, 70, -25);
      await ev((s) => window.extras.update(3, s), side);
      await mouseDrag(ox + 150, 100, -20, 35, 'right');
      await ev((s) => window.extras.update(3, s), side);
      await h.page.mouse.move(ox + 200, 150);
      await h.page.mouse.wheel({ deltaY: -120 });
      await h.page.mouse.wheel({ deltaY: -120 });
      await ev((s) => window.extras.update(2, s), side);
      await mouseDrag(ox + 100, 200, -40, -10);
    }
    const s = await ev(() => window.extras.update(300));
    expectClose(s.ours.position, s.ogl.position, 1e-9);
    expectClose(s.ours.target, s.ogl.target, 1e-9);
    // It moved: not a trivially equal rest state.
    expect(Math.hypot(s.ours.position[0], s.ours.position[1], s.ours.position[2] - 10)).toBeGreaterThan(1);
    expect(h.problems).toEqual([]);
  });
});
