#!/usr/bin/env bash
# What `cmake --install` puts beside formation-cli (components cli and data):
# the man page (help2man) and the bash completion generated from the verb
# table, the Python examples, the Slurm scripts and the scenario MIME type.
#   install.sh BUILD_DIR SOURCE_DIR OUTDIR
set -u
build=$1 src=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
prefix="$out/prefix"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
for c in cli data; do
  cmake --install "$build" --prefix "$prefix" --component "$c" >>"$out/install.log" || fail "install component $c"
done
cli="$prefix/bin/formation-cli"
[ -x "$cli" ] || { echo "FAIL: no $cli"; exit 1; }
share="$prefix/share"

# The man page: from --help and --version, every verb and option in it.
man1="$share/man/man1/formation-cli.1"
if [ -f "$man1" ]; then
  grep -q '^\.TH FORMATION-CLI "1"' "$man1" || fail "man page: no .TH line"
  grep -q "$("$cli" --version | head -1 | sed 's/.* //')" "$man1" || fail "man page: not this version"
  sed 's/\\-/-/g' "$man1" >"$out/man.txt"  # roff's \- as -
  for v in simulate analyze generate estimate sweep suggest commands; do
    grep -q "^$v:" "$out/man.txt" && grep -q "$v " "$out/man.txt" || fail "man page lacks $v"
  done
  for o in samples write-start max-settling unquantized check; do
    grep -q -- "--$o" "$out/man.txt" || fail "man page lacks --$o"
  done
else
  fail "no man page $man1 (help2man missing?)"
fi

# The bash completion: verbs, options, sweep parameters, file names.
comp="$share/bash-completion/completions/formation-cli"
[ -f "$comp" ] || fail "no completion script $comp"
complete_words() {  # words... -> the completions of the last word
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _formation_cli; printf "%s\n" "${COMPREPLY[@]}"' \
    _ "$comp" "$@"
}
[ "$(complete_words formation-cli est)" = estimate ] || fail "completion of 'est': $(complete_words formation-cli est)"
[ "$(complete_words formation-cli --ver)" = --version ] || fail "completion of '--ver'"
[ "$(complete_words formation-cli estimate FILE --sa)" = --samples ] || fail "completion of 'estimate --sa'"
[ "$(complete_words formation-cli simulate FILE --ch)" = --check ] || fail "completion of 'simulate --ch'"
complete_words formation-cli sweep FILE --param kap | grep -qx kappa || fail "completion of '--param kap'"
[ -z "$(complete_words formation-cli estimate FILE --samples "")" ] || fail "a number was completed"
# Every option of every verb's --help is completed, and nothing else.
for v in simulate analyze generate estimate sweep suggest commands; do
  want=$("$cli" "$v" --help | sed -n 's/^  \(--[a-z0-9-]*\).*/\1/p' | sort | tr '\n' ' ')
  got2=$(complete_words formation-cli "$v" - | sort | tr '\n' ' ')
  [ "$want" = "$got2" ] || fail "$v: completion '$got2' != --help options '$want'"
  [ -n "$want" ] || fail "$v: no options in --help"
done

# The Python examples and the Slurm scripts.
for f in "$src"/examples/python/*.py; do
  cmp -s "$f" "$share/formation-designer/examples/python/$(basename "$f")" || fail "examples/python/$(basename "$f") not installed"
done
for f in "$src"/scripts/slurm/*; do
  t="$share/formation-designer/slurm/$(basename "$f")"
  cmp -s "$f" "$t" || fail "scripts/slurm/$(basename "$f") not installed"
  [ -x "$f" ] && [ ! -x "$t" ] && fail "$t lost its execute bit"
done

# The MIME type: a scenario is application/x-formation-scenario, other JSON stays application/json;
# the .desktop entry opens scenarios, not every JSON file.
xml="$share/mime/packages/formation-designer.xml"
[ -f "$xml" ] || fail "no $xml"
grep -q '^MimeType=application/x-formation-scenario;$' "$src/resources/formation-designer.desktop" ||
  fail "the .desktop MimeType is not application/x-formation-scenario"
grep -q 'application/json' "$src/resources/formation-designer.desktop" && fail "the .desktop file still claims application/json"
if command -v update-mime-database >/dev/null && command -v gio >/dev/null; then
  update-mime-database "$share/mime" || fail "update-mime-database rejects $xml"
  echo '{"format": "something-else", "robots": []}' >"$out/plain.json"
  types=$(XDG_DATA_DIRS="$share:/usr/share" gio info -a standard::content-type "$src/examples/fig07-proposed.json" \
    "$out/plain.json" | sed -n 's/.*standard::content-type: //p' | tr '\n' ' ')
  [ "$types" = "application/x-formation-scenario application/json " ] || fail "MIME types: '$types'"
else
  echo "note: update-mime-database or gio missing (shared-mime-info, libglib2.0-bin): MIME lookup not checked"
fi
echo "install failures: $fails"
[ "$fails" = 0 ]
