// Validate glTF 2.0 files with the Khronos glTF validator (npm `gltf-validator`).
//
//   node web/validate-gltf.mjs FILE.glb FILE.gltf ...
//
// Prints one JSON object per file, one per line: {file, numErrors, numWarnings,
// numInfos, numHints, messages}, where messages lists every issue the validator
// reports (code, severity 0 error … 3 hint, pointer, message). Exits with 1 if any
// file has an error or a warning, or cannot be read or parsed; 2 on bad usage.
// Infos and hints are printed but do not fail.

import { readFile } from "node:fs/promises";
import { basename } from "node:path";
import * as validator from "gltf-validator";

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error("usage: node web/validate-gltf.mjs FILE.glb|FILE.gltf ...");
  process.exit(2);
}

let failed = false;
for (const file of files) {
  let summary;
  try {
    const bytes = new Uint8Array(await readFile(file));
    const report = await validator.validateBytes(bytes, {
      uri: basename(file),
      maxIssues: 0,
      writeTimestamp: false,
      // Nothing outside the file is loaded: our files are self-contained.
      externalResourceFunction: (uri) =>
        Promise.reject(`external resource ${uri}: the file should be self-contained`),
    });
    const issues = report.issues;
    summary = {
      file,
      numErrors: issues.numErrors,
      numWarnings: issues.numWarnings,
      numInfos: issues.numInfos,
      numHints: issues.numHints,
      messages: issues.messages.map(({ code, severity, pointer, message }) => ({
        code,
        severity,
        pointer,
        message,
      })),
    };
    if (issues.numErrors > 0 || issues.numWarnings > 0) failed = true;
  } catch (error) {
    summary = { file, numErrors: 1, numWarnings: 0, numInfos: 0, numHints: 0,
      messages: [{ code: "UNREADABLE", severity: 0, message: String(error) }] };
    failed = true;
  }
  console.log(JSON.stringify(summary));
}
process.exit(failed ? 1 : 0);
