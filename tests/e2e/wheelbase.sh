#!/usr/bin/env bash
# End-to-end tests of `wheelleg wheelbase` and `wheelleg climb` (issue 4).
source "$(dirname "$0")/lib.sh"

expect_ok wheelbase --help
expect_ok climb --help

# The paper's study: 300 x 160 mm, default range and step.
# Progress (issue 12): silent in a pipe, a bar on a terminal, the same stdout.
expect_progress wheelbase wheelbase --tread 300 --riser 160 --json
expect_json_keys optimum sweep bounds_mm solver status
expect_json 'd["status"] == "ok" and len(d["sweep"]) >= 50'
expect_json 'abs(d["optimum"]["wheelbase_mm"] - 510) <= 5'
expect_json 'set(d["optimum"]) >= {"wheelbase_mm", "rmse_mm", "pitch_rmse_deg"}'
expect_json 'all(set(p) >= {"wheelbase_mm", "rmse_mm", "pitch_rmse_deg"} for p in d["sweep"])'
expect_json 'set(d["solver"]) >= {"algorithm", "evaluations", "status"} and d["solver"]["status"] == "XTOL_REACHED"'
expect_json 'd["bounds_mm"][0] < d["bounds_mm"][1] and d["bounds_mm"][0] == d["sweep"][0]["wheelbase_mm"]'
cp "$E2E_OUT" "$E2E_TMP/first.json"
expect_ok wheelbase --tread 300 --riser 160 --json
expect_true "same bytes on every run" cmp -s "$E2E_OUT" "$E2E_TMP/first.json"

# Explicit range and CSV.
expect_ok wheelbase --tread 300 --riser 160 --min 450 --max 600 --step 1 --csv "$E2E_TMP/sweep.csv" --json
expect_json 'd["bounds_mm"] == [450, 600] and len(d["sweep"]) == 151'
expect_true "sweep CSV written" test "$(wc -l < "$E2E_TMP/sweep.csv")" -eq 152
expect_true "sweep CSV header" grep -q "^wheelbase_mm,rmse_mm,pitch_rmse_deg" "$E2E_TMP/sweep.csv"
expect_ok wheelbase --tread 300 --riser 160
expect_true "text output names the optimum" grep -q "optimum wheelbase" "$E2E_OUT"

# A stair the fully opened wheel cannot climb under the rigid rule: a status, exit 0 (the
# chain reading; the pivoted wheel climbs it).
expect_ok wheelbase --tread 300 --riser 120 --contact rigid --spoke-reading centre_line --json
expect_json 'd["status"] == "cannot_climb" and "riser" in d["reason"]'
# With friction (the default) it climbs by sliding its tips down the riser faces.
expect_ok wheelbase --tread 300 --riser 120 --json
expect_json 'd["status"] == "ok" and d["climb"]["contacts"]["riser_contacts"] > 0'

# A climb that never settles (chain reading: the map does not describe it, the simulation drifts
# a step per cycle to the landing): a status, exit 0.
expect_ok wheelbase --tread 240 --riser 112 --extension 35.41 --spoke-reading centre_line --json
expect_json 'd["status"] == "no_steady_state" and "drift" in d["reason"]'
# The partly opened chain-reading wheel on 300 x 160 drifts slowly for about a hundred steps and
# then settles on its periodic orbit after the 150th (issue 21: the verdict is the map's, not the
# cap's; paper-notes 19).
expect_ok wheelbase --tread 300 --riser 160 --extension 10 --spoke-reading centre_line --json
expect_json 'd["status"] == "ok" and d["climb"]["periodic_orbit"]["steps_to_settle"] > 150 and d["climb"]["periodic_orbit"]["multiplier"] < 1'
# The pivoted wheel (default) nearly closed, 10 mm of rod, cannot lift itself onto a 160 mm
# riser: its tips slip on the nosing, turn after turn, and the climb's progress guard stops it.
expect_ok wheelbase --tread 300 --riser 160 --extension 10 --json
expect_json 'd["status"] == "cannot_climb" and "no progress" in d["reason"]'

# Bad input: exit 2, stdout empty, stderr names the flag.
expect_exit 2 "--max: 500 mm must be above --min 600" wheelbase --tread 300 --riser 160 --min 600 --max 500
expect_exit 2 "--spoke-reading" wheelbase --tread 300 --riser 160 --spoke-reading nope
expect_exit 2 "--max: 600 mm must be above --min 600" wheelbase --tread 300 --riser 160 --min 600 --max 600
expect_exit 2 "--step" wheelbase --tread 300 --riser 160 --step 0
expect_exit 2 "--step" wheelbase --tread 300 --riser 160 --step -1
# Fewer than 50 points with a step the user set: a warning (issue 10), not a refusal.
expect_ok wheelbase --tread 300 --riser 160 --step 100
expect_true "a coarse step warns" grep -q "warning: --step" "$E2E_ERR"
expect_exit 2 "--min" wheelbase --tread 300 --riser 160 --min 100
expect_exit 2 "--tread" wheelbase --tread nan --riser 160
expect_exit 2 "--riser" wheelbase --tread 300 --riser inf
expect_exit 2 "--tread" wheelbase --tread 0 --riser 160
expect_exit 2 "--extension" wheelbase --tread 300 --riser 160 --extension 80
expect_exit 2 "--robot" wheelbase --tread 300 --riser 160 --robot swhegpro

# climb: trajectory CSV.
expect_ok climb --tread 300 --riser 160 --steps 12 --csv "$E2E_TMP/climb.csv" --json
expect_json 'd["status"] == "ok" and d["output_steps"] > 1000'
expect_true "climb CSV header" grep -q "^wheel_angle_deg,hub_x_mm,hub_y_mm,contact_x_mm,contact_y_mm,contact_kind" "$E2E_TMP/climb.csv"
expect_true "climb CSV has one row per output step" test "$(($(wc -l < "$E2E_TMP/climb.csv") - 1))" -eq "$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["output_steps"])' "$E2E_OUT")"
expect_ok climb --tread 300 --riser 160 --steps 12 --wheelbase 510 --csv "$E2E_TMP/climb2.csv"
expect_true "wheelbase columns" grep -q "rear_hub_x_mm,rear_hub_y_mm,body_pitch_deg,phase_difference_deg" "$E2E_TMP/climb2.csv"
expect_ok climb --tread 300 --riser 120 --steps 6 --contact rigid --spoke-reading centre_line --csv "$E2E_TMP/climb3.csv" --json
expect_json 'd["status"] == "cannot_climb" and d["spoke_riser"]["hit"] and d["jam"] == "riser_face"'
expect_exit 2 "--wheelbase" climb --tread 300 --riser 160 --wheelbase 100 --csv "$E2E_TMP/x.csv"
expect_exit 2 "--riser" climb --tread 300 --riser -5 --csv "$E2E_TMP/x.csv"
touch "$E2E_TMP/plainfile"
expect_exit 2 "plainfile/sub" climb --tread 300 --riser 160 --steps 2 --csv "$E2E_TMP/plainfile/sub/c.csv"
expect_true "no partial climb file" test ! -e "$E2E_TMP/x.csv"

# The problem file and its claims.
expect_ok run swhegpro3_wheelbase --json
expect_json 'all(c["pass"] for c in d["claims"] if c["id"] in ("wheelbase.optimum.300x160", "wheelbase.worse.460", "wheelbase.worse.560"))'
expect_json 'len([c for c in d["claims"] if c["id"].startswith("wheelbase.")]) == 3'
finish
