#!/bin/bash
# Runs data/liggghts/foreign_example/in.cone (a LIGGGHTS deck conepen did not write) with the
# Debian liggghts binary and copies its outputs here, the test data of
# tests/app/liggghts_foreign_test.cpp and tests/study/liggghts_foreign_import_test.cpp:
#   tests/liggghts/foreign/regenerate.sh [LIGGGHTS]      (default: /usr/bin/liggghts)
# A run takes about 2 s; the same binary reproduces the files exactly.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
deck="$here/../../../data/liggghts/foreign_example"
liggghts=${1:-/usr/bin/liggghts}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$deck/in.cone" "$deck/cone.stl" "$work/"
(cd "$work" && "$liggghts" -in in.cone > screen.txt 2>&1) || {
    tail -20 "$work/screen.txt" >&2
    exit 1
}
rm -f "$here"/dump.*.txt
cp "$work"/dump.*.txt "$work/force.txt" "$here/"
echo "wrote $(ls "$here"/dump.*.txt | wc -l) dumps and force.txt to $here"
