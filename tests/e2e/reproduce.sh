#!/usr/bin/env bash
# `wheelleg reproduce`, checked on the suite's one reproduce run: the ctest fixture
# `reproduce_fixture` ran `reproduce --out DIR --json` once (about a minute) with stderr on a
# pseudo-terminal; this checks what it wrote rather than running it again. Labelled
# "reproduce" with the fixture and the report tests (ctest -L reproduce).
source "$(dirname "$0")/lib.sh"
DOC="$(cd "$(dirname "$0")/../.." && pwd)/docs/formats.md"

REP=${WHEELLEG_REPRODUCE_DIR:?run through ctest: the reproduce fixture sets WHEELLEG_REPRODUCE_DIR}
expect_true "reproduce --json printed its summary" python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); assert d["out"] == sys.argv[2] and d["summary"]["total"] == d["summary"]["passed"] + d["summary"]["failed"] and d["summary"]["unexpected_disagreements"] == 0, d' "$REP.stdout.json" "$REP"
expect_true "results.json written" test -s "$REP/results.json"
expect_true "report.md written" test -s "$REP/report.md"
expect_true "report.html written" test -s "$REP/report.html"
expect_true "figures written, each SVG with its CSV" bash -c 'ls "$1"/figures/*.svg >/dev/null && for f in "$1"/figures/*.svg; do test -s "${f%.svg}.csv" || exit 1; done' _ "$REP"
expect_true "replays written, each with its CSV" bash -c 'ls "$1"/replays/replay-*-kinematic.csv "$1"/replays/replay-*-mujoco.csv "$1"/replays/replay-*-stroke.csv >/dev/null' _ "$REP"
expect_true "report.html holds every replay" bash -c 'for f in "$1"/replays/*.csv; do id=$(basename "$f" .csv); grep -q "class=\"wl-replay\" id=\"$id\"" "$1/report.html" || exit 1; done' _ "$REP"
expect_true "no partial file left" test -z "$(ls -A "$REP" | grep -v -E '^(results.json|report.md|report.html|figures|replays)$')"
# Progress (issue 12): the fixture ran with stderr on a pseudo-terminal: a bar with a count and
# an ETA, ending in "done"; stdout (the JSON above) carries none of it.
expect_true "progress bar drawn on a terminal" grep -aqE 'reproduce \[#*-*\] [0-9]+/[0-9]+  ETA' "$REP.tty.txt"
expect_true "progress bar completes" grep -aqE 'reproduce \[#{30}\] ([0-9]+)/\1  done in' "$REP.tty.txt"
expect_true "no progress on stdout" bash -c '! grep -aq "ETA\|done in" "$1"' _ "$REP.stdout.json"

# docs/formats.md names every column of the replays' CSV (the per-body pose columns as pose_<body>_...).
expect_true "replay CSV columns documented in docs/formats.md" python3 -c '
import glob, re, sys
doc = open(sys.argv[2]).read()
missing = set()
for f in glob.glob(sys.argv[1] + "/replays/*.csv"):
    for c in open(f).readline().strip().split(","):
        c = re.sub(r"^pose_.+(_x_mm|_y_mm|_z_mm|_qw|_qx|_qy|_qz)$", r"pose_<body>\1", c)
        if "`%s`" % c not in doc:
            missing.add(c)
assert not missing, sorted(missing)' "$REP" "$DOC"
# docs/formats.md names every top-level key of results.json.
expect_true "results.json keys documented in docs/formats.md" python3 -c '
import json, sys
doc = open(sys.argv[2]).read()
missing = [k for k in json.load(open(sys.argv[1])) if "`%s`" % k not in doc]
assert not missing, missing' "$REP/results.json" "$DOC"
finish
