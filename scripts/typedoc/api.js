// The API reference built through TypeDoc's Node API, with typedoc.json (as `npm run api`
// does) or another config that extends it, for the tests: they need the project and the
// warnings, and an output folder of their own.
import { Application, Logger, LogLevel, TSConfigReader, TypeDocReader } from 'typedoc';
import { resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');

/**
 * Converts and validates the sources; with `out`, also writes the HTML there.
 * @param {{out?: string, config?: string}} [options] `config`: the TypeDoc config file
 *   (default typedoc.json of the repository)
 * @returns {Promise<{project: import('typedoc').ProjectReflection | undefined, warnings: string[]}>}
 */
export async function buildApi({ out, config = resolve(root, 'typedoc.json') } = {}) {
  const app = await Application.bootstrapWithPlugins({ options: config }, [
    new TypeDocReader(),
    new TSConfigReader(),
  ]);
  const warnings = [];
  app.logger = new (class extends Logger {
    log(message, level) {
      super.log(message, level);
      if (level >= LogLevel.Warn) warnings.push(String(message));
    }
  })();
  const project = await app.convert();
  if (project) {
    app.validate(project);
    if (out) await app.generateDocs(project, out);
  }
  return { project, warnings };
}
