# Shared by the CLI test scripts (tests/cli/*_test.sh), sourced after the script's own comment:
#   source "$(dirname "$0")/../lib/cli_test.sh" "$@"
# takes the two arguments every script gets (the ntrailer binary, the source tree), makes a scratch
# folder $tmp removed at exit, works in the source tree, and counts failures: `fail MESSAGE` records
# one, `finish NAME` prints the tally and exits with the number of failures.
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$src" || exit 1
fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
finish() {
  if [ "$fails" -eq 0 ]; then echo "$1: all passed"; else echo "$1: $fails failed"; fi
  exit "$fails"
}
