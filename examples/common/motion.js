// prefers-reduced-motion: a reader who asks the system for less motion gets a page on which
// nothing moves by itself. Parameters marked `motion: true` in the schema (a boolean such
// as `playing`) start false, even when a shared link says true, and stay "held" until the
// reader turns one on; a play button can then say why it is paused.

const QUERY = '(prefers-reduced-motion: reduce)';

/** The reason shown on a play button while the motion is held. */
export const HELD_REASON = { en: 'paused: your system asks for reduced motion', zh: '已暂停：系统要求减少动态效果' };

/**
 * Turns off the motion parameters of `state` (mutated) when the reader prefers reduced motion.
 * @param {Record<string, any>} schema
 * @param {Record<string, any>} state
 * @returns {{ reduced: boolean, held: boolean, saw: (partial: Record<string, any>) => void }}
 *   `held` is true while the motion was stopped for the reader and not started again;
 *   `saw(partial)` lets the frame report every change (one that starts motion ends the hold)
 */
export function holdMotion(schema, state) {
  const keys = Object.keys(schema).filter((k) => schema[k].motion);
  const reduced = typeof matchMedia === 'function' && matchMedia(QUERY).matches;
  const motion = {
    reduced,
    held: false,
    saw(partial) {
      if (motion.held && keys.some((k) => partial[k] === true)) motion.held = false;
    },
  };
  if (reduced) {
    for (const k of keys) {
      if (state[k] === true) state[k] = false;
    }
    motion.held = keys.length > 0;
  }
  return motion;
}

/**
 * The text of a play/pause button: "❚❚ pause" while playing, "▶ play" when paused, and the
 * reason while the motion is held for the reader.
 * @param {boolean} playing
 * @param {boolean} held see holdMotion
 * @returns {{ en: string, zh: string }}
 */
export function playLabel(playing, held) {
  if (playing) return { en: '❚❚ pause', zh: '❚❚ 暂停' };
  if (held) return { en: `▶ play (${HELD_REASON.en})`, zh: `▶ 播放（${HELD_REASON.zh}）` };
  return { en: '▶ play', zh: '▶ 播放' };
}

/**
 * A number parameter that a page plays back and forth between two values while its
 * `playing` parameter is true (the interpolation page's t, the double-cover page's α).
 * @param {{ key: string, from: number, to: number, seconds: number }} o  `seconds` for one
 *   sweep from `from` to `to`
 * @returns {{ step: (dt: number, state: any) => boolean, playAction: { id: string, label: (state: any, ctx: any) => { en: string, zh: string }, run: (ctx: any) => void } }}
 *   `step` for the page's tick (true when it moved the value); `playAction` the play/pause
 *   button, which starts back the other way at either end
 */
export function pingPong({ key, from, to, seconds }) {
  let direction = 1;
  return {
    step(dt, state) {
      if (!state.playing) return false;
      let v = state[key] + (direction * (to - from) * dt) / seconds;
      if (v >= to) (v = to), (direction = -1);
      if (v <= from) (v = from), (direction = 1);
      state[key] = v;
      return true;
    },
    playAction: {
      id: 'play',
      label: (state, ctx) => playLabel(state.playing, ctx.motion.held),
      run(ctx) {
        const playing = !ctx.state.playing;
        if (playing && ctx.state[key] >= to) direction = -1;
        if (playing && ctx.state[key] <= from) direction = 1;
        ctx.set({ playing });
      },
    },
  };
}
