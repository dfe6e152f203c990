#!/usr/bin/env bash
# End-to-end tests of `wheelleg export outline` (issue 12): exact outlines for CAD.
source "$(dirname "$0")/lib.sh"

expect_ok export outline --help
expect_ok export outline --robot swhegpro3 --extension 41.73 --format svg -o "$E2E_TMP/w.svg" --json
expect_json 'd["arcs"] == 4 and d["segments"] == 3 and d["format"] == "svg" and abs(d["max_radius_mm"] - 201.46) < 0.01 and d["spoke_reading"] == "pivoted_arc"'
expect_true "SVG has the hub plate" grep -q 'id="hub_plate"' "$E2E_TMP/w.svg"
# The chain reading kept for comparison (issue 18): three arcs, three links, no plate, 209.7 mm.
expect_ok export outline --robot swhegpro3 --spoke-reading centre_line --extension 41.73 --format svg -o "$E2E_TMP/c.svg" --json
expect_json 'd["arcs"] == 3 and d["segments"] == 3 and d["spoke_reading"] == "centre_line" and abs(d["max_radius_mm"] - 209.7) < 0.1'
expect_true "SVG arcs are A commands" grep -q " A " "$E2E_TMP/w.svg"
expect_ok export outline --robot swhegpro3 --extension 41.73 --format dxf -o "$E2E_TMP/w.dxf"
expect_true "DXF has ARC entities" grep -qx "ARC" "$E2E_TMP/w.dxf"
expect_true "DXF has the hub plate as a CIRCLE" grep -qx "CIRCLE" "$E2E_TMP/w.dxf"
cp "$E2E_TMP/w.dxf" "$E2E_TMP/first.dxf"
expect_ok export outline --robot swhegpro3 --extension 41.73 --format dxf -o "$E2E_TMP/w.dxf"
expect_true "same DXF bytes on every run" cmp -s "$E2E_TMP/w.dxf" "$E2E_TMP/first.dxf"
expect_ok export outline --robot swhegpro3 --format csv -o "$E2E_TMP/w.csv"
expect_true "CSV header" grep -q "^kind,part,x1_mm,y1_mm,x2_mm,y2_mm,cx_mm,cy_mm,radius_mm,start_deg,end_deg$" "$E2E_TMP/w.csv"
expect_true "CSV has three spoke arcs and the hub plate" test "$(grep -c '^arc,' "$E2E_TMP/w.csv")" -eq 4
expect_ok export outline --robot swhegpro --rod 115 --format dxf -o "$E2E_TMP/s.dxf" --json
expect_json 'd["arcs"] == 2 and d["segments"] == 2 and d["robot"] == "swhegpro"'

# --html (issue 23): the stroke as a replay page, alone or beside a CAD file.
expect_ok export outline --html "$E2E_TMP/stroke.html" --json
expect_json 'd["file"] is None and d["format"] is None and d["html"]["frames"] == 121 and d["robot"] == "swhegpro3"'
expect_ok export outline --robot swhegpro --rod 115 --format csv -o "$E2E_TMP/s2.csv" --html "$E2E_TMP/sleg.html" --json
expect_json 'd["file"].endswith("s2.csv") and d["html"]["frames"] == 121'
expect_true "the page starts at the rod asked for" grep -q '"start_frame":60' "$E2E_TMP/sleg.html"
expect_ok export outline --html "$E2E_TMP/stroke2.html"
expect_true "text names the page" grep -q "over its stroke" "$E2E_TMP/stdout"
expect_exit 2 "--output" export outline --json
expect_ok export outline --html /dev/null --json
expect_json 'd["html"]["file"] == "/dev/null" and d["html"]["frames"] == 121'
expect_exit 2 "no-such-dir" export outline --format svg -o "$E2E_TMP/bad.svg" --html "$E2E_TMP/no-such-dir/x.html"

# Bad input: exit 2 naming the flag, stdout empty, no file left.
expect_exit 2 "--extension" export outline --extension 80 --format svg -o "$E2E_TMP/bad.svg"
expect_exit 2 "--extension" export outline --extension nan --format svg -o "$E2E_TMP/bad.svg"
expect_exit 2 "--extension" export outline --robot swhegpro --extension 30 --format svg -o "$E2E_TMP/bad.svg"
expect_exit 2 "--rod" export outline --robot swhegpro --rod 500 --format dxf -o "$E2E_TMP/bad.svg"
expect_exit 2 "--rod" export outline --robot swhegpro3 --rod 110 --format dxf -o "$E2E_TMP/bad.svg"
expect_exit 2 "--format" export outline --format pdf -o "$E2E_TMP/bad.svg"
expect_exit 2 "--format" export outline -o "$E2E_TMP/bad.svg"
expect_exit 2 "--output" export outline --format svg
expect_exit 2 "--robot" export outline --robot nosuch --format svg -o "$E2E_TMP/bad.svg"
expect_exit 2 "--spoke-reading" export outline --spoke-reading nope --format svg -o "$E2E_TMP/bad.svg"
expect_exit 2 "--spoke-reading" export outline --robot swhegpro --spoke-reading centre_line --rod 115 --format svg -o "$E2E_TMP/bad.svg"
expect_true "no file left by a failed export" test ! -e "$E2E_TMP/bad.svg"

finish
