#!/usr/bin/env python3
"""Check that host/'s folders include only the folders docs/architecture.md allows them.

Reads the table between <!-- BEGIN layers --> and <!-- END layers --> in DOC (rows `| `folder` | ... | a, b, c |`:
the last column lists the folders a file in that folder may include, by the first component of a quoted include),
then every .cpp and .hpp under HOST. Fails when a file includes a folder its row does not list, or when a folder of
HOST has no row (a new folder must say where it sits).

Usage: check_layers.py HOST DOC
Exit codes: 0 the layering holds, 1 it does not (each violation printed), 2 bad usage or unreadable input.
"""
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([A-Za-z0-9_]+)/', re.M)
ROW = re.compile(r"^\|\s*`([A-Za-z0-9_]+)`\s*\|.*\|\s*([A-Za-z0-9_, ]+?)\s*\|\s*$")


def allowed_table(doc):
    text = pathlib.Path(doc).read_text()
    begin, end = "<!-- BEGIN layers -->", "<!-- END layers -->"
    if begin not in text or end not in text:
        raise ValueError(f"{doc} has no layers block")
    block = text.split(begin, 1)[1].split(end, 1)[0]
    table = {}
    for line in block.strip().splitlines():
        m = ROW.match(line)
        if not m:
            raise ValueError(f"{doc}: not a layers row: {line!r}")
        table[m.group(1)] = {x.strip() for x in m.group(2).split(",") if x.strip()}
    return table


def violations(host, table):
    host = pathlib.Path(host)
    bad = []
    for folder in sorted(p for p in host.iterdir() if p.is_dir()):
        if folder.name not in table:
            bad.append(f"host/{folder.name}/ has no row in the layers table")
            continue
        for f in sorted(folder.rglob("*")):
            if f.suffix not in (".cpp", ".hpp"):
                continue
            for inc in INCLUDE.findall(f.read_text(errors="replace")):
                if inc not in table[folder.name]:
                    bad.append(f"{f.relative_to(host.parent)} includes {inc}/, which {folder.name}/ may not")
    return bad


def main(argv):
    if len(argv) != 2:
        print("usage: check_layers.py HOST DOC", file=sys.stderr)
        return 2
    try:
        table = allowed_table(argv[1])
        bad = violations(argv[0], table)
    except (OSError, ValueError) as e:
        print(f"check_layers: error: {e}", file=sys.stderr)
        return 2
    for b in bad:
        print(f"check_layers: {b}", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
