// vitest setupFiles of the browser projects: after each test file, close its connection to
// the shared browser (Firefox allows one WebDriver BiDi session at a time).
import { afterAll } from 'vitest';
import { disconnect } from './page.js';

afterAll(() => disconnect());
