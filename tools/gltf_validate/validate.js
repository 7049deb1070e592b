#!/usr/bin/env node
// Runs the Khronos glTF validator (npm gltf-validator) on each file and prints one JSON line per
// file: {"file", "ok", "errors", "warnings", "infos", "hints", "validator", "issues": [...]}.
// Exit status: 0 when every file has 0 errors and 0 warnings, 1 when some file has either,
// 2 when the validator is not installed or a file cannot be read (run scripts/setup.sh).
'use strict';
const fs = require('fs');
const path = require('path');

let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  console.error('gltf-validate: the npm package gltf-validator is not installed under ' +
                path.join(__dirname, 'node_modules') + ' (run scripts/setup.sh)');
  process.exit(2);
}

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node validate.js FILE.glb...');
  process.exit(2);
}

async function main() {
  let status = 0;
  for (const file of files) {
    let bytes;
    try {
      bytes = new Uint8Array(fs.readFileSync(file));
    } catch (e) {
      console.error('gltf-validate: ' + file + ': ' + e.message);
      process.exit(2);
    }
    // maxIssues 0 means no limit: every issue is reported, infos and hints included.
    const report = await validator.validateBytes(bytes, { uri: path.basename(file), maxIssues: 0 });
    const n = report.issues.numErrors, w = report.issues.numWarnings;
    const out = {
      file,
      ok: n === 0 && w === 0,
      errors: n,
      warnings: w,
      infos: report.issues.numInfos,
      hints: report.issues.numHints,
      validator: report.validatorVersion,
      issues: report.issues.messages.map((m) => ({
        code: m.code, severity: m.severity, message: m.message, pointer: m.pointer || ''
      }))
    };
    if (!out.ok) status = 1;
    console.log(JSON.stringify(out));
  }
  process.exit(status);
}

main().catch((e) => {
  console.error('gltf-validate: ' + e);
  process.exit(2);
});
