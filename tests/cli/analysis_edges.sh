#!/bin/bash
# formation-cli analyze at the edges of the theory (docs/analysis.md, "When the
# theory does not apply"): closed groups, a follower without in-neighbours,
# (C2) failing, sat acting, a growing d_1, Theorem 1 near kappa_max.
# usage: analysis_edges.sh CLI GOOD_JSON OUT_DIR
set -u
cli=$1 good=$2 out=$3
mkdir -p "$out"
fail=0

# make NAME PYTHON-EXPRESSION-ON-s: writes $out/NAME.json from good.json.
make() {
    python3 - "$good" "$out/$1.json" "$2" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
def robots(n):
    s["robots"] = [{"x": -0.5 * i, "y": 0.1 * (i % 3), "theta": 0.0} for i in range(n)]
    s["formation"] = [[-0.5 * i, 0.0] for i in range(n)]
exec(sys.argv[3])
json.dump(s, open(sys.argv[2], "w"))
EOF
}

# check NAME PYTHON-CONDITION-ON-j MESSAGE
check() {
    if ! "$cli" analyze "$out/$1.json" > "$out/$1.out" 2> "$out/$1.err"; then
        echo "FAIL $1: exit status $? ($(cat "$out/$1.err"))"; fail=1; return
    fi
    if ! python3 -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if ($2) else 1)" "$out/$1.out"; then
        echo "FAIL $1: $3"; cat "$out/$1.out"; fail=1
    else
        echo "ok   $1: $3"
    fi
}

make closed 'robots(5); s["edges"] = [[1,2],[4,3],[5,3],[3,4],[5,4],[3,5],[4,5]]'
check closed 'j["c2"] is False and j["kappa_max"] == 0.0 and max(e[0] for e in j["eigenvalues"]) == 1.0 and min(j["epsilon"]) == 0.0 and j["closed_groups"] == [[3,4,5]] and j["lemma1_bound"] is None and "closed group" in j["lemma1_note"] and j["theorem1_guaranteed"] is False' \
    'followers 3, 4, 5 watching each other: lambda = 1 exactly, kappa_max = 0, no Lemma 1 bound'

make orphan 'robots(5); s["edges"] = [[1,2],[1,3],[2,4],[3,4]]'
check orphan 'j["lemma1_bound"] is None and "follower 5 has no in-neighbours" in j["lemma1_note"] and j["theorem1_guaranteed"] is False' \
    'a follower without in-neighbours: lemma1_bound null with the reason'

make c2fails 'robots(4); s["edges"] = [[1,2],[2,3],[3,4],[4,2]]; s["controller"]["kappa"] = 0.25'
check c2fails 'j["c2"] is False and j["lemma1_bound"] is None and "(C2) fails" in j["lemma1_note"] and j["theorem1_guaranteed"] is False and "(C2) fails" in j["theorem1_note"]' \
    '(C2) fails: Lemma 1 null, Theorem 1 not guaranteed'

make sat 's["controller"]["vbar"] = 0.01'
check sat 'j["saturated"] is True and j["lemma1_bound"] is None and "sat acted" in j["lemma1_note"] and j["theorem1_bound"] is not None and j["theorem1_guaranteed"] is False and "sat acted" in j["theorem1_note"]' \
    'sat acts: Theorem 1 shown but not guaranteed'

make growing 's["leader_velocity"]["x"] = "0.01*t"'
check growing '"still grows" in j["d1_warning"] and j["lemma1_bound"] is None and "still grows" in j["lemma1_note"] and j["d1_bar_horizon"] == 20000' \
    'd_1 = 0.01 t: warning, no Lemma 1 bound, d1_bar over max(10 N, 20000) samples'

if grep -q "^warning: Lemma 1 does not apply: ||d_1(t)|| still grows" "$out/growing.err"; then
    echo "ok   growing: a warning line on standard error"
else
    echo "FAIL growing: no warning line on standard error"; cat "$out/growing.err"; fail=1
fi

make cycle 'robots(5); s["edges"] = [[1,2],[2,3],[3,4],[4,2],[4,5]]; s["controller"]["kappa"] = 0.23; s["controller"]["step"] = 0.05; s["controller"]["vbar"] = 0.15'
check cycle 'abs(j["theorem1_sum"] - 5270.33) < 0.01 and j["theorem1_terms"] > 20000 and j["theorem1_tail"] <= 1e-12 * j["theorem1_sum"] and j["c2"] is True' \
    'cycle 1->2->3->4->2, 4->5 at kappa = 0.23: Theorem 1 finite (5270.33) and certified'

make good 'pass'
check good 'j["theorem1_guaranteed"] is True and "theorem1_note" not in j and j["lemma1_bound"] is not None and "lemma1_note" not in j' \
    'the good scenario: Theorem 1 guaranteed, Lemma 1 bound'

exit $fail
