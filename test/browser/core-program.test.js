// Program uniforms, the renderer's state cache, shader and input errors, remove() and
// restore(), in a real WebGL context.
import { describe, it, expect, beforeAll } from 'vitest';
import { openPage, usePage } from './setup/page.js';

const handle = usePage('/test/browser/pages/core-program.html', { waitFor: () => window.coreReady });
const call = (fn, ...args) => handle.page.evaluate((fn, args) => window.core[fn](...args), fn, args);

const GREEN = [0, 255, 0, 255];

describe('core: Program uniforms', () => {
  it.each([2, 1])('every GLSL uniform type reaches the shader (WebGL %i)', async (webgl) => {
    const r = await call('uniformTypes', webgl);
    expect(r.isWebgl2).toBe(webgl === 2);
    // red with the failing check number in blue otherwise
    expect(r.pixel, `first failing check: ${r.pixel[2]}`).toEqual(GREEN);
    expect(r.errors).toEqual([]);
  });

  it('values changed in place (same array) are sent again, unchanged ones give the same picture', async () => {
    const r = await call('inPlaceChanges');
    expect(r.errors).toEqual([]);
    expect(r.pixels[0]).toEqual([0, 64, 128, 255]);
    expect(r.pixels[1]).toEqual([255, 255, 0, 255]);
    expect(r.pixels[2]).toEqual([255, 255, 0, 255]);
  });
});

describe('core: uniform values are compared as the shader gets them', () => {
  it('a float change below float32 resolution is not sent again; one above it, and an int change, are', async () => {
    const r = await call('float32Changes');
    expect(r.errors).toEqual([]);
    expect(r.steps.below).toEqual({ uniform1f: 0, uniform2fv: 0, uniform1i: 0 });
    expect(r.steps.above).toEqual({ uniform1f: 1, uniform2fv: 1, uniform1i: 0 });
    expect(r.steps.int).toEqual({ uniform1f: 0, uniform2fv: 0, uniform1i: 1 });
    expect(r.steps.intSame).toEqual({ uniform1f: 0, uniform2fv: 0, uniform1i: 0 });
    // uA, uB and uI reach the shader: (0.1, 0.25, 0.5, 2) in bytes, alpha clamped to 1
    expect(r.pixel).toEqual([26, 64, 128, 255]);
  });
});

describe('core: the state cache skips redundant GL calls', () => {
  let r;
  beforeAll(async () => {
    r = await call('stateCache');
  });

  it('first frame sets what it needs', () => {
    const f = r.frames.first;
    expect(f.useProgram).toBe(1);
    expect(f.drawElements).toBe(1);
    expect(f.uniformMatrix4fv).toBe(2); // modelViewMatrix, projectionMatrix
    expect(f.uniformMatrix3fv).toBe(1); // normalMatrix
    expect(f.texImage2D).toBe(1);
    expect(f.viewport).toBe(1);
    expect(f.depthFunc).toBe(1); // LEQUAL differs from the context's default LESS
    expect(r.cachedState.depthFunc).toBe(true);
    expect(r.errors).toEqual([]);
  });

  it('an unchanged second frame only clears and draws', () => {
    const f = r.frames.unchanged;
    expect(f.clear).toBe(1);
    expect(f.drawElements).toBe(1);
    const others = Object.entries(f).filter(([k, n]) => n !== 0 && k !== 'clear' && k !== 'drawElements');
    expect(others).toEqual([]);
  });

  it('a rotation re-sends exactly the matrices that changed', () => {
    const f = r.frames.rotated;
    expect(f.uniformMatrix4fv).toBe(1); // modelViewMatrix; projection unchanged
    expect(f.uniformMatrix3fv).toBe(1); // normalMatrix
    expect(f.useProgram).toBe(0);
    expect(f.bindTexture).toBe(0);
    expect(f.bindVertexArray).toBe(0);
    expect(f.enable + f.disable).toBe(0);
  });

  it('with an opaque and a transparent program, each frame switches program twice and blending on and off once', () => {
    const f = r.frames.twoPrograms;
    expect(f.useProgram).toBe(2);
    expect(f.enable).toBe(1);
    expect(f.disable).toBe(1);
    expect(f.blendFunc + f.blendFuncSeparate).toBe(0); // the factors stay cached
    expect(f.drawElements).toBe(2);
    expect(f.depthFunc + f.cullFace + f.frontFace + f.viewport + f.texImage2D).toBe(0);
  });

  it('renderer.enable/disable twice calls GL once each', () => {
    expect(r.frames.enableTwice.enable).toBe(1);
    expect(r.frames.enableTwice.disable).toBe(1);
  });
});

describe('core: shader errors', () => {
  it('a broken vertex shader throws with stage, log and numbered source; GL objects deleted', async () => {
    const r = await call('brokenShader', 'vertex');
    expect(r.error).not.toBeNull();
    expect(r.error.isError).toBe(true);
    expect(r.error.stage).toBe('vertex');
    expect(r.error.log).toMatch(/positon/);
    expect(r.error.line).toBe(6);
    // lines 3..8 around line 6, the failing one marked
    expect(r.error.source).toMatch(/^> 6:\s+gl_Position = vec4\(positon/m);
    expect(r.error.source).toMatch(/^ {2}5:\s+vPos = position;/m);
    expect(r.error.source).toMatch(/^ {2}3:/m);
    expect(r.error.source).not.toMatch(/^ {2}2:/m);
    expect(r.error.message).toContain('vertex shader failed to compile at line 6');
    expect(r.error.message).toContain(r.error.log);
    expect(r.error.message).toContain(r.error.source);
    expect(r.shadersMade).toBeGreaterThan(0);
    expect(r.shadersAlive).toBe(0);
    expect(r.programsAlive).toBe(0);
    expect(r.errors).toEqual([]);
  });

  it('a broken fragment shader throws with stage fragment; both shaders deleted', async () => {
    const r = await call('brokenShader', 'fragment');
    expect(r.error.stage).toBe('fragment');
    expect(r.error.log.length).toBeGreaterThan(0);
    expect(r.error.line).toBeGreaterThanOrEqual(6);
    expect(r.error.line).toBeLessThanOrEqual(7);
    expect(r.error.source).toMatch(new RegExp(`^> ${r.error.line}:`, 'm'));
    expect(r.error.source).toContain('vec3 c = uColor');
    expect(r.shadersMade).toBe(2);
    expect(r.shadersAlive).toBe(0);
    expect(r.programsAlive).toBe(0);
  });

  it('a link failure throws with stage link; program and shaders deleted', async () => {
    const r = await call('brokenShader', 'link');
    expect(r.error.stage).toBe('link');
    expect(r.error.log).toMatch(/vValue/);
    expect(r.error.message).toMatch(/link failed/);
    expect(r.shadersMade).toBe(2);
    expect(r.programsMade).toBe(1);
    expect(r.shadersAlive).toBe(0);
    expect(r.programsAlive).toBe(0);
  });

  it('a failed setShaders keeps the old program; a good one replaces it', async () => {
    const r = await call('failedRecompile');
    expect(r.stage).toBe('fragment');
    expect(r.before).toEqual([0, 0, 255, 255]);
    expect(r.after).toEqual([0, 0, 255, 255]);
    expect(r.recompiled).toEqual([255, 0, 0, 255]);
    expect(r.errors).toEqual([]);
  });
});

describe('core: Renderer', () => {
  it('dpr scales the drawing buffer, setSize resizes, the viewport follows; only gl.renderer and the replayed setters are added', async () => {
    const r = await call('sizes');
    expect(r.first).toEqual([60, 40, '30px', '20px']);
    expect(r.resized).toEqual([80, 20, '40px', '10px', 40, 10]);
    expect(r.viewport).toEqual([0, 0, 80, 20]);
    expect(r.corner).toEqual([255, 255, 0, 255]);
    expect(r.backReference).toBe(true);
    // OGL's back-reference, and the wrapped setters the renderer replays after a context loss.
    expect([...r.ownKeys].sort()).toEqual(
      ['renderer', 'clearColor', 'clearDepth', 'clearStencil', 'colorMask', 'depthMask', 'blendColor', 'lineWidth'].sort(),
    );
    expect(r.errors).toEqual([]);
  });

  // outsideNotCulled sits at z = 0, between the two opaque ones in depth.
  it('draws opaque front to back, then transparent back to front, then UI; culls and hides', async () => {
    const r = await call('renderList');
    expect(r.order).toEqual(['opaqueNear', 'outsideNotCulled', 'opaqueFar', 'glassFar', 'glassNear', 'ui']);
    expect(r.errors).toEqual([]);
  });
});

describe('core: Geometry instancing', () => {
  it.each([2, 1])(
    'an instanced attribute draws one triangle per instance; setInstancedCount limits (WebGL %i)',
    async (webgl) => {
      const r = await call('instancing', webgl);
      const G = [0, 255, 0, 255];
      const K = [0, 0, 0, 255];
      expect(r.isInstanced).toBe(true);
      expect(r.both).toEqual([G, G, K]);
      expect(r.one).toEqual([G, K]);
      expect(r.errors).toEqual([]);
    },
  );
});

describe('core: errors at the boundaries', () => {
  let r;
  beforeAll(async () => {
    r = await call('inputErrors');
  });
  it('no WebGL: a clear Error after trying webgl2 and webgl', () => {
    expect(r.asked).toEqual(['webgl2', 'webgl']);
    expect(r.noWebgl).toBe('gyrogl Renderer: WebGL is not available in this browser (tried webgl2, webgl)');
  });
  it('bad Geometry, Mesh, Program and Texture input names the field', () => {
    expect(r.plainArray).toBe(
      "TypeError: gyrogl Geometry: attribute 'position' data is an array of length 3; expected a typed array such as Float32Array",
    );
    expect(r.badLength).toBe(
      "RangeError: gyrogl Geometry: attribute 'position' has 7 values; expected a multiple of its size 3",
    );
    expect(r.noData).toBe(
      "TypeError: gyrogl Geometry: attribute 'uv' data is undefined; expected a typed array such as Float32Array",
    );
    expect(r.meshNoGl).toBe(
      'TypeError: gyrogl Mesh: gl is undefined; expected the WebGL context of a Renderer (renderer.gl)',
    );
    expect(r.meshNoGeometry).toBe("TypeError: gyrogl Mesh: option 'geometry' is undefined; expected a Geometry");
    expect(r.programNoVertex).toBe(
      "TypeError: gyrogl Program: option 'vertex' is undefined; expected a non-empty GLSL source string",
    );
    expect(r.textureNoSize).toMatch(/typed-array image but no width\/height/);
    expect(r.errors).toEqual([]);
  });
});

describe('core: remove() and restore()', () => {
  it('Mesh.remove and Texture.remove delete buffers, vertex arrays, program and texture', async () => {
    const r = await call('removal');
    expect(r.drawn).toEqual([255, 0, 0, 255]);
    expect(r.vaoCount).toBe(1);
    expect(r.before).toEqual({ buffers: [true, true], vaos: [true], program: true, texture: true });
    expect(r.after).toEqual({ buffers: [false, false], vaos: [false], program: false, texture: false });
    expect(r.detached).toBe(true);
    expect(r.keptData).toBe(6);
    expect(r.errors).toEqual([]);
  });

  it('after a lost and restored context, restore() rebuilds geometry, program and texture', async () => {
    const r = await call('contextRestore');
    expect(r.before).toEqual([10, 200, 30, 255]);
    expect(r.after).toEqual(r.before);
    expect(r.errors).toEqual([]);
  });

  it('WebGL 1 without vertex array objects still draws two meshes right', async () => {
    const r = await call('withoutVAO');
    expect(r.isWebgl2).toBe(false);
    expect(r.hasVAO).toBe(false);
    expect(r.left).toEqual([255, 0, 0, 255]);
    expect(r.right).toEqual([0, 0, 255, 255]);
    expect(r.errors).toEqual([]);
  });

  it('logged no page errors or warnings', () => {
    expect(handle.problems).toEqual([]);
  });
});

describe('core: a missing uniform', () => {
  it('draws anyway and warns once (not every frame)', async () => {
    const own = await openPage('/test/browser/pages/core-program.html', { waitFor: () => window.coreReady });
    try {
      const r = await own.page.evaluate(() => window.core.missingUniform());
      expect(r.errors).toEqual([]);
      expect(r.pixel).toEqual([0, 0, 0, 255]);
      // One warning, however many frames (the collector adds where it came from).
      expect(own.problems).toHaveLength(1);
      expect(own.problems[0]).toMatch(/^console\.warn: gyrogl Program: active uniform 'uColor' has not been supplied( \(at .*\))?$/);
    } finally {
      await own.close();
    }
  });
});
