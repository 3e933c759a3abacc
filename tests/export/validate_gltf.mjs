// The Khronos glTF-Validator (npm gltf-validator) on one file: prints its report's counts and
// every issue as JSON on stdout; exits 0 when the file has no error and no warning, 1 otherwise.
//   node validate_gltf.mjs NODE_MODULES FILE
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import path from 'node:path';

const [modules, file] = process.argv.slice(2);
const require = createRequire(path.join(modules, 'noop.js'));
const validator = require('gltf-validator');
const bytes = new Uint8Array(await readFile(file));
const report = await validator.validateBytes(bytes, {
  uri: path.basename(file),
  maxIssues: 0,  // all of them
  externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}: an export embeds everything`)),
});
const issues = report.issues;
console.log(JSON.stringify({
  errors: issues.numErrors, warnings: issues.numWarnings, infos: issues.numInfos, hints: issues.numHints,
  messages: issues.messages.filter((m) => m.severity <= 1).slice(0, 50),
  info: report.info,
}, null, 1));
process.exit(issues.numErrors === 0 && issues.numWarnings === 0 ? 0 : 1);
