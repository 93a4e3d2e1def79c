// Counts live WebGL objects per context by wrapping the create*/delete* methods of the context
// prototypes (and of OES_vertex_array_object), installed by the test page before any library
// code runs. The library under test knows nothing of it: this is the independent oracle for
// "every GL object made was freed" and "every GL object was made again after a restore".

/** The kinds counted, with their create and delete method names. */
const KINDS = {
  buffer: ['createBuffer', 'deleteBuffer'],
  texture: ['createTexture', 'deleteTexture'],
  program: ['createProgram', 'deleteProgram'],
  shader: ['createShader', 'deleteShader'],
  framebuffer: ['createFramebuffer', 'deleteFramebuffer'],
  renderbuffer: ['createRenderbuffer', 'deleteRenderbuffer'],
  vertexArray: ['createVertexArray', 'deleteVertexArray'],
};

/** @type {WeakMap<object, {live: Record<string, Set<object>>, created: Record<string, number>, deleted: Record<string, number>}>} */
const books = new WeakMap();

function book(gl) {
  let b = books.get(gl);
  if (!b) {
    b = { live: {}, created: {}, deleted: {} };
    for (const kind in KINDS) {
      b.live[kind] = new Set();
      b.created[kind] = 0;
      b.deleted[kind] = 0;
    }
    books.set(gl, b);
  }
  return b;
}

function wrap(target, create, del, kind, glOf) {
  const originalCreate = target[create];
  const originalDelete = target[del];
  if (typeof originalCreate !== 'function') return;
  target[create] = function (...args) {
    const object = originalCreate.apply(this, args);
    const gl = glOf(this);
    // A lost context hands out null or (newer browsers) an object that is dead from birth:
    // nothing was made.
    if (object && !gl.isContextLost()) {
      const b = book(gl);
      b.live[kind].add(object);
      b.created[kind]++;
    }
    return object;
  };
  target[del] = function (object) {
    if (object) {
      const b = book(glOf(this));
      if (b.live[kind].delete(object)) b.deleted[kind]++;
    }
    return originalDelete.call(this, object);
  };
}

let installed = false;

/** Wraps the methods once. Call before creating any context. */
export function installCounter() {
  if (installed) return;
  installed = true;
  const extOwner = new WeakMap();
  for (const Ctx of [globalThis.WebGLRenderingContext, globalThis.WebGL2RenderingContext]) {
    if (!Ctx) continue;
    const proto = Ctx.prototype;
    for (const kind in KINDS) {
      if (Object.prototype.hasOwnProperty.call(proto, KINDS[kind][0])) {
        wrap(proto, KINDS[kind][0], KINDS[kind][1], kind, (gl) => gl);
      }
    }
    const getExtension = proto.getExtension;
    const seen = new WeakSet();
    proto.getExtension = function (name) {
      const ext = getExtension.call(this, name);
      if (ext && name === 'OES_vertex_array_object' && !seen.has(ext)) {
        seen.add(ext);
        extOwner.set(ext, this);
        wrap(ext, 'createVertexArrayOES', 'deleteVertexArrayOES', 'vertexArray', (e) => extOwner.get(e));
      }
      return ext;
    };
  }
}

/**
 * Live objects of a context by kind (made and not deleted).
 * @param {WebGLRenderingContext} gl
 * @returns {Record<string, number>}
 */
export function liveCounts(gl) {
  const b = book(gl);
  const out = {};
  for (const kind in KINDS) out[kind] = b.live[kind].size;
  return out;
}

/**
 * Objects made so far by kind.
 * @param {WebGLRenderingContext} gl
 * @returns {Record<string, number>}
 */
export function createdCounts(gl) {
  return { ...book(gl).created };
}

/**
 * Forgets the live objects of a context (after a context loss, they died without delete calls).
 * @param {WebGLRenderingContext} gl
 */
export function forgetLive(gl) {
  const b = book(gl);
  for (const kind in KINDS) b.live[kind].clear();
}
