#!/usr/bin/env bash
# docs/results.md holds the results schema's field reference between two markers; it must equal
# what the schema prints (regenerate: see the comment above the markers in docs/results.md).
# Args: NTRAILER_RESULTS_SCHEMA DOC
set -u
doc_part=$(sed -n '/<!-- results-schema:begin -->/,/<!-- results-schema:end -->/p' "$2" | sed '1d;$d')
if [ "$doc_part" = "$("$1")" ]; then echo "ok   docs/results.md field reference equals the schema"; exit 0; fi
echo "FAIL docs/results.md's field reference differs from the schema:"
diff <(echo "$doc_part") <("$1")
exit 1
