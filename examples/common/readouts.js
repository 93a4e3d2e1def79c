// Readouts that several demos show the same way (see panel.js for how a readout is drawn).

/**
 * A quaternion readout: one wide line "x … y … z … w …" with 4 decimals.
 * @param {{ id: string, label: any, value: ArrayLike<number>, notes?: { anchor: string, text: any } }} o
 *   label a Text; notes an optional link to a section of the Notes page
 * @returns {object} a readout for a page's readouts()
 */
export function quaternionReadout({ id, label, value, notes }) {
  return { id, kind: 'vector', wide: true, names: ['x', 'y', 'z', 'w'], digits: 4, notes, label, value };
}
