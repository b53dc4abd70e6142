#!/usr/bin/env bash
# formation-cli generate: collision-free starts and distinct desired positions
# (every pair at least the body width 0.15 m apart), for small and large n.
#   generate.sh CLI OUTDIR
set -u
cli=$1 outdir=$2
mkdir -p "$outdir"
fails=0
for args in "--robots 500 --seed 3" "--robots 2 --seed 1" "--robots 37 --seed 9 --degree 4" "--robots 2000 --seed 5"; do
  f="$outdir/gen.json"
  # shellcheck disable=SC2086
  "$cli" generate $args >"$f" || { echo "FAIL: generate $args"; fails=$((fails + 1)); continue; }
  python3 - "$f" "$args" <<'PY' || fails=$((fails + 1))
import json, math, sys
s = json.load(open(sys.argv[1]))
w = 0.15
def closest(pts):
    cells = {}
    for k, (x, y) in enumerate(pts):
        cells.setdefault((math.floor(x / w), math.floor(y / w)), []).append(k)
    best = math.inf
    for k, (x, y) in enumerate(pts):
        cx, cy = math.floor(x / w), math.floor(y / w)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for j in cells.get((cx + dx, cy + dy), []):
                    if j != k:
                        best = min(best, math.hypot(x - pts[j][0], y - pts[j][1]))
    return best
for name, pts in (("start", [(r["x"], r["y"]) for r in s["robots"]]), ("formation", s["formation"])):
    best = closest(pts)
    if best < w:
        print(f"FAIL: generate {sys.argv[2]}: {name} positions {best:.4f} m apart < {w} m")
        sys.exit(1)
if s["robots"][0] != {"x": 0.0, "y": 0.0, "theta": 0.0} or s["formation"][0] != [0.0, 0.0]:
    print(f"FAIL: generate {sys.argv[2]}: the leader is not at the origin")
    sys.exit(1)
PY
done
echo "generate failures: $fails"
[ "$fails" = 0 ]
