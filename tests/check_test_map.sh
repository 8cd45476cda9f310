#!/usr/bin/env bash
# tests/README.md's map against the tree: every source file is listed, and every test it names exists.
# Usage: tests/check_test_map.sh [source root]
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
map="$root/tests/README.md"
status=0
cd "$root"
for f in */src/*.cpp model/profile/*.cpp model/profile/*.hpp app/*.cpp python/*.cpp; do
  if ! grep -q "^| \`$f\` |" "$map"; then echo "test_map: $f is not in tests/README.md" >&2; status=1; fi
done
while IFS= read -r row; do
  for t in $(echo "$row" | cut -d'|' -f3 | grep -o '`[^`]*`' | tr -d '`'); do
    [ -e "tests/$t" ] || { echo "test_map: tests/$t (named for $(echo "$row" | cut -d'|' -f2 | tr -d ' `')) does not exist" >&2; status=1; }
  done
done < <(grep '^| `' "$map")
[ $status -eq 0 ] && echo "test_map: every source file has its tests, and every named test exists"
exit $status
