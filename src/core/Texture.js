// A GL texture fed from an image, canvas, video, ImageBitmap or typed array, uploaded lazily
// when a program uses it. OGL 1.0.11-compatible API and defaults.
import { checkContext } from './checkContext.js';

// Shown while there is no image yet: one transparent black texel.
const EMPTY_PIXEL = /* @__PURE__ */ new Uint8Array(4);

// The sampling parameters applyParameters keeps in step with the GL texture: the field of
// this texture (and of its state) and the GL parameter it sets (TEXTURE_WRAP_R, WebGL 2 only,
// and the anisotropy are set apart).
const SAMPLING = [
  ['minFilter', 'TEXTURE_MIN_FILTER'],
  ['magFilter', 'TEXTURE_MAG_FILTER'],
  ['wrapS', 'TEXTURE_WRAP_S'],
  ['wrapT', 'TEXTURE_WRAP_T'],
];

/**
 * @param {number} n
 * @returns {boolean}
 */
function isPowerOf2(n) {
  return n > 0 && (n & (n - 1)) === 0;
}

let ID = 1;

/**
 * What a Texture can be fed: an image-like source, six of them for a cube map, a typed array
 * (with `width` and `height` given in the options), or a compressed-texture mip list.
 * @typedef {TexImageSource | TexImageSource[] | ArrayBufferView | ({isCompressedTexture?: boolean} & {data: ArrayBufferView, width: number, height: number}[])} TextureImage
 */

/**
 * Options of {@link Texture}; the defaults are OGL's.
 * @typedef {object} TextureOptions
 * @property {TextureImage} [image]
 * @property {number} [target=gl.TEXTURE_2D]
 * @property {number} [type=gl.UNSIGNED_BYTE]
 * @property {number} [format=gl.RGBA]
 * @property {number} [internalFormat=format]
 * @property {number} [wrapS=gl.CLAMP_TO_EDGE]
 * @property {number} [wrapT=gl.CLAMP_TO_EDGE]
 * @property {number} [wrapR=gl.CLAMP_TO_EDGE] WebGL 2 only
 * @property {boolean} [generateMipmaps] default: true for TEXTURE_2D
 * @property {number} [minFilter] default: gl.NEAREST_MIPMAP_LINEAR with mipmaps, else gl.LINEAR (OGL's choice)
 * @property {number} [magFilter=gl.LINEAR]
 * @property {boolean} [premultiplyAlpha=false]
 * @property {number} [unpackAlignment=4]
 * @property {boolean} [flipY] default: true for TEXTURE_2D (and TEXTURE_3D), so that uv (0, 0) is the image's bottom left. Ignored by browsers for ImageBitmap (use createImageBitmap's imageOrientation).
 * @property {number} [anisotropy=0] clamped to the device maximum
 * @property {number} [level=0] mip level uploaded to
 * @property {number} [width] for typed-array images and render targets
 * @property {number} [height=width]
 * @property {number} [length=1] depth of 3D and array textures
 */

/**
 * A texture. Set `texture.image = img` (or `needsUpdate = true` after changing the image's
 * pixels) and it is uploaded the next time a program uses it; until then a 1×1 transparent
 * texel stands in. With WebGL 1, an image whose sides are not powers of two gets no mipmaps,
 * clamp-to-edge wrapping and linear filtering (WebGL 1 cannot sample it otherwise).
 * @example
 * const texture = new Texture(gl);
 * const img = new Image();
 * img.onload = () => (texture.image = img);
 * img.src = 'airplane.png';
 */
export class Texture {
  /**
   * @param {import('./Renderer.js').GLContext} gl the context of a {@link Renderer}
   * @param {TextureOptions} [options]
   */
  constructor(gl, options = {}) {
    checkContext('Texture', gl);
    // Read after the check: the defaults come from gl.
    const {
      image,
      target = gl.TEXTURE_2D,
      type = gl.UNSIGNED_BYTE,
      format = gl.RGBA,
      internalFormat = format,
      wrapS = gl.CLAMP_TO_EDGE,
      wrapT = gl.CLAMP_TO_EDGE,
      wrapR = gl.CLAMP_TO_EDGE,
      generateMipmaps = target === gl.TEXTURE_2D,
      minFilter = generateMipmaps ? gl.NEAREST_MIPMAP_LINEAR : gl.LINEAR,
      magFilter = gl.LINEAR,
      premultiplyAlpha = false,
      unpackAlignment = 4,
      flipY = target === gl.TEXTURE_2D || target === /** @type {any} */ (gl).TEXTURE_3D,
      anisotropy = 0,
      level = 0,
      width,
      height = width,
      length = 1,
    } = options;
    /** The context of the Renderer this texture belongs to. @type {import('./Renderer.js').GLContext} */
    this.gl = gl;
    /** Unique id. */
    this.id = ID++;
    /** The source; assigning a new one schedules an upload. @type {TextureImage | undefined} */
    this.image = image;
    /** gl.TEXTURE_2D, gl.TEXTURE_CUBE_MAP, ... */
    this.target = target;
    /** Texel type, e.g. gl.UNSIGNED_BYTE. */
    this.type = type;
    /** Pixel format of the source, e.g. gl.RGBA. */
    this.format = format;
    /** Format stored on the GPU. */
    this.internalFormat = internalFormat;
    /** Minification filter. */
    this.minFilter = minFilter;
    /** Magnification filter. */
    this.magFilter = magFilter;
    /** Wrapping along s (u). */
    this.wrapS = wrapS;
    /** Wrapping along t (v). */
    this.wrapT = wrapT;
    /** Wrapping along r (3D textures, WebGL 2). */
    this.wrapR = wrapR;
    /** Whether mipmaps are generated after each upload. */
    this.generateMipmaps = generateMipmaps;
    /** UNPACK_PREMULTIPLY_ALPHA_WEBGL during upload. */
    this.premultiplyAlpha = premultiplyAlpha;
    /** UNPACK_ALIGNMENT during upload (1, 2, 4 or 8). */
    this.unpackAlignment = unpackAlignment;
    /** UNPACK_FLIP_Y_WEBGL during upload. */
    this.flipY = flipY;
    /** Anisotropic filtering samples (0 = off). */
    this.anisotropy = Math.min(anisotropy, gl.renderer.parameters.maxAnisotropy);
    /** Mip level the image is uploaded to. */
    this.level = level;
    /** Width in texels (taken from the image on upload). @type {number | undefined} */
    this.width = width;
    /** Height in texels. @type {number | undefined} */
    this.height = height;
    /** Depth of 3D / array textures. */
    this.length = length;
    /** Set to true to upload the image again at the next use. */
    this.needsUpdate = false;
    /** Called after each upload of an image. @type {(() => void) | null} */
    this.onUpdate = null;
    /** The GL texture. @type {WebGLTexture} */
    this.texture = gl.createTexture();
    /** The image last uploaded. @type {{image: TextureImage | null}} */
    this.store = { image: null };
    /** The renderer's state cache. */
    this.glState = gl.renderer.state;
    /**
     * Sampling parameters as last sent to this GL texture (initially the GL defaults).
     * @type {{minFilter: number, magFilter: number, wrapS: number, wrapT: number, wrapR: number, anisotropy: number}}
     */
    this.state = null;
    this.resetParameterState();
    this.#generation = gl.renderer.contextGeneration;
    gl.renderer.addResource?.(this);
  }

  // The renderer's contextGeneration when the GL texture was made: older ones belong to a lost context.
  #generation = 0;

  /** @private */
  resetParameterState() {
    const gl = this.gl;
    this.state = {
      minFilter: gl.NEAREST_MIPMAP_LINEAR,
      magFilter: gl.LINEAR,
      wrapS: gl.REPEAT,
      wrapT: gl.REPEAT,
      wrapR: gl.REPEAT,
      anisotropy: 0,
    };
  }

  /**
   * Binds the texture to the active texture unit (skipped if it is bound there already).
   */
  bind() {
    const units = this.glState.textureUnits;
    if (units[this.glState.activeTextureUnit] === this.id) return;
    this.gl.bindTexture(this.target, this.texture);
    units[this.glState.activeTextureUnit] = this.id;
  }

  /**
   * Binds the texture to `textureUnit` and uploads the image if it changed (or a placeholder
   * while there is none). Programs call this for every sampler; call it yourself only to
   * force an upload.
   * @param {number} [textureUnit=0]
   */
  update(textureUnit = 0) {
    const gl = this.gl;
    const r = gl.renderer;
    const needsUpdate = this.needsUpdate || this.image !== this.store.image;

    if (needsUpdate || this.glState.textureUnits[textureUnit] !== this.id) {
      r.activeTexture(textureUnit);
      this.bind();
    }
    if (!needsUpdate) return;

    const image = /** @type {any} */ (this.image);
    // An <img> still loading has no pixels: keep what is there and try again next time.
    if (
      image &&
      typeof HTMLImageElement !== 'undefined' &&
      image instanceof HTMLImageElement &&
      !(image.complete && image.naturalWidth)
    ) {
      if (!this.store.image && !this.uploadedPlaceholder) this.uploadPlaceholder();
      return;
    }
    this.needsUpdate = false;

    if (image) {
      const w = image.naturalWidth || image.videoWidth || image.width;
      const h = image.naturalHeight || image.videoHeight || image.height;
      if (w && !ArrayBuffer.isView(image)) {
        this.width = w;
        this.height = h;
      }
      if (ArrayBuffer.isView(image) && !(this.width && this.height)) {
        throw new Error(
          `gyrogl Texture: texture ${this.id} has a typed-array image but no width/height options`,
        );
      }
      // WebGL 1 samples a non-power-of-two texture only without mipmaps and with clamping.
      if (
        !r.isWebgl2 &&
        this.target === gl.TEXTURE_2D &&
        !(isPowerOf2(this.width) && isPowerOf2(this.height))
      ) {
        if (this.generateMipmaps || this.wrapS !== gl.CLAMP_TO_EDGE || this.wrapT !== gl.CLAMP_TO_EDGE) {
          this.generateMipmaps = false;
          this.wrapS = this.wrapT = gl.CLAMP_TO_EDGE;
          if (this.minFilter !== gl.NEAREST) this.minFilter = gl.LINEAR;
        }
      }
    }

    this.applyPixelStore();
    this.applyParameters();

    if (image) {
      this.uploadImage(image);
      if (this.generateMipmaps) gl.generateMipmap(this.target);
      if (this.onUpdate) this.onUpdate();
    } else if (this.target === gl.TEXTURE_CUBE_MAP) {
      for (let i = 0; i < 6; i++)
        gl.texImage2D(
          gl.TEXTURE_CUBE_MAP_POSITIVE_X + i,
          0,
          gl.RGBA,
          1,
          1,
          0,
          gl.RGBA,
          gl.UNSIGNED_BYTE,
          EMPTY_PIXEL,
        );
    } else if (this.width) {
      // Storage without contents, e.g. for a RenderTarget.
      this.uploadSized(null);
    } else {
      this.uploadPlaceholder();
    }
    this.store.image = this.image;
  }

  /** @private */
  uploadPlaceholder() {
    const gl = this.gl;
    this.applyPixelStore();
    this.applyParameters();
    gl.texImage2D(this.target, 0, gl.RGBA, 1, 1, 0, gl.RGBA, gl.UNSIGNED_BYTE, EMPTY_PIXEL);
    /** @private */
    this.uploadedPlaceholder = true;
  }

  /** @private */
  applyPixelStore() {
    const gl = this.gl;
    const s = this.glState;
    if (this.flipY !== s.flipY) {
      gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, this.flipY);
      s.flipY = this.flipY;
    }
    if (this.premultiplyAlpha !== s.premultiplyAlpha) {
      gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, this.premultiplyAlpha);
      s.premultiplyAlpha = this.premultiplyAlpha;
    }
    if (this.unpackAlignment !== s.unpackAlignment) {
      gl.pixelStorei(gl.UNPACK_ALIGNMENT, this.unpackAlignment);
      s.unpackAlignment = this.unpackAlignment;
    }
  }

  /** @private */
  applyParameters() {
    const gl = this.gl;
    const t = this.target;
    const s = this.state;
    for (let i = 0; i < SAMPLING.length; i++) {
      const field = SAMPLING[i][0];
      const name = SAMPLING[i][1];
      if (this[field] !== s[field]) {
        gl.texParameteri(t, gl[name], this[field]);
        s[field] = this[field];
      }
    }
    // TEXTURE_WRAP_R does not exist in WebGL 1.
    if (gl.renderer.isWebgl2 && this.wrapR !== s.wrapR) {
      gl.texParameteri(
        t,
        /** @type {WebGL2RenderingContext} */ (/** @type {unknown} */ (gl)).TEXTURE_WRAP_R,
        this.wrapR,
      );
      s.wrapR = this.wrapR;
    }
    if (this.anisotropy && this.anisotropy !== s.anisotropy) {
      const ext = gl.renderer.getExtension('EXT_texture_filter_anisotropic');
      gl.texParameterf(t, ext.TEXTURE_MAX_ANISOTROPY_EXT, this.anisotropy);
      s.anisotropy = this.anisotropy;
    }
  }

  /**
   * @private
   * @param {any} image
   */
  uploadImage(image) {
    const gl = this.gl;
    const g2 = /** @type {WebGL2RenderingContext} */ (/** @type {unknown} */ (gl));
    if (this.target === gl.TEXTURE_CUBE_MAP) {
      for (let i = 0; i < 6; i++) {
        gl.texImage2D(
          gl.TEXTURE_CUBE_MAP_POSITIVE_X + i,
          this.level,
          this.internalFormat,
          this.format,
          this.type,
          image[i],
        );
      }
    } else if (ArrayBuffer.isView(image)) {
      this.uploadSized(image);
    } else if (image.isCompressedTexture) {
      for (let level = 0; level < image.length; level++) {
        gl.compressedTexImage2D(
          this.target,
          level,
          this.internalFormat,
          image[level].width,
          image[level].height,
          0,
          image[level].data,
        );
      }
    } else if (this.target === gl.TEXTURE_2D) {
      g2.texImage2D(this.target, this.level, this.internalFormat, this.format, this.type, image);
    } else {
      this.uploadSized(image);
    }
  }

  /**
   * Uploads `data` (a typed array, an image source for 3D / array targets, or null to
   * allocate) with the texture's own width, height and, for 3D and array targets, length.
   * @private
   * @param {any} data
   */
  uploadSized(data) {
    const g2 = /** @type {WebGL2RenderingContext} */ (/** @type {unknown} */ (this.gl));
    if (this.target === g2.TEXTURE_2D) {
      g2.texImage2D(
        this.target,
        this.level,
        this.internalFormat,
        this.width,
        this.height,
        0,
        this.format,
        this.type,
        data,
      );
    } else {
      g2.texImage3D(
        this.target,
        this.level,
        this.internalFormat,
        this.width,
        this.height,
        this.length,
        0,
        this.format,
        this.type,
        data,
      );
    }
  }

  /**
   * Creates a new GL texture and schedules the kept `image` (image element, canvas, typed
   * array...) for upload at the next use. The renderer calls it after a context restore;
   * called by hand on a live context it deletes the current GL texture first, and after
   * {@link Texture#remove} it brings the texture back (and into the registry).
   */
  restore() {
    const gl = this.gl;
    this.releaseGLTexture();
    this.texture = gl.createTexture();
    this.#generation = gl.renderer.contextGeneration;
    this.resetParameterState();
    this.store.image = null;
    this.uploadedPlaceholder = false;
    this.needsUpdate = true;
    gl.renderer.addResource?.(this);
  }

  /**
   * Deletes the GL texture and takes the texture out of the renderer's registry. Using the
   * Texture afterwards needs {@link Texture#restore}. Calling it twice is harmless.
   */
  remove() {
    const gl = this.gl;
    this.releaseGLTexture();
    this.texture = null;
    this.store.image = null;
    gl.renderer.removeResource?.(this);
  }

  /**
   * Deletes the GL texture (unless it belongs to a lost context, or is already gone) and
   * forgets the texture units it is bound to.
   * @private
   */
  releaseGLTexture() {
    const gl = this.gl;
    if (this.#generation === gl.renderer.contextGeneration && this.texture) gl.deleteTexture(this.texture);
    const units = this.glState.textureUnits;
    for (let i = 0; i < units.length; i++) if (units[i] === this.id) units[i] = undefined;
  }
}
