# Sourced by the batch CLI tests (tests/cli/sweep_test.sh, tests/results/reliability_test.sh) with
# their arguments NTRAILER_BIN SOURCE_DIR FIXTURE_DIR: the paths, a temporary folder removed at
# exit, and ok/bad counters; `finish` prints the counts and sets the exit status.
set -u
bin=$(realpath "$1"); src=$(realpath "$2"); fixtures=$(realpath "$3")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
ok() { echo "ok   $1"; passes=$((passes+1)); }
bad() { echo "FAIL $1"; fails=$((fails+1)); }
finish() { echo "$passes passed, $fails failed"; [ "$fails" -eq 0 ]; }
