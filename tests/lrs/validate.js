// Checks xAPI statements with Learning Locker's xapi-validation: reads a JSON array (or one
// statement) from the file given, prints each statement's problems, exits 1 if there are any.
const fs = require('fs');
const validate = require('xapi-validation').default;
const data = JSON.parse(fs.readFileSync(process.argv[2], 'utf8'));
const statements = Array.isArray(data) ? data : [data];
let problems = 0;
statements.forEach((s, i) => {
  const warnings = validate(s);
  for (const w of warnings) {
    problems++;
    console.log(`statement ${i} (${s.id}): ${typeof w === 'string' ? w : JSON.stringify(w)}`);
  }
});
console.log(`${statements.length} statements, ${problems} problems`);
process.exit(problems ? 1 : 0);
