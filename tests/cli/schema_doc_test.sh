#!/usr/bin/env bash
# docs/configuration.md's key reference is `ntrailer schema --markdown`, between its schema markers.
# Args: NTRAILER_BIN SOURCE_DIR. To refresh the doc: tests/cli/schema_doc_test.sh BIN SRC --write
set -u
bin=$1; doc=$2/docs/configuration.md
generated=$("$bin" schema --markdown) || { echo "FAIL ntrailer schema --markdown"; exit 1; }
if [ "${3:-}" = --write ]; then
  /usr/bin/python3 - "$doc" "$generated" <<'PY'
import sys, re
doc, gen = sys.argv[1], sys.argv[2]
s = open(doc).read()
s = re.sub(r"(<!-- schema:begin -->\n).*?(<!-- schema:end -->)", lambda m: m.group(1) + gen + "\n" + m.group(2), s, flags=re.S)
open(doc, "w").write(s)
PY
  exit 0
fi
in_doc=$(sed -n '/^<!-- schema:begin -->$/,/^<!-- schema:end -->$/p' "$doc" | sed '1d;$d')
if [ -z "$in_doc" ]; then echo "FAIL $doc has no <!-- schema:begin -->/<!-- schema:end --> block"; exit 1; fi
if [ "$in_doc" != "$generated" ]; then
  echo "FAIL $doc's key reference differs from the schema (refresh: $0 BIN SRC --write):"
  diff <(echo "$in_doc") <(echo "$generated")
  exit 1
fi
echo "ok   docs/configuration.md key reference = ntrailer schema --markdown"
