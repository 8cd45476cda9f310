#!/usr/bin/env bash
# Every flag of every subcommand (from its --help) appears in README.md's row of that subcommand.
# Usage: scripts/check_readme_flags.sh SURVPLAN [README.md]
set -euo pipefail
survplan=$1
readme=${2:-$(cd "$(dirname "$0")/.." && pwd)/README.md}
status=0
subcommands=$("$survplan" --help | sed -n '/^Subcommands:/,$p' | awk 'NR > 1 && NF {print $1}')
[ -n "$subcommands" ] || { echo "readme_flags: no subcommands in $survplan --help" >&2; exit 1; }
for c in $subcommands; do
  row=$(grep -E "^\| \`survplan $c( |\`)" "$readme" || true)
  if [ -z "$row" ]; then echo "readme_flags: README.md has no row for 'survplan $c'" >&2; status=1; continue; fi
  for flag in $("$survplan" "$c" --help | grep -oE '^ +(-[a-z], )?--?[a-z][a-z-]*' | sed 's/.*, //' | tr -d ' '); do
    [ "$flag" = "-h" ] || [ "$flag" = "--help" ] && continue
    grep -qF -- "$flag" <<< "$row" || { echo "readme_flags: survplan $c $flag is not in README.md's table" >&2; status=1; }
  done
done
[ $status -eq 0 ] && echo "readme_flags: every flag of $(echo $subcommands | wc -w) subcommands is in README.md"
exit $status
