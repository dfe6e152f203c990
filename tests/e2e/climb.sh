#!/usr/bin/env bash
# End-to-end tests of the friction climb model's commands (issue 8): climb verdicts, rod-length
# objectives and climb object, plan, rod-table verdict columns.
source "$(dirname "$0")/lib.sh"

expect_ok plan --help
# climb without --csv: the verdict and its numbers.
expect_ok climb --tread 300 --riser 120 --json
expect_json_keys status verdict contact_model contacts spoke_riser steady steps_simulated
expect_json 'd["verdict"] == "ok" and d["contact_model"] == "friction" and d["contacts"]["riser_contacts"] > 0'
expect_json 'd["contacts"]["slip_mm"] > 0 and d["contacts"]["max_friction_ratio"] <= 1 + 1e-9'
expect_json 'd["steps_simulated"] < 150 and d["steady_tolerance_mm"] == 0.001'
expect_ok climb --tread 300 --riser 120 --contact rigid --json
# Rigid (no-slip) contact cannot climb C1: the pivoted wheel's arc root on the tread and its hub
# plate on the nosing wedge it (the chain reading jammed on the riser face, pinned below).
expect_json 'd["verdict"] == "cannot_climb" and d["jam"] == "wedged" and "hub_on_nosing" in d["reason"] and "step" in d["reason"]'
expect_ok climb --tread 300 --riser 120 --contact rigid --spoke-reading centre_line --json
expect_json 'd["verdict"] == "cannot_climb" and d["jam"] == "riser_face" and "step" in d["reason"]'
# C2 fully opened (paper: unstable): the pivoted wheel climbs the flight with riser contacts but
# never settles (no steady state after 150 steps, drifting); the chain reading jams on it.
expect_ok climb --tread 300 --riser 80 --json
expect_json 'd["verdict"] == "no_steady_state" and not d["steady"] and d["steps_simulated"] > 150 and d["drift_mm"] > 1 and d["contacts"]["riser_contacts"] > 0'
expect_ok climb --tread 300 --riser 80 --spoke-reading centre_line --json
expect_json 'd["verdict"] == "cannot_climb" and d["jam"] != "" and d["where_step"] > 0'
expect_ok climb --tread 300 --riser 160 --friction 0.3 --json
expect_json 'd["contacts"]["friction_coefficient"] == 0.3'
expect_ok climb --tread 300 --riser 160 --spoke-reading outer_edge_0p22m --json
expect_json 'abs(d["wheel"]["tip_radius_mm"] - 220) < 0.01'
expect_ok climb --tread 300 --riser 120 --csv "$E2E_TMP/c.csv"
expect_true "motion column" grep -q ",motion$" <(head -1 "$E2E_TMP/c.csv")
expect_true "a double slide in the trajectory" grep -q ",double_slide$" "$E2E_TMP/c.csv"
expect_true "text names the verdict" grep -q "^ok" "$E2E_OUT"
cp "$E2E_TMP/c.csv" "$E2E_TMP/c1.csv"
expect_ok climb --tread 300 --riser 120 --csv "$E2E_TMP/c.csv"
expect_true "same bytes on every run" cmp -s "$E2E_TMP/c.csv" "$E2E_TMP/c1.csv"
# --html (issue 23): a self-contained replay page beside the CSV; a bad target fails before the climb.
expect_ok climb --tread 300 --riser 120 --wheelbase 510 --steps 2 --csv "$E2E_TMP/r.csv" --html "$E2E_TMP/r.html" --json
expect_json 'd["html"]["file"].endswith("r.html") and d["html"]["frames"] == d["html"]["computed_frames"] and d["html"]["frame_stride"] == 1'
expect_json 'd["html"]["frames"] + 1 == sum(1 for _ in open(d["csv"]))'
expect_true "replay page is one HTML file with its data" grep -q 'class="wl-data"' "$E2E_TMP/r.html"
expect_true "replay page loads nothing" grep -q "default-src 'none'" "$E2E_TMP/r.html"
expect_ok climb --tread 300 --riser 120 --steps 1 --html "$E2E_TMP/r2.html"
expect_true "text names the replay" grep -q "frames written to" "$E2E_TMP/stdout"
expect_exit 2 "no-such-dir" climb --tread 300 --riser 120 --csv "$E2E_TMP/nocsv.csv" --html "$E2E_TMP/no-such-dir/r.html"
expect_true "no CSV written when the page cannot be" test ! -e "$E2E_TMP/nocsv.csv"
expect_exit 2 "--html: .*is a folder" climb --tread 300 --riser 120 --html "$E2E_TMP"
expect_exit 2 "--contact" climb --tread 300 --riser 160 --contact soft
expect_exit 2 "--friction" climb --tread 300 --riser 160 --friction -1
expect_exit 2 "--spoke-reading" climb --tread 300 --riser 160 --spoke-reading nope

# rod-length: the climb object, and the objectives.
expect_ok rod-length --tread 300 --riser 120 --json
expect_json 'd["objective"] == "t-aim" and set(d["climb"]) >= {"status", "riser_contacts", "slip_mm", "least_clearance_mm"}'
expect_json 'd["climb"]["status"] == "ok" and abs(d["extension_mm"] - 41.73) < 0.01'
expect_ok rod-length --tread 300 --riser 120 --objective pitch --json
expect_json 'd["objective"] == "pitch" and d["status"] == "ok" and d["climb"]["status"] == "ok" and d["pitch"]["available"]'
expect_json 'set(d["solver"]) >= {"algorithm", "evaluations", "status", "converged"} and d["solver"]["evaluations"] > 0'
# B1 (340 x 165): the pivoted wheel climbs it; the clearance optimum lies inside the stroke, T_Aim beyond it.
expect_ok rod-length --tread 340 --riser 165 --objective clearance --json
expect_json 'd["status"] == "ok" and d["solver"]["converged"] and d["climb"]["status"] == "ok" and d["t_aim"]["status"] == "beyond_max_extension"'
# The objective is the approach's and the steady cycle's clearance; the reported climb adds the
# transient before it settles, which here passes closer to a riser (docs/formats.md).
expect_json '0 <= d["extension_mm"] <= 50 and d["objective_value"] >= d["climb"]["least_clearance_mm"] - 1e-9 and d["climb"]["least_clearance_mm"] > 0'
# A 240 mm riser (above the highest single step) climbs at no extension: no_climbing_extension, not converged.
expect_ok rod-length --tread 300 --riser 240 --objective clearance --json
expect_json 'd["status"] == "no_climbing_extension" and not d["solver"]["converged"]'
expect_exit 2 "--objective" rod-length --tread 300 --riser 120 --objective best

# plan: one answer per stair.
expect_ok plan --tread 300 --riser 120 --json
expect_json_keys type extensions wheelbase slope_deg
expect_json 'd["type"] == "C" and [e["objective"] for e in d["extensions"]] == ["t-aim", "clearance", "pitch"]'
expect_json 'all("climb" in e and "pitch" in e for e in d["extensions"]) and d["wheelbase"]["status"] == "ok"'
expect_ok plan --tread 300 --riser 120
expect_true "plan text lists the objectives" grep -q "clearance: extension" "$E2E_OUT"
expect_exit 2 "--riser" plan --tread 300 --riser 0

# rod-table: verdict columns, and --no-climb.
expect_ok rod-table --tread 280:300:10 --riser 120:160:20 -o "$E2E_TMP/t.csv"
expect_true "climb columns" grep -q "climb_status,least_clearance_mm" <(head -1 "$E2E_TMP/t.csv")
expect_true "9 rows" test "$(($(wc -l < "$E2E_TMP/t.csv") - 1))" -eq 9
expect_true "verdict facts" grep -q "verdict_check_mismatches" "$E2E_TMP/t.csv.meta.json"
expect_ok rod-table --tread 280:300:10 --riser 120:160:20 --no-climb -o "$E2E_TMP/t2.csv"
expect_true "no climb columns" bash -c "head -1 $E2E_TMP/t2.csv | grep -q \",status\" && ! head -1 $E2E_TMP/t2.csv | grep -q climb_status"
expect_ok rod-table --tread 280:300:10 --riser 120:160:20 --format c-header -o "$E2E_TMP/t.h"
expect_true "C header carries the verdicts" grep -q "climb_status" "$E2E_TMP/t.h"
expect_ok rod-table --tread 280:300:10 --riser 120:160:20 --format ros2-yaml -o "$E2E_TMP/t.yaml"
expect_true "ROS 2 YAML carries the verdicts" grep -q "least_clearance_mm" "$E2E_TMP/t.yaml"
# Progress (issue 12) while the verdicts are climbed: silent in a pipe, a bar on a terminal.
expect_progress rod-table rod-table --tread 280:300:10 --riser 120:160:20 --format json
# Bounded before any work starts: exit 2 naming the flag, nothing written.
expect_exit 2 "--tread.*2000" plan --tread 1e5 --riser 160
expect_exit 2 "--friction.*\[0.01, 10\]" rod-length --tread 300 --riser 120 --objective pitch --friction 1e9
expect_exit 2 "limited to 1000000 cells" rod-table --tread 240:450:0.1 --riser 80:180:0.1 -o "$E2E_TMP/big.csv"
expect_true "no table left behind" test ! -e "$E2E_TMP/big.csv"
cp "$E2E_TMP/t.csv" "$E2E_TMP/keep.csv"
expect_exit 2 "--friction" rod-table --tread 280:300:10 --riser 120:160:20 --friction 0 -o "$E2E_TMP/t.csv"
expect_exit 2 "--spoke-reading" rod-table --tread 280:300:10 --riser 120:160:20 --spoke-reading nope -o "$E2E_TMP/t.csv"
expect_true "a failed run keeps the old file" cmp -s "$E2E_TMP/t.csv" "$E2E_TMP/keep.csv"
finish
