"""CITATION.cff: valid YAML in the Citation File Format 1.2.0 with the keys it
requires, this version, and the paper the software implements as the
preferred citation and a reference.

    citation.py CITATION.cff PROJECT_VERSION
"""
import sys

import yaml

path, version = sys.argv[1:3]
cff = yaml.safe_load(open(path, encoding="utf-8"))
failures = []
for key in ("cff-version", "message", "title", "authors", "type", "version", "preferred-citation", "references"):
    if key not in cff:
        failures.append(f"missing key {key}")
if cff.get("cff-version") != "1.2.0":
    failures.append(f"cff-version {cff.get('cff-version')!r}")
if cff.get("type") != "software":
    failures.append("type is not software")
if str(cff.get("version")) != version:
    failures.append(f"version {cff.get('version')!r}, the project is {version}")
paper = "Leader–follower formation control of four-legged robots with discrete-valued inputs"
for where, ref in [("preferred-citation", cff.get("preferred-citation", {}))] + [
    ("references", r) for r in cff.get("references", [])
]:
    names = [a.get("family-names") for a in ref.get("authors", [])]
    if ref.get("title") != paper or names != ["Izumi", "Xin"] or ref.get("year") != 2023 or ref.get("type") != "article":
        failures.append(f"{where}: not Izumi & Xin (2023): {ref}")
    if "Dynamics and Control" not in ref.get("journal", ""):
        failures.append(f"{where}: journal {ref.get('journal')!r}")
for f in failures:
    print("FAIL:", f)
print(f"CITATION.cff failures: {len(failures)}")
sys.exit(1 if failures else 0)
