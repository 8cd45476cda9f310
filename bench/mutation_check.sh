#!/usr/bin/env bash
# The mutation check of the certified cores (issue #35, finding 12; docs/bounds.md, "What the tests catch"): each
# mutant below flips one inequality, envelope direction (min/max), side of a dual's row bound or sign of a bound's
# term in bounds/src/leg_relaxation.hpp, bounds/src/{order_time_bound,flight_time_bound,tte_bound}.cpp and the
# ball reduction of model/src/kept_balls.cpp, one at a time, in a worktree of HEAD; the bound tests must fail for
# every one. Writes one line per mutant and a summary to results/mutation-check.txt.
# Usage: [MUTANTS_ONLY=REGEX] bench/mutation_check.sh [OUT]   (about 2 minutes a mutant on 2 cores)
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/results/mutation-check.txt}
tree=$(mktemp -d /tmp/survplan-mutants.XXXXXX)
trap 'git -C "$root" worktree remove --force "$tree" > /dev/null 2>&1; rm -rf "$tree"' EXIT
git -C "$root" worktree add --detach "$tree" HEAD > /dev/null
build=$tree/build
cmake -S "$tree" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSURVPLAN_BUILD_BENCHMARKS=OFF -DSURVPLAN_PYTHON=OFF > /dev/null
cmake --build "$build" -j "$(nproc)" --target survplan_tests > /dev/null || { echo "mutation check: the clean build fails"; exit 1; }
tests='OrderTimeBound.*:FlightTimeBound.*:BoundCertificates.*:TteBound.*:CetspBound.*:KeptBalls.*'
"$build/tests/survplan_tests" --gtest_filter="$tests" > /dev/null 2>&1 || { echo "mutation check: the clean tests fail"; exit 1; }
# FILE|FROM|TO|WHAT: FROM occurs once in FILE.
mutants=(
  "leg_relaxation.hpp|const double b = yi > 0.0L ? r.lo : r.hi;|const double b = yi > 0.0L ? r.hi : r.lo;|a dual's row bound taken on the wrong side"
  "leg_relaxation.hpp|d[j] > 0.0L ? d[j] * lp.lo[j] : d[j] * lp.hi[j]|d[j] > 0.0L ? d[j] * lp.hi[j] : d[j] * lp.lo[j]|the columns' minimum of the reduced costs taken as their maximum"
  "order_time_bound.cpp|bound = std::min(bound, tau + lagrangian_bound(at, y.data()));|bound = std::max(bound, tau + lagrangian_bound(at, y.data()));|a duration range's bound: the larger end instead of the smaller"
  "order_time_bound.cpp|bound = std::min(bound, tau + lagrangian_bound(at, model.duals()));|bound = std::max(bound, tau + lagrangian_bound(at, model.duals()));|a grid range's bound: the larger end"
  "order_time_bound.cpp|return std::min(best, open.top().bound);|return std::max(best, open.top().bound);|the certification: the larger of the open bound and the best value"
  "leg_relaxation.hpp|case Kind::accel: bound = limits_.a_horiz * h; break;|case Kind::accel: bound = 0.5 * limits_.a_horiz * h; break;|a step's velocity change bounded by a h / 2, tighter than the truth"
  "leg_relaxation.hpp|case Kind::step: bound = limits_.v_horiz * h; break;|case Kind::step: bound = 0.5 * limits_.v_horiz * h; break;|a step's length bounded by V h / 2"
  "leg_relaxation.hpp|case Kind::drift: bound = limits_.a_horiz * h * h / 4.0; break;|case Kind::drift: bound = limits_.a_horiz * h * h / 40.0; break;|a step's drift bounded by a h^2 / 40"
  "leg_relaxation.hpp|case Kind::speed: bound = limits_.v_horiz; break;|case Kind::speed: bound = 0.5 * limits_.v_horiz; break;|the speed bounded by V / 2"
  "leg_relaxation.hpp|const double h = std::max(0.0, std::hypot(a.x() - b.x(), a.y() - b.y()) - gap);|const double h = std::max(0.0, std::hypot(a.x() - b.x(), a.y() - b.y()) + gap);|a leg's shortest duration: the balls' radii added, not taken off"
  "order_time_bound.cpp|if (length > bound * (1.0 + tolerance) + 1e-9) {|if (length < bound * (1.0 + tolerance) + 1e-9) {|a tangent cut added where the point is inside its norm, not outside"
  "leg_relaxation.hpp|if (c.kappa != 0.0) bound *= 1.0 + c.kappa * c.kappa;|if (c.kappa != 0.0) bound *= 1.0;|a drift cut's tangent of the velocity change without its square term"
  "leg_relaxation.hpp|if (c.kappa != 0.0 && column == v(f.i, d)) s -= 0.5 * c.kappa * t;|if (c.kappa != 0.0 && column == v(f.i, d)) s += 0.5 * c.kappa * t;|a drift cut's velocity change taken as the sum of the two velocities"
  "leg_relaxation.hpp|(1.0 + kappa * kappa) * av * t * t / 4.0|av * t * t / 4.0|the vertical drift's tangents without their square term"
  "flight_time_bound.cpp|const double least = std::min({closed, open.empty() ? kInf : open.top().bound, upper});|const double least = std::max({closed, open.empty() ? kInf : open.top().bound, upper});|the bound over all orders: the largest of its parts"
  "flight_time_bound.cpp|if (n.bound >= prune) closed = std::min(closed, n.bound);|if (n.bound >= prune) closed = std::max(closed, n.bound);|a pruned order's bound: kept as the largest"
  "flight_time_bound.cpp|closed = std::min(closed, node.bound);|closed = std::max(closed, node.bound);|a complete order's bound: kept as the largest"
  "tte_bound.cpp|return d >= v * v / a ? d / v + v / a : 2.0 * std::sqrt(d / a);|return d >= v * v / a ? d / v + 2.0 * v / a : 2.0 * std::sqrt(d / a);|rest to rest: twice the time to reach the speed limit"
  "tte_bound.cpp|b.tte_s = std::max(b.horizontal_s, b.vertical_s);|b.tte_s = b.horizontal_s + b.vertical_s;|the TTE bound: the horizontal and vertical times added, not the larger"
  "model/src/kept_balls.cpp|const double r = bj.radius;|const double r = 0.5 * bj.radius;|the balls inside a ball looked for within half its radius"
  "model/src/kept_balls.cpp|return equal ? i < j :|return equal ? i > j :|of two equal balls, the higher row kept"
)
mkdir -p "$(dirname "$out")"
{
  echo "# Mutation check of the certified cores, $(date -u +%Y-%m-%d), $(git -C "$tree" rev-parse --short HEAD); tests: $tests"
  echo "# caught | file | what the mutant does | first failing test or how it ended"
} > "$out"
caught=0 total=0
for m in "${mutants[@]}"; do
  IFS='|' read -r file from to what <<< "$m"
  # MUTANTS_ONLY=REGEX runs the mutants whose description matches it (the others are left out of the file).
  if [ -n "${MUTANTS_ONLY:-}" ] && ! [[ $what =~ $MUTANTS_ONLY ]]; then continue; fi
  case $file in */*) src=$tree/$file ;; *) src=$tree/bounds/src/$file ;; esac
  cp "$src" "$src.orig"
  count=$(grep -cF -- "$from" "$src")
  if [ "$count" -ne 1 ]; then echo "MISSING | $file | $what | the line is not in the file once ($count)" >> "$out"; rm "$src.orig"; continue; fi
  FROM=$from TO=$to /usr/bin/python3 -c "
import os, sys
p = sys.argv[1]; s = open(p).read(); open(p, 'w').write(s.replace(os.environ['FROM'], os.environ['TO'], 1))" "$src"
  total=$((total + 1))
  if ! cmake --build "$build" -j "$(nproc)" --target survplan_tests > "$tree/build.log" 2>&1; then
    result="yes | $file | $what | does not compile"
    caught=$((caught + 1))
  else
    log=$tree/test.log
    timeout 600 "$build/tests/survplan_tests" --gtest_filter="$tests" > "$log" 2>&1
    code=$?
    first=$(grep -m1 -E '^\[  FAILED  \] [A-Za-z]' "$log" | sed 's/^\[  FAILED  \] //; s/ (.*//')
    if [ $code -ne 0 ]; then
      caught=$((caught + 1))
      result="yes | $file | $what | ${first:-exit $code}"
    else
      result="NO | $file | $what | every test passed"
    fi
  fi
  echo "$result" >> "$out"
  echo "$result"
  mv "$src.orig" "$src"
  touch "$src"  # newer than the mutant's object, so that the next build compiles the original again
done
echo "# $caught of $total mutants caught" >> "$out"
echo "mutation check: $caught of $total mutants caught ($out)"
[ "$caught" -eq "$total" ]
