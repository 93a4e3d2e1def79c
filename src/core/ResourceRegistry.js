// The live GL resources of one renderer, and the restore walk over them after a context loss.
// Used by Renderer.

/**
 * An object that owns GL objects and can make them again from CPU copies: {@link Geometry},
 * {@link Program}, {@link Texture}, {@link RenderTarget}. They add themselves to their
 * renderer's registry when created and leave it in `remove()`.
 * @typedef {object} Restorable
 * @property {() => void} restore re-creates the GL objects (after a context restore)
 */

/**
 * The set of live {@link Restorable} resources, held by weak references so that an object
 * dropped without `remove()` can still be garbage-collected (with its GL objects), as it
 * could without the registry.
 */
export class ResourceRegistry {
  /** @type {Set<WeakRef<Restorable>>} */
  #resources = new Set();
  /** @type {WeakMap<Restorable, WeakRef<Restorable>>} */
  #refs = new WeakMap();
  #finalizer = new FinalizationRegistry((/** @type {WeakRef<Restorable>} */ ref) =>
    this.#resources.delete(ref),
  );

  /**
   * Adds a resource; adding twice has no effect.
   * @param {Restorable} resource
   */
  add(resource) {
    if (this.#refs.has(resource)) return;
    const ref = new WeakRef(resource);
    this.#refs.set(resource, ref);
    this.#resources.add(ref);
    this.#finalizer.register(resource, ref, ref);
  }

  /**
   * Takes a resource out; does nothing for one that is not in.
   * @param {Restorable} resource
   */
  remove(resource) {
    const ref = this.#refs.get(resource);
    if (!ref) return;
    this.#refs.delete(resource);
    this.#resources.delete(ref);
    this.#finalizer.unregister(ref);
  }

  /**
   * How many resources are registered (and not garbage-collected).
   * @type {number}
   */
  get size() {
    return this.#resources.size;
  }

  /**
   * The resources, in the order they were added. Allocates a new array.
   * @returns {Restorable[]}
   */
  list() {
    const list = [];
    for (const ref of this.#resources) {
      const resource = ref.deref();
      if (resource) list.push(resource);
    }
    return list;
  }

  /**
   * Calls `restore()` on every resource, in the order they were added. One that fails is
   * reported with console.error; the others still restore.
   */
  restoreAll() {
    for (const resource of this.list()) {
      try {
        resource.restore();
      } catch (err) {
        console.error('gyrogl Renderer: a resource could not be restored after the context loss:', err);
      }
    }
  }
}
