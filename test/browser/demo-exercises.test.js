// The exercises page as a demo page: the checks every page of the gallery passes
// (setup/every-page.js). What the page teaches, its editor, worker and verdicts, is
// exercises.test.js, which also runs in Firefox; these checks run once, in Chromium.
import { useDemo } from './setup/demo.js';
import { everyDemoPage } from './setup/every-page.js';

const h = useDemo('exercises', { width: 1100 });

everyDemoPage('exercises', () => h);
