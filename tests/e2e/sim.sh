#!/usr/bin/env bash
# End-to-end tests of `wheelleg export mjcf` and `wheelleg simulate` (issue 11).
source "$(dirname "$0")/lib.sh"

expect_ok export mjcf --help
expect_ok simulate --help
expect_true "simulate --help states the step bound" grep -q "1 to 20" "$E2E_OUT"
expect_true "simulate --help states the duration bound" grep -q "at most 120" "$E2E_OUT"

# Export: one self-contained MJCF and a JSON summary.
expect_ok export mjcf --robot swhegpro3 --stair 300:160:6 -o "$E2E_TMP/robot.xml" --json
expect_json_keys file wheelbase_mm track_mm hubs mass_kg spokes wheel_torque_limit_nm stair
expect_json 'd["wheelbase_mm"] == 510 and d["track_mm"] == 430 and abs(d["mass_kg"]["total"] - 17.65) < 1e-12'
expect_json '0 < d["spokes"]["max_outline_deviation_mm"] <= 0.5 and len(d["stair"]["riser_x_mm"]) == 6'
expect_true "MJCF written" grep -q "<mujoco model=\"swhegpro3\">" "$E2E_TMP/robot.xml"
expect_true "MJCF states the outline deviation" grep -q "Largest deviation of the capsule centrelines" "$E2E_TMP/robot.xml"
expect_ok export mjcf --wheelbase 460 --extension 30 -o "$E2E_TMP/robot2.xml"
expect_true "text output names the file" grep -q "robot2.xml" "$E2E_OUT"

expect_exit 2 "--wheelbase" export mjcf --wheelbase 100 -o "$E2E_TMP/bad.xml"
expect_exit 2 "--spoke-reading" export mjcf --spoke-reading nope -o "$E2E_TMP/bad.xml"
expect_exit 2 "--spoke-reading" simulate --tread 300 --riser 160 --spoke-reading nope
expect_ok export mjcf --spoke-reading centre_line -o "$E2E_TMP/chain.xml" --json
expect_json 'd["spokes"]["spoke_reading"] == "centre_line" and d["spokes"]["hub_plate_radius_mm"] == 0'
expect_true "the chain reading has no hub plate" bash -c '! grep -q hub_plate "$1"' _ "$E2E_TMP/chain.xml"
expect_exit 2 "--extension" export mjcf --extension 80 -o "$E2E_TMP/bad.xml"
expect_exit 2 "--stair" export mjcf --stair 300:160 -o "$E2E_TMP/bad.xml"
expect_exit 2 "--stair" export mjcf --stair 300:160:x -o "$E2E_TMP/bad.xml"
expect_exit 2 "--stair" export mjcf --stair 300:160:21 -o "$E2E_TMP/bad.xml"
# A robot file without the "dynamics" section the MuJoCo model needs.
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); del d["dynamics"]; json.dump(d, open(sys.argv[2], "w"))' \
  "$(dirname "$0")/../../data/robots/swhegpro3.json" "$E2E_TMP/nodyn.json"
expect_exit 2 "--robot" export mjcf --robot "$E2E_TMP/nodyn.json" -o "$E2E_TMP/bad.xml"
expect_exit 2 "--output" export mjcf
expect_true "no file left by a failed export" test ! -e "$E2E_TMP/bad.xml"

# Progress (issue 12): silent in a pipe, a bar on a terminal, the same stdout.
expect_progress simulate simulate --tread 300 --riser 160 --steps 1 --duration 3 --json
# Simulate: a short climb with a log that `smoothness` reads unchanged.
expect_ok simulate --tread 300 --riser 160 --steps 2 --duration 6 --log "$E2E_TMP/att.csv" --json
expect_json_keys status reason steps_climbed time_s smoothness wheels mujoco settings log
expect_json 'd["status"] in ("climbed", "stalled", "tipped_over", "fell_back", "duration_reached")'
expect_json 'd["mujoco"]["version"] == "2.2.2" and d["mujoco"]["warnings"] == 0'
expect_json 'len(d["wheels"]) == 4 and all(set(w) >= {"mean_abs_torque_nm", "peak_abs_torque_nm", "slip_distance_mm"} for w in d["wheels"])'
expect_json 'd["settings"]["speed_rad_s"] == 2 and d["settings"]["duration_s"] == 6 and "dynamics" in d["settings"]'
expect_true "log header" grep -q "^cost,yaw,pitch,roll$" "$E2E_TMP/att.csv"
cp "$E2E_OUT" "$E2E_TMP/first.json"
cp "$E2E_TMP/att.csv" "$E2E_TMP/first.csv"
expect_ok simulate --tread 300 --riser 160 --steps 2 --duration 6 --log "$E2E_TMP/att.csv" --json
expect_true "same JSON bytes on every run" cmp -s "$E2E_OUT" "$E2E_TMP/first.json"
expect_true "same log bytes on every run" cmp -s "$E2E_TMP/att.csv" "$E2E_TMP/first.csv"
expect_ok smoothness --log "$E2E_TMP/att.csv" --json
expect_json 'd["logged_cost_check"]["max_abs_error"] < 1e-9'
expect_ok simulate --tread 300 --riser 160 --steps 1 --duration 2
expect_true "text output has a status" grep -Eq "^(climbed|stalled|tipped_over|fell_back|duration_reached):" "$E2E_OUT"

# Invalid, non-finite or unreachable settings: exit 2, stdout empty, the flag named, no file.
expect_exit 2 "--speed" simulate --tread 300 --riser 160 --speed 1000 --log "$E2E_TMP/bad.csv"
expect_exit 2 "--speed" simulate --tread 300 --riser 160 --speed nan
expect_exit 2 "--speed" simulate --tread 300 --riser 160 --speed inf
expect_exit 2 "--speed" simulate --tread 300 --riser 160 --speed 0
expect_exit 2 "--speed" simulate --tread 300 --riser 160 --speed -1
expect_exit 2 "--duration" simulate --tread 300 --riser 160 --duration 121
expect_exit 2 "--duration" simulate --tread 300 --riser 160 --duration 0
expect_exit 2 "--duration" simulate --tread 300 --riser 160 --duration nan
expect_exit 2 "--steps" simulate --tread 300 --riser 160 --steps 0
expect_exit 2 "--steps" simulate --tread 300 --riser 160 --steps 21
expect_exit 2 "--tread" simulate --tread nan --riser 160
expect_exit 2 "--tread" simulate --tread 20000 --riser 160
expect_exit 2 "--riser" simulate --tread 300 --riser 0
expect_exit 2 "--riser" simulate --tread 300 --riser 2000
expect_exit 2 "--riser" simulate --tread 300
expect_exit 2 "--extension" simulate --tread 300 --riser 160 --extension 80
expect_exit 2 "--extension" simulate --tread 300 --riser 160 --extension inf
expect_exit 2 "--wheelbase" simulate --tread 300 --riser 160 --wheelbase 300 --log "$E2E_TMP/bad.csv"
expect_exit 2 "--wheelbase" simulate --tread 300 --riser 160 --wheelbase nan
expect_exit 2 "--wheelbase" simulate --tread 300 --riser 160 --wheelbase inf
expect_exit 2 "--duration" simulate --tread 300 --riser 160 --duration inf
expect_exit 2 "--riser" simulate --tread 300 --riser -inf
expect_exit 2 "--extension" simulate --tread 300 --riser 160 --extension nan
expect_exit 2 "--robot" simulate --tread 300 --riser 160 --robot "$E2E_TMP/nodyn.json"
expect_exit 2 "--tread" simulate --tread 300 --riser 160 --robot swhegpro
expect_exit 2 "no-such-dir" simulate --tread 300 --riser 160 --steps 1 --duration 1 --log "$E2E_TMP/no-such-dir/x.csv"
expect_true "no log left by a failed run" test ! -e "$E2E_TMP/bad.csv"

# --html (issue 23): the run replayed in 3-D, every 100 Hz sample a frame.
expect_ok simulate --tread 300 --riser 160 --steps 1 --duration 3 --log "$E2E_TMP/r.csv" --html "$E2E_TMP/r.html" --json
expect_json 'd["html"]["frames"] == d["samples"] and d["html"]["frame_stride"] == 1 and d["html"]["bytes"] > 10000'
expect_true "3-D replay page with its data" grep -q 'data-kind="3d"' "$E2E_TMP/r.html"
expect_exit 2 "no-such-dir" simulate --tread 300 --riser 160 --steps 1 --duration 1 --log "$E2E_TMP/nolog.csv" --html "$E2E_TMP/no-such-dir/r.html"
expect_true "no log left when the page cannot be written" test ! -e "$E2E_TMP/nolog.csv"

finish
