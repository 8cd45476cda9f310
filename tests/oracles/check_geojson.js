// Checks GeoJSON files with two validators survplan did not write: Mapbox's geojsonhint (its library, hint) and
// Placemark's check-geojson (RFC 7946 rules). Prints one line per problem; exits 1 if any file has one.
// Usage: node check_geojson.js FILE...
const fs = require('fs');
const geojsonhint = require('@mapbox/geojsonhint');
let failed = 0;
(async () => {
  const { check } = await import('@placemarkio/check-geojson');
  for (const file of process.argv.slice(2)) {
    const text = fs.readFileSync(file, 'utf8');
    let bad = 0;
    const hints = geojsonhint.hint(text, { precisionWarning: false });
    for (const h of hints) {
      console.log(`${file}: geojsonhint: ${h.message} (line ${h.line})`);
      bad = 1;
    }
    try {
      check(text);
    } catch (e) {
      const issues = e.issues ? e.issues.map((i) => i.message).join('; ') : e.message;
      console.log(`${file}: check-geojson: ${issues}`);
      bad = 1;
    }
    failed |= bad;
    if (!bad) console.log(`${file}: geojsonhint and check-geojson accept it`);
  }
  process.exit(failed);
})();
