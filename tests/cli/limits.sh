#!/usr/bin/env bash
# Inputs too big to keep in the repository, generated here: giant arrays,
# 10^6-deep nesting, a 10^7-value array, a file above the size limit, a long
# string. Each must be refused (or loaded) quickly, with one error line and
# bounded memory (ulimit -v 4 GiB unless "sanitized").
#   limits.sh CLI GOOD_SCENARIO OUTDIR [sanitized]
set -u
cli=$1 good=$2 outdir=$3 sanitized=${4:-}
mkdir -p "$outdir"
fails=0 cases=0
limit=60
[ -n "$sanitized" ] && limit=300  # ASan and its leak check at exit are slow on millions of allocations
head_part=$(sed '$d' "$good" | sed '$s/$/,/')  # the good scenario without its closing brace
check() {  # file expected-exit expected-text
  local file=$1 want_exit=$2 want_text=$3 mode rc first t0
  for mode in simulate analyze; do
    cases=$((cases + 1))
    t0=$(date +%s)
    (
      [ -n "$sanitized" ] || ulimit -v 4194304
      exec timeout "$limit" "$cli" "$mode" "$file"
    ) >/dev/null 2>"$outdir/limits.err"
    rc=$?
    first=$(grep -m1 '^error: ' "$outdir/limits.err")
    [ "$want_exit" = 0 ] && first=$(head -1 "$outdir/limits.err")
    if [ "$rc" != "$want_exit" ] || [[ "$first" != *"$want_text"* ]] || grep -q internal "$outdir/limits.err"; then
      echo "FAIL: $mode $(basename "$file") -> exit $rc: $(head -c 300 "$outdir/limits.err") (expected $want_exit, '$want_text')"
      fails=$((fails + 1))
    fi
    echo "  $mode $(basename "$file"): exit $rc in $(( $(date +%s) - t0 )) s"
  done
  rm -f "$file"
}

f="$outdir/deep_arrays.json"
{ head -c 1000000 /dev/zero | tr '\0' '['; head -c 1000000 /dev/zero | tr '\0' ']'; } >"$f"
check "$f" 2 "nesting deeper than 64 levels"

f="$outdir/deep_objects.json"
{ awk 'BEGIN { for (i = 0; i < 1000000; i++) printf "{\"a\":"; printf "1"; for (i = 0; i < 1000000; i++) printf "}" }'; } >"$f"
check "$f" 2 "nesting deeper than 64 levels"

f="$outdir/many_robots.json"
awk 'BEGIN {
  n = 100001
  printf "{\"format\":\"formation-designer-scenario\",\"version\":1,\"name\":\"big\",\"robots\":["
  for (i = 0; i < n; i++) printf "%s{\"x\":%d,\"y\":0,\"theta\":0}", (i ? "," : ""), i
  printf "],\"formation\":["
  for (i = 0; i < n; i++) printf "%s[%d,0]", (i ? "," : ""), i
  printf "],\"edges\":[],\"leader_velocity\":{\"x\":\"0\",\"y\":\"0\"},"
  printf "\"controller\":{\"law\":\"proposed\",\"kappa\":0.05,\"k\":0.05,\"vbar\":0.15,\"step\":0.05},"
  printf "\"collision_avoidance\":{\"enabled\":false,\"kappa_phi\":0.01,\"radius\":0.3},\"simulation\":{\"steps\":1}}\n"
}' >"$f"
check "$f" 2 "robots: 100001 robots exceed the limit of 100000"

f="$outdir/many_edges.json"
{ printf '%s\n' "$head_part" | sed 's/"edges": *\[/"edges_old": [/'; printf '"edges": ['; awk 'BEGIN { for (i = 0; i < 2000001; i++) printf "%s[1,2]", (i ? "," : "") }'; printf ']}\n'; } >"$f"
check "$f" 2 "edges exceed the limit of 2000000"

f="$outdir/many_values.json"
{ printf '%s\n' "$head_part"; printf '"junk": ['; awk 'BEGIN { for (i = 0; i < 10000001; i++) printf "%s0", (i ? "," : "") }'; printf ']}\n'; } >"$f"
check "$f" 2 "more than 10000000 JSON values"

f="$outdir/too_big.json"
printf '%s\n' "$head_part" >"$f"
truncate -s 65M "$f"
check "$f" 2 "larger than 64 MiB"

f="$outdir/long_string.json"
{ printf '%s\n' "$head_part"; printf '"junk": "'; head -c 60000000 /dev/zero | tr '\0' 'a'; printf '"}\n'; } >"$f"
check "$f" 0 "warning: "

echo "limit cases: $cases, failures: $fails"
[ "$fails" = 0 ]
