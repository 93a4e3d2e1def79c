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

/**
 * A warning: one wide line of text in the warning colour (a value the page could not use, a
 * pose where a method breaks down).
 * @param {{ id: string, label: any, value: any }} o label and value Texts
 * @returns {object} a readout for a page's readouts()
 */
export function warningReadout({ id, label, value }) {
  return { id, kind: 'text', wide: true, className: 'value warn', label, value };
}
