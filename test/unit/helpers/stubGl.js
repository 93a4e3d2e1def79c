// A stand-in for a WebGL context, for the unit tests that build geometry and meshes without a
// browser: just enough for gyrogl's and OGL's Geometry and Mesh constructors to store their
// attributes (the buffers are empty objects and nothing is drawn).

/**
 * A new stub context: buffer calls that do nothing, the renderer fields the constructors read,
 * and the WebGL constants they use.
 * @returns {any}
 */
export function stubGl() {
  return {
    canvas: {},
    renderer: { bindVertexArray() {}, state: {}, addResource() {} },
    createBuffer: () => ({}),
    bindBuffer() {},
    bufferData() {},
    FLOAT: 5126,
    UNSIGNED_SHORT: 5123,
    UNSIGNED_INT: 5125,
    ARRAY_BUFFER: 34962,
    ELEMENT_ARRAY_BUFFER: 34963,
    STATIC_DRAW: 35044,
    TRIANGLES: 4,
  };
}
