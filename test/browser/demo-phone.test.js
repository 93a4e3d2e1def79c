// The phone page as a demo page: the checks every page of the gallery passes
// (setup/every-page.js), without a sensor (the sliders drive it). What the page teaches, the
// sensor's events against the W3C formula, is phone.test.js, which also runs in Firefox;
// these checks run once, in Chromium.
import { useDemo } from './setup/demo.js';
import { everyDemoPage } from './setup/every-page.js';

const h = useDemo('phone', { width: 1100 });

everyDemoPage('phone', () => h);
