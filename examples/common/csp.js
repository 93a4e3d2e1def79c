// The Content-Security-Policy the site is served with (the tests serve the built site and the
// dev pages with it; a host should send the same header). Strict everywhere: scripts, styles'
// files, fonts and connections only from the site itself, no inline script, no eval.
//   img-src data: blob:    KaTeX's and the pages' generated images
//   style-src 'unsafe-inline'  lil-gui, KaTeX and CodeMirror set inline styles
export const SITE_POLICY = "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'";

// The exercises page runs the student's code in a worker made from a blob: URL (harness.js):
// worker-src blob: allows exactly that, and only on that page. The worker inherits this
// policy, so the student's code can neither eval nor fetch anything but the site itself.
export const EXERCISES_POLICY = `${SITE_POLICY}; worker-src blob:`;

/**
 * The policy of the document at `pathname` (e.g. '/exercises/index.html').
 * @param {string} pathname
 */
export function policyFor(pathname) {
  return /(^|\/)exercises\/(index\.html)?$/.test(pathname) ? EXERCISES_POLICY : SITE_POLICY;
}
