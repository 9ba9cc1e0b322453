// Runs the Khronos glTF-Validator (npm package gltf-validator) over each file named on the command line and
// prints one JSON line per file: {"file", "errors", "codes" (the distinct ERROR codes), "exception" (when the
// validator could not run on it)}. Used by validator_oracle.py; reads nothing from the network.
//
//   node validate_gltf.js VALIDATOR_PACKAGE_DIR FILE...
'use strict';
const fs = require('fs');
const path = require('path');

const validator = require(path.resolve(process.argv[2]));
const kMaxExternalBytes = 64 * 1024 * 1024;  // an external URI such as /dev/zero must not be read without end

function readExternal(scene, uri) {
  return new Promise((resolve, reject) => {
    let file;
    try {
      file = path.resolve(path.dirname(scene), decodeURIComponent(uri));
    } catch (e) {
      reject(String(e));
      return;
    }
    fs.stat(file, (err, st) => {
      if (err) return reject(err.toString());
      if (!st.isFile()) return reject(`${file}: not a regular file`);
      if (st.size > kMaxExternalBytes) return reject(`${file}: larger than ${kMaxExternalBytes} bytes`);
      fs.readFile(file, (e, data) => (e ? reject(e.toString()) : resolve(new Uint8Array(data))));
    });
  });
}

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  try {
    const report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      maxIssues: 0,  // all of them
      externalResourceFunction: (uri) => readExternal(file, uri),
    });
    const codes = [...new Set(report.issues.messages.filter((m) => m.severity === 0).map((m) => m.code))].sort();
    return {file, errors: report.issues.numErrors, codes};
  } catch (e) {
    return {file, errors: 1, codes: ['VALIDATOR_EXCEPTION'], exception: String(e).split('\n')[0].slice(0, 200)};
  }
}

(async () => {
  for (const file of process.argv.slice(3)) {
    process.stdout.write(JSON.stringify(await validate(file)) + '\n');
  }
})();
