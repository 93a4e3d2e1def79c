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

/** The words after a readout's label that link it to the Notes page. */
const NOTES_TEXT = { en: '(notes)', zh: '（讲义）' };

/**
 * A link from a readout's label to a section of the Notes page (the readout's `notes`).
 * @param {string} anchor the section's anchor on the Notes page
 * @returns {{ anchor: string, text: { en: string, zh: string } }}
 */
export function notesLink(anchor) {
  return { anchor, text: NOTES_TEXT };
}
