// Raw WebGL 2, the floor: the same shader and buffers, state set once, and per airplane
// only what must change: its modelView and normal matrices and the draw call. The model
// matrix T(p) · Ry(a) · Rx(TILT) is written in closed form (docs/lesson.md#elementary-rotations) into scratch
// Float32Arrays; no objects are made per frame. With `sceneMath` (scene-floor.js) the loop
// also does, per airplane, the math a scene graph must do (see floorMath below).
import { VERTEX, FRAGMENT, TILT, FOV, rate, layout } from './common.js';

function compile(gl, type, src) {
  const s = gl.createShader(type);
  gl.shaderSource(s, src);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
  return s;
}

/**
 * @param {any} options the harness's setup options
 * @param {boolean} sceneMath add the per-mesh math of a scene graph (the floor)
 */
export function rawScene({ canvas, width, height, n, model, image, range }, sceneMath) {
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
  if (sceneMath) {
    const math = floorMath(model, view, proj);
    return {
      gl,
      frame(t) {
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
        math.frame();
        for (let i = 0; i < n; i++) {
          if (!math.mesh(TILT, t * rate(i), positions, i, mv, nm)) continue;
          gl.uniformMatrix4fv(locMV, false, mv);
          gl.uniformMatrix3fv(locN, false, nm);
          gl.drawArrays(gl.TRIANGLES, 0, count);
        }
      },
    };
  }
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

export const setup = (options) => rawScene(options, false);

/**
 * The per-mesh math of a scene graph, written out with no library and no allocation: per
 * frame the projection-view product and its six frustum planes; per mesh Euler angles (y-x-z)
 * to a quaternion by half angles, the TRS model matrix from it, modelView = view · model (the
 * general product), the normal matrix (inverse transpose of its 3×3, by cofactors), the
 * bounding-sphere test against the planes, the depth for sorting, and the copies to the
 * float32 uniforms. What gyrogl does on top of this is its own bookkeeping.
 * @param {{position: number[]}} model
 * @param {Float64Array} view
 * @param {Float32Array} proj
 */
function floorMath(model, view, proj) {
  // Bounding sphere of the model (centre of the box, largest distance).
  const p = model.position;
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      lo[k] = Math.min(lo[k], p[i + k]);
      hi[k] = Math.max(hi[k], p[i + k]);
    }
  }
  const c = [0, 1, 2].map((k) => (lo[k] + hi[k]) / 2);
  let radius = 0;
  for (let i = 0; i < p.length; i += 3) radius = Math.max(radius, Math.hypot(p[i] - c[0], p[i + 1] - c[1], p[i + 2] - c[2]));
  const world = new Float64Array(16);
  const mv64 = new Float64Array(16);
  const pv = new Float64Array(16);
  const planes = new Float64Array(24);
  // Kept where the loop cannot drop it (a scene graph stores it on the mesh).
  let depth = 0;
  return {
    get depth() {
      return depth;
    },
    frame() {
      // pv = proj · view, and the planes of the clip volume (rows of pv added and subtracted).
      for (let col = 0; col < 4; col++) {
        for (let r = 0; r < 4; r++) {
          pv[col * 4 + r] = proj[r] * view[col * 4] + proj[4 + r] * view[col * 4 + 1] + proj[8 + r] * view[col * 4 + 2] + proj[12 + r] * view[col * 4 + 3];
        }
      }
      for (let k = 0; k < 6; k++) {
        const row = k >> 1;
        const sign = k & 1 ? -1 : 1;
        let len = 0;
        for (let j = 0; j < 4; j++) {
          planes[k * 4 + j] = pv[j * 4 + 3] + sign * pv[j * 4 + row];
          if (j < 3) len += planes[k * 4 + j] ** 2;
        }
        len = Math.sqrt(len);
        for (let j = 0; j < 4; j++) planes[k * 4 + j] /= len;
      }
    },
    /** Fills mv and nm for airplane i; false when it is outside the frustum. */
    mesh(ax, ay, positions, i, mv, nm) {
      // q = qy(ay) · qx(ax), half angles (docs/lesson.md#quaternions); z = 0.
      const cx = Math.cos(ax / 2), sx = Math.sin(ax / 2); // prettier-ignore
      const cy = Math.cos(ay / 2), sy = Math.sin(ay / 2); // prettier-ignore
      const qx = cy * sx, qy = sy * cx, qz = -sy * sx, qw = cy * cx; // prettier-ignore
      // T · R(q) · S(1), column-major (docs/lesson.md#quaternion-matrix).
      const x2 = qx + qx, y2 = qy + qy, z2 = qz + qz; // prettier-ignore
      const xx = qx * x2, xy = qx * y2, xz = qx * z2, yy = qy * y2, yz = qy * z2, zz = qz * z2; // prettier-ignore
      const wx = qw * x2, wy = qw * y2, wz = qw * z2; // prettier-ignore
      world[0] = 1 - (yy + zz); world[1] = xy + wz; world[2] = xz - wy; world[3] = 0; // prettier-ignore
      world[4] = xy - wz; world[5] = 1 - (xx + zz); world[6] = yz + wx; world[7] = 0; // prettier-ignore
      world[8] = xz + wy; world[9] = yz - wx; world[10] = 1 - (xx + yy); world[11] = 0; // prettier-ignore
      world[12] = positions[i * 3]; world[13] = positions[i * 3 + 1]; world[14] = positions[i * 3 + 2]; world[15] = 1; // prettier-ignore
      // Bounding sphere in world space against the six planes (unit scale: same radius).
      const wcx = world[0] * c[0] + world[4] * c[1] + world[8] * c[2] + world[12];
      const wcy = world[1] * c[0] + world[5] * c[1] + world[9] * c[2] + world[13];
      const wcz = world[2] * c[0] + world[6] * c[1] + world[10] * c[2] + world[14];
      for (let k = 0; k < 24; k += 4) {
        if (planes[k] * wcx + planes[k + 1] * wcy + planes[k + 2] * wcz + planes[k + 3] < -radius) return false;
      }
      // Depth of the origin in clip space, for sorting.
      const w = pv[3] * world[12] + pv[7] * world[13] + pv[11] * world[14] + pv[15] || 1;
      depth = (pv[2] * world[12] + pv[6] * world[13] + pv[10] * world[14] + pv[14]) / w;
      // modelView = view · world, the general product.
      for (let col = 0; col < 16; col += 4) {
        const b0 = world[col], b1 = world[col + 1], b2 = world[col + 2], b3 = world[col + 3]; // prettier-ignore
        for (let r = 0; r < 4; r++) mv64[col + r] = view[r] * b0 + view[4 + r] * b1 + view[8 + r] * b2 + view[12 + r] * b3;
      }
      // Normal matrix: inverse transpose of the 3×3 of modelView, by cofactors.
      const a00 = mv64[0], a01 = mv64[1], a02 = mv64[2]; // prettier-ignore
      const a10 = mv64[4], a11 = mv64[5], a12 = mv64[6]; // prettier-ignore
      const a20 = mv64[8], a21 = mv64[9], a22 = mv64[10]; // prettier-ignore
      const c00 = a11 * a22 - a12 * a21, c01 = a12 * a20 - a10 * a22, c02 = a10 * a21 - a11 * a20; // prettier-ignore
      const det = a00 * c00 + a01 * c01 + a02 * c02;
      // Columns c1 × c2, c2 × c0, c0 × c1 of the 3×3, over its determinant.
      const k = 1 / det;
      nm[0] = c00 * k;
      nm[1] = c01 * k;
      nm[2] = c02 * k;
      nm[3] = (a21 * a02 - a22 * a01) * k;
      nm[4] = (a22 * a00 - a20 * a02) * k;
      nm[5] = (a20 * a01 - a21 * a00) * k;
      nm[6] = (a01 * a12 - a02 * a11) * k;
      nm[7] = (a02 * a10 - a00 * a12) * k;
      nm[8] = (a00 * a11 - a01 * a10) * k;
      for (let j = 0; j < 16; j++) mv[j] = mv64[j];
      return true;
    },
  };
}
