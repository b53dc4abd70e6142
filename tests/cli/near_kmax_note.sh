#!/usr/bin/env bash
# Near kappa_max the series converges more slowly than the term budget: a null
# theorem1_bound must say so truly ("not certified within N terms"), never
# "did not converge" (docs/analysis.md).
#   near_kmax_note.sh CLI CASE
set -u
cli=$1 sc=$2
"$cli" analyze "$sc" | python3 -c '
import json, sys
a = json.loads("".join(l for l in sys.stdin if not l.startswith("#")))
assert a["theorem1_bound"] is None, a["theorem1_bound"]
r = a["theorem1_reason"]
assert r.startswith("not certified within 2000000 terms") and "did not converge" not in r, r
assert a["theorem1_sharp"] is None and a["theorem1_sharp_note"] == r, a["theorem1_sharp_note"]
print("note:", r)
' || { echo "FAIL: near kappa_max note"; exit 1; }
