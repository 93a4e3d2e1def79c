// Resource lifetime: remove() on Geometry, Program, Texture, Mesh (and RenderTarget) frees
// every GL object. The oracle is a counter of live GL objects wrapped around the context's
// create*/delete* methods by the test page (lifetime-counter.js), not the library.
import { describe, it, expect } from 'vitest';
import { usePage } from './setup/page.js';

const handle = usePage('/test/browser/pages/lifetime.html', { waitFor: () => window.lifetimeReady });

const run = (name, arg) => handle.page.evaluate((name, arg) => window.lifetime[name](arg), name, arg);
const total = (live) => Object.values(live).reduce((a, b) => a + b, 0);
/** The same live GL objects, registry size and centre pixel as `first`, and no GL error. */
function expectAsFirst(now, first) {
  expect(now.live).toEqual(first.live);
  expect(now.registry).toBe(first.registry);
  expect(now.pixel).toEqual(first.pixel);
  expect(now.errors).toEqual([]);
}

function checkMany(r, { count, ownProgram }) {
  const { start, shared, removed, end } = r.stages;
  expect(r.made).toBe(count);
  for (const s of [start, shared, removed, end]) expect(s.errors).toEqual([]);
  expect(r.peak.errors).toEqual([]);
  // The counter saw the objects being made: per mesh 3 buffers (position, uv, index), one
  // texture and one vertex array object; per own program one program and two shaders.
  const n = r.peak.meshes;
  const grew = (kind) => r.peak.live[kind] - shared.live[kind];
  expect(grew('buffer')).toBe(3 * n);
  expect(grew('texture')).toBe(n);
  expect(grew('vertexArray')).toBe(n);
  expect(grew('program')).toBe(ownProgram ? n : 0);
  expect(grew('shader')).toBe(ownProgram ? 2 * n : 0);
  expect(r.peak.registry - shared.registry).toBe((ownProgram ? 3 : 2) * n);
  // The meshes drew: each quad covers about 5×5 pixels of the 256×256 canvas, none overlap,
  // and no texel is black.
  expect(r.pixel).toBeGreaterThan(9 * n);
  expect(r.pixel).toBeLessThan(49 * n);
  // Every object made for the meshes was deleted ...
  expect(removed.live).toEqual(shared.live);
  expect(removed.registry).toBe(shared.registry);
  expect(r.created.buffer).toBeGreaterThanOrEqual(3 * count);
  // ... and after the shared program too, the context is back where it started.
  expect(end.live).toEqual(start.live);
  expect(end.registry).toBe(start.registry);
  expect(handle.problems).toEqual([]);
}

describe('remove() frees every GL object', () => {
  it('1,000 meshes with their own geometry and texture and a shared program (WebGL 2)', async () => {
    const r = await run('manyMeshes', { count: 1000, ownProgram: false });
    checkMany(r, { count: 1000, ownProgram: false });
  });

  it('1,000 meshes with their own geometry, texture and program (WebGL 2)', async () => {
    const r = await run('manyMeshes', { count: 1000, ownProgram: true, batch: 200 });
    checkMany(r, { count: 1000, ownProgram: true });
  }, 180_000);

  it('300 meshes with their own geometry, texture and program (WebGL 1, OES_vertex_array_object)', async () => {
    const r = await run('manyMeshes', { count: 300, ownProgram: true, webgl: 1, batch: 100 });
    checkMany(r, { count: 300, ownProgram: true });
  }, 120_000);

  it('Polyline, AxesHelper, GridHelper, Box, Sphere, InstancedMesh and RenderTargets leave nothing behind', async () => {
    const r = await run('extras');
    for (const [name, c] of Object.entries(r.results)) {
      // Each case made GL objects, so the comparison below is not empty.
      expect(total(c.during.live) - total(c.before.live), name).toBeGreaterThan(0);
      expect(c.during.registry, name).toBeGreaterThan(c.before.registry);
      expect(c.after.live, name).toEqual(c.before.live);
      expect(c.after.registry, name).toBe(c.before.registry);
      expect(c.children, name).toBe(0);
      expect(c.errors, name).toEqual([]);
    }
    // Render targets own framebuffers and renderbuffers, counted too.
    const rt = r.results.renderTargets;
    expect(rt.during.live.framebuffer - rt.before.live.framebuffer).toBe(5);
    expect(rt.during.live.renderbuffer - rt.before.live.renderbuffer).toBe(4);
    expect(rt.during.live.texture - rt.before.live.texture).toBe(7);
    expect(r.end.live).toEqual(r.start.live);
    expect(r.end.registry).toBe(r.start.registry);
    expect(handle.problems).toEqual([]);
  });

  it('the loaded airplane (loadModel + loadTexture) is freed by mesh.remove() and texture.remove()', async () => {
    const r = await run('airplane');
    expect(r.during.live.buffer - r.start.live.buffer).toBe(3);
    expect(r.during.live.texture - r.start.live.texture).toBe(1);
    expect(r.during.live.program - r.start.live.program).toBe(1);
    expect(r.end.live).toEqual(r.start.live);
    expect(r.end.registry).toBe(r.start.registry);
    expect(r.end.errors).toEqual([]);
    expect(handle.problems).toEqual([]);
  });

  it('restore() on a live context replaces the GL objects without leaking; remove() + restore() brings them back', async () => {
    const r = await run('manualRestore');
    expect(r.first.pixel.slice(0, 3)).not.toEqual([0, 0, 0]);
    expectAsFirst(r.restored, r.first);
    // Removed: only the renderer's own objects are left (none), and the registry is empty.
    expect(total(r.removed.live)).toBe(0);
    expect(r.removed.registry).toBe(0);
    expect(r.useAfterRemove).toMatch(/was removed/);
    expectAsFirst(r.back, r.first);
    expect(handle.problems).toEqual([]);
  });

  it('a constructor that throws leaves no GL objects and no registry entry behind', async () => {
    const r = await run('failedConstructors');
    expect(r.messages).toHaveLength(2);
    expect(r.messages[0]).toMatch(/attribute 'normal'.*typed array/);
    expect(r.messages[1]).toMatch(/fragment shader failed to compile/);
    expect(r.end.live).toEqual(r.start.live);
    expect(r.end.registry).toBe(r.start.registry);
    expect(r.end.errors).toEqual([]);
  });
});
