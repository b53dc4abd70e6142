"""Prints a formation-cli JSON output without its "provenance" member (the
last one; docs/cli.md, "Provenance"), or a CSV output without its first line
(the provenance as a "# {...}" comment), every other byte as written, so that
outputs made by different commands (threads, shards and merges, dates) can
be compared byte for byte.

    strip_provenance.py FILE   (- for standard input)
"""
import sys

text = sys.stdin.read() if sys.argv[1] == "-" else open(sys.argv[1], encoding="utf-8").read()
if text.startswith("# {"):
    sys.stdout.write(text[text.index("\n") + 1:])
    sys.exit(0)
at = text.rfind(',\n "provenance": {')
if at < 0 or not text.endswith("\n }\n}\n"):
    sys.exit(f"{sys.argv[1]}: no provenance member at the end")
sys.stdout.write(text[:at] + "\n}\n")
