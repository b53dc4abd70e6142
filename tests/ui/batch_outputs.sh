#!/usr/bin/env bash
# formation-designer --video and --report on fig07: ffprobe counts N + 1 frames
# of the requested size (MP4/H.264 and WebM/VP9); bad options give one line and
# exit 2 without a file; the PDF has the check names and the Theorem 1 bound
# (pdftotext), no raster image on the plot pages (pdfimages), and every page
# renders (pdftoppm).
#   batch_outputs.sh DESIGNER EXAMPLE OUTDIR
set -u
designer=$1 sc=$2 out=$3
export QT_QPA_PLATFORM=offscreen FD_NO_RECOVERY=1
export XDG_RUNTIME_DIR="$out/xdg"
rm -rf "$out" && mkdir -p "$out" && mkdir -m 700 "$XDG_RUNTIME_DIR"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
frames() { ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height \
  -of csv=p=0 "$1"; }

"$designer" --video "$out/run.mp4" --fps 10 --size 320x240 "$sc" 2>"$out/mp4.err" || fail "--video mp4: $(cat "$out/mp4.err")"
[ "$(frames "$out/run.mp4")" = "320,240,121" ] || fail "mp4: $(frames "$out/run.mp4"), expected 320,240,121"
"$designer" --video "$out/run.webm" --video-plots --size 480x270 "$sc" 2>/dev/null || fail "--video webm"
[ "$(frames "$out/run.webm")" = "480,270,121" ] || fail "webm: $(frames "$out/run.webm"), expected 480,270,121"
ls "$out"/*.partial-* >/dev/null 2>&1 && fail "a partial video was left behind"
for bad in "--size 321x240" "--size 10x10" "--fps 0" "--size big"; do
  # shellcheck disable=SC2086
  "$designer" --video "$out/bad.mp4" $bad "$sc" 2>"$out/bad.err"
  rc=$?
  [ $rc -eq 2 ] || fail "$bad: exit $rc, expected 2"
  [ "$(wc -l <"$out/bad.err")" -eq 1 ] || fail "$bad: not one line: $(cat "$out/bad.err")"
  [ -e "$out/bad.mp4" ] && fail "$bad: a file was written"
done

"$designer" --report "$out/report.pdf" "$sc" 2>"$out/pdf.err" || fail "--report: $(cat "$out/pdf.err")"
text=$(pdftotext "$out/report.pdf" - 2>/dev/null)
for want in "(C1) graph" "(C2) gain" "Lemma 1 bound" "Lemma 2 bound" "Theorem 1 bound" "E ≤ 1.266" "(21)" \
  "Settling" "Parameters" "Graph" "1→2"; do
  grep -qF -- "$want" <<<"$text" || fail "the report lacks '$want'"
done
# Its provenance: version, commit, the scenario's SHA-256 (as formation-cli computes it), command line, date.
cli="$(dirname "$designer")/formation-cli"
flat=$(tr '\n' ' ' <<<"$text")
if [ -x "$cli" ]; then
  version=$("$cli" --version | sed -n '1s/.* //p') commit=$("$cli" --version | sed -n '2s/^commit //p')
  sha=$("$cli" analyze "$sc" | python3 -c 'import json, sys; print(json.load(sys.stdin)["provenance"]["scenario"]["sha256"])')
  for want in "Formation Designer $version (commit $commit)" "Scenario SHA-256 $sha" "Command line: " \
    "Seed: none"; do
    grep -qF -- "$want" <<<"$flat" || fail "the report lacks '$want'"
  done
  pdfinfo "$out/report.pdf" | grep -q "^Creator: *Formation Designer $version (commit $commit)" || fail "PDF Creator"
fi
grep -qE "Threads: [0-9]+\. Seed: .*[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9:]{8}Z\." <<<"$flat" || fail "the report lacks threads/date"
pages=$(pdfinfo "$out/report.pdf" | awk '/^Pages:/ {print $2}')
[ "${pages:-0}" -ge 4 ] || fail "report: $pages pages, expected at least 4"
# Pages 3.. are the plots: vector graphics only.
raster=$(pdfimages -f 3 -l "$pages" -list "$out/report.pdf" | awk 'NR > 2' | wc -l)
[ "$raster" -eq 0 ] || fail "$raster raster images on the plot pages"
pdftoppm -r 30 -png "$out/report.pdf" "$out/page" || fail "pdftoppm"
[ "$(ls "$out"/page*.png 2>/dev/null | wc -l)" -eq "$pages" ] || fail "pdftoppm did not render every page"

[ $fails -eq 0 ] && echo ok
exit $((fails > 0))
