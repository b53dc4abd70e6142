#!/usr/bin/env bash
# The sharp Theorem 1 on fig07: the worst of 10 000 sampled starts (estimate),
# replayed through `analyze` of the written start, stays under theorem1_sharp,
# which stays under theorem1_bound (21); the figures of docs/analysis.md.
#   sharp_bound.sh CLI SCENARIO OUTDIR
set -u
cli=$1 sc=$2 out=$3
mkdir -p "$out"
here=$(dirname "$0")
"$cli" estimate "$sc" --samples 10000 --seed 3 --write-start "$out/worst.json" >"$out/estimate.json" || {
  echo "FAIL: estimate"; exit 1; }
"$cli" analyze "$out/worst.json" >"$out/worst.json.analyze" || { echo "FAIL: analyze of the worst start"; exit 1; }
python3 - "$out/estimate.json" "$out/worst.json.analyze" <<'PY'
import json, sys
def load(p):  # the outputs may carry a provenance line starting with '#'
    return json.loads("".join(l for l in open(p) if not l.startswith("#")))
e, a = load(sys.argv[1]), load(sys.argv[2])
assert a["saturated"] is False, "the worst start saturates"
E = a["performance_index"]
assert E == e["e_estimate"], ("replay differs", E, e["e_estimate"])
sharp, paper = a["theorem1_sharp"], a["theorem1_bound"]
assert a["theorem1_guaranteed"] is True, a.get("theorem1_note")
assert E <= sharp <= paper, (E, sharp, paper)
assert abs(sharp - 0.47438) < 1e-5 and abs(paper - 1.26597) < 1e-5, (sharp, paper)
assert abs(a["quantization_error_inf"] - 0.0734633) < 1e-7, a["quantization_error_inf"]
print(f"E = {E:.6g} <= sharp {sharp:.6g} <= (21) {paper:.6g}")
PY
