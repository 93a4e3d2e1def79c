// Raw WebGL 2, the floor: the same shader and buffers, state set once, and per airplane
// only what must change: its modelView and normal matrices and the draw call. The model
// matrix T(p) · Ry(a) · Rx(TILT) is written in closed form (docs/lesson.md#elementary-rotations) into scratch
// Float32Arrays; no objects are made per frame.
import { VERTEX, FRAGMENT, TILT, FOV, rate, layout } from './common.js';

function compile(gl, type, src) {
  const s = gl.createShader(type);
  gl.shaderSource(s, src);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
  return s;
}

export function setup({ canvas, width, height, n, model, image, range }) {
  canvas.width = width;
  canvas.height = height;
  canvas.style.width = width + 'px';
  canvas.style.height = height + 'px';
  const gl = canvas.getContext('webgl2', { antialias: false, alpha: false, premultipliedAlpha: false });
  const program = gl.createProgram();
  gl.attachShader(program, compile(gl, gl.VERTEX_SHADER, VERTEX));
  gl.attachShader(program, compile(gl, gl.FRAGMENT_SHADER, FRAGMENT));
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
  gl.useProgram(program);

  const vao = gl.createVertexArray();
  gl.bindVertexArray(vao);
  for (const [name, size] of [['position', 3], ['normal', 3], ['uv', 2]]) {
    const loc = gl.getAttribLocation(program, name);
    const buf = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, buf);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(model[name]), gl.STATIC_DRAW);
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, size, gl.FLOAT, false, 0, 0);
  }
  const count = range || model.position.length / 3;

  const tex = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, true);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, gl.RGBA, gl.UNSIGNED_BYTE, image);
  gl.generateMipmap(gl.TEXTURE_2D);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST_MIPMAP_LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  gl.uniform1i(gl.getUniformLocation(program, 'tMap'), 0);

  const { positions, distance, far } = layout(n);
  // Perspective projection (OpenGL clip space), column-major.
  const near = 0.5;
  const f = 1 / Math.tan(((FOV / 2) * Math.PI) / 180);
  const proj = new Float32Array(16);
  proj[0] = f / (width / height);
  proj[5] = f;
  proj[10] = (far + near) / (near - far);
  proj[11] = -1;
  proj[14] = (2 * far * near) / (near - far);
  gl.uniformMatrix4fv(gl.getUniformLocation(program, 'projectionMatrix'), false, proj);
  const locMV = gl.getUniformLocation(program, 'modelViewMatrix');
  const locN = gl.getUniformLocation(program, 'normalMatrix');
  // The view matrix of a camera at (0, 0, distance) looking down -z.
  const view = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -distance, 1]);

  gl.viewport(0, 0, width, height);
  gl.enable(gl.DEPTH_TEST);
  gl.depthFunc(gl.LEQUAL);
  gl.enable(gl.CULL_FACE);
  gl.clearColor(0, 0, 0, 1);

  const mv = new Float32Array(16);
  const nm = new Float32Array(9);
  const cb = Math.cos(TILT);
  const sb = Math.sin(TILT);
  return {
    gl,
    frame(t) {
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      for (let i = 0; i < n; i++) {
        const a = t * rate(i);
        const ca = Math.cos(a);
        const sa = Math.sin(a);
        // Ry(a) · Rx(b), columns (docs/lesson.md#elementary-rotations)
        const m00 = ca, m10 = 0, m20 = -sa; // prettier-ignore
        const m01 = sa * sb, m11 = cb, m21 = ca * sb; // prettier-ignore
        const m02 = sa * cb, m12 = -sb, m22 = ca * cb; // prettier-ignore
        const px = positions[i * 3];
        const py = positions[i * 3 + 1];
        const pz = positions[i * 3 + 2];
        // modelView = view · model, general 4x4 product with model's last row (0, 0, 0, 1)
        for (let r = 0; r < 4; r++) {
          const v0 = view[r];
          const v1 = view[4 + r];
          const v2 = view[8 + r];
          const v3 = view[12 + r];
          mv[r] = v0 * m00 + v1 * m10 + v2 * m20;
          mv[4 + r] = v0 * m01 + v1 * m11 + v2 * m21;
          mv[8 + r] = v0 * m02 + v1 * m12 + v2 * m22;
          mv[12 + r] = v0 * px + v1 * py + v2 * pz + v3;
        }
        // No scale anywhere: the normal matrix is the rotation part of modelView.
        nm[0] = mv[0];
        nm[1] = mv[1];
        nm[2] = mv[2];
        nm[3] = mv[4];
        nm[4] = mv[5];
        nm[5] = mv[6];
        nm[6] = mv[8];
        nm[7] = mv[9];
        nm[8] = mv[10];
        gl.uniformMatrix4fv(locMV, false, mv);
        gl.uniformMatrix3fv(locN, false, nm);
        gl.drawArrays(gl.TRIANGLES, 0, count);
      }
    },
  };
}
