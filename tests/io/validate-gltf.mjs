// SPDX-License-Identifier: GPL-3.0-or-later
// Runs the Khronos glTF-Validator on each file named on the command line and prints one JSON
// object {"FILE": report, ...} (the validator's own report format) on stdout.
// The validator is found in $BROOME_NODE_MODULES (tests/node/node_modules by default).
import { createRequire } from 'node:module';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const modules = process.env.BROOME_NODE_MODULES || path.join(here, '..', 'node', 'node_modules');
const require = createRequire(path.join(modules, 'broome-validate.cjs'));
const validator = require('gltf-validator');

const reports = {};
for (const file of process.argv.slice(2)) {
  const data = await readFile(file);
  reports[file] = await validator.validateBytes(new Uint8Array(data), {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: async (uri) =>
      new Uint8Array(await readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)))),
  });
}
process.stdout.write(JSON.stringify(reports, null, 1) + '\n');
