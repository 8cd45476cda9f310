#!/usr/bin/env bash
# The whole test suite: install what is missing, build with warnings as errors, run every test, the quality
# regression check (scripts/regression.sh) and the slowdown check (scripts/slowdown.sh); then the tests again under
# AddressSanitizer and UndefinedBehaviorSanitizer; then each libFuzzer target for 15 s on its committed corpus
# (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh
jobs=$(nproc 2>/dev/null || echo 2)
scripts/build.sh release
ctest --test-dir build/release --output-on-failure -j "$jobs"
scripts/regression.sh build/release/app/survplan
scripts/slowdown.sh build/release
scripts/build.sh sanitize
# Under the sanitizers, all but a dozen tests: those that spend up to a minute each there on arithmetic whose code paths
# lighter tests also take (the order bound's warm start), or whose exactness depends on how much a deadline lets
# them compute (the order bound's and the flight-time bound's checks against flown tours, the team's monotonicity
# sweep, order-search's comparisons with SOM-Bezier, cetsp's forty bridges on bubbles5), the time limit at 2·10^4 locations and the profile of 2·10^5
# lines (sizes, not new code paths), and the Slurm cluster test, which checks the cluster path, not memory. The
# release run above has them all.
heavy='^(slurm|OrderTimeBound\.(OutAndBack.*|NoVerifiedTourInItsOrderIsFaster|AWarmStartStaysABoundAndMapsItsLegs)|FlightTimeBound\.(OneLocation|ChargesTurns|NeverAboveAVerifiedTourOfAnyOrder|AKnownTimeAboveTheOptimum|IssueThirtySevens).*|TeamSolver\.TheMissionTimeNeverGrowsWithTheTeam|OrderSearch\.(IsVerifiedAndFasterThanSomBezier|ScreeningByThePointMassEstimateFindsAFasterFlight)|CetspSearch\.DoubleBridgesReachWhatRuinsAndRecreatesDoNot|BoundCertificates\..*|FastSolvers/TimeLimitAtScale\..*|VelocityProfile\.ALongTourOfLinesSharesTheSamplesAndStaysPessimistic)$'
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/sanitize --output-on-failure -j "$jobs" -E "$heavy"
FUZZ_BUILD=build/sanitize scripts/fuzz.sh 10
