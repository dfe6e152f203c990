#!/usr/bin/env bash
# End-to-end tests of `wheelleg export mjcf --robot swhegpro` and `wheelleg simulate --robot
# swhegpro` (issue 20), and the six-wheeled SWhegPro3.
source "$(dirname "$0")/lib.sh"

expect_ok simulate --help
expect_true "simulate --help names the modes" grep -q "wheel, rhex or swheg" "$E2E_OUT"
expect_true "simulate --help names the terrains" grep -q "uneven\[:SEED\]" "$E2E_OUT"
expect_true "simulate --help states the SWhegPro bounds" grep -q "at most 60" "$E2E_OUT"

# Export: the six modules in SWheg mode on uneven ground, one self-contained MJCF.
expect_ok export mjcf --robot swhegpro --terrain uneven:3 -o "$E2E_TMP/pro.xml" --json
expect_json_keys file mode modules hubs rod_mm mass_kg rims servo terrain wheel_torque_limit_nm
expect_json 'd["modules"] == 6 and abs(d["mass_kg"]["total"] - 10.08) < 1e-12 and d["module_pitch_mm"] == 210 and d["track_mm"] == 330'
expect_json '[h["name"] for h in d["hubs"]] == ["RF", "RM", "RR", "LF", "LM", "LR"]'
expect_json '0 < d["rims"]["max_outline_deviation_mm"] <= 0.5 and abs(d["rims"]["outline_max_radius_mm"] - 130) < 1e-6'
expect_json 'd["terrain"]["kind"] == "uneven" and d["terrain"]["field"]["seed"] == 3 and d["terrain"]["field"]["points"] > 0'
expect_json 'd["files"] == [d["file"][:-4] + ".field.bin"]'
expect_true "MJCF written" grep -q '<mujoco model="swhegpro">' "$E2E_TMP/pro.xml"
expect_true "the field's elevations beside it, named by it" grep -q 'file="pro.field.bin"' "$E2E_TMP/pro.xml"
expect_true "elevation file written" test -s "$E2E_TMP/pro.field.bin"
expect_true "MJCF states the rim deviation" grep -q "Largest deviation of the capsule centrelines" "$E2E_TMP/pro.xml"
expect_ok export mjcf --robot swhegpro --mode wheel --modules 4 --terrain stair:300:120:3 --load-kg 12 -o "$E2E_TMP/pro4.xml" --json
expect_json 'd["modules"] == 4 and d["rod_mm"] == [100.0, 100.0] and abs(d["mass_kg"]["payload"] - 12) < 1e-12 and d["servo"]["kind"] == "velocity"'
expect_json 'len(d["terrain"]["risers"]["riser_x_mm"]) == 3'
expect_ok export mjcf --robot swhegpro --mode rhex --rod 120 -o "$E2E_TMP/pro5.xml"
expect_true "text output names the file and the mode" grep -q "pro5.xml: swhegpro, rhex mode" "$E2E_OUT"
# The six-wheeled SWhegPro3 of the paper's comparison.
expect_ok export mjcf --robot swhegpro3 --modules 6 -o "$E2E_TMP/p3six.xml" --json
expect_json 'd["mass_kg"]["modules"] == 6 and d["wheelbase_mm"] == 1020 and len(d["hubs"]) == 6'

# Bad input: exit 2, the flag named, stdout empty, no file left behind.
expect_exit 2 "--terrain" export mjcf --robot swhegpro --terrain hills -o "$E2E_TMP/bad.xml"
expect_exit 2 "--terrain" export mjcf --robot swhegpro --terrain stair:300:120:21 -o "$E2E_TMP/bad.xml"
expect_exit 2 "--terrain" export mjcf --robot swhegpro --terrain uneven:-3 -o "$E2E_TMP/bad.xml"
expect_exit 2 "--rod" export mjcf --robot swhegpro --rod 150 -o "$E2E_TMP/bad.xml"
expect_exit 2 "--rod" export mjcf --robot swhegpro --mode wheel --rod 110 -o "$E2E_TMP/bad.xml"
expect_exit 2 "--modules" export mjcf --robot swhegpro --modules 5 -o "$E2E_TMP/bad.xml"
expect_exit 2 "--load-kg" export mjcf --robot swhegpro --load-kg 101 -o "$E2E_TMP/bad.xml"
expect_exit 2 "--html" simulate --robot swhegpro --duration 1 --html "$E2E_TMP/pro.html"
[[ ! -e "$E2E_TMP/pro.html" ]] || _e2e_bad "simulate --robot swhegpro --html left a page behind"
expect_exit 2 "--mode" export mjcf --robot swhegpro --mode walk -o "$E2E_TMP/bad.xml"
expect_exit 2 "--extension" export mjcf --robot swhegpro --extension 30 -o "$E2E_TMP/bad.xml"
expect_exit 2 "--terrain" export mjcf --robot swhegpro3 --terrain flat -o "$E2E_TMP/bad.xml"
expect_exit 2 "--wheelbase" export mjcf --robot swhegpro3 --modules 6 --wheelbase 600 -o "$E2E_TMP/bad.xml"
expect_exit 2 "--terrain" export mjcf --robot swhegpro --terrain uneven:x -o "$E2E_TMP/bad.xml"
expect_exit 2 "--terrain" export mjcf --robot swhegpro --terrain stair:5:120:3 -o "$E2E_TMP/bad.xml"
# A rough field's MJCF names its elevations' file beside it: a regular file only, refused before work.
expect_exit 2 "-o" export mjcf --robot swhegpro --terrain uneven -o /dev/null
expect_ok export mjcf --robot swhegpro --terrain flat -o /dev/null --json
expect_true "no file left by a failed export" test ! -e "$E2E_TMP/bad.xml" -a ! -e "$E2E_TMP/bad.field.bin"

# Progress (issue 12): silent in a pipe, a bar on a terminal, the same stdout.
expect_progress simulate simulate --robot swhegpro --mode swheg --duration 1 --json
# Simulate: a short SWheg walk with a log that `smoothness` reads unchanged.
expect_ok simulate --robot swhegpro --mode swheg --duration 2 --log "$E2E_TMP/att.csv" --json
expect_json_keys status reason time_s smoothness speed power motors gait terrain mujoco settings log
expect_json 'd["status"] == "duration_reached" and d["mujoco"]["version"] == "2.2.2" and d["mujoco"]["warnings"] == 0'
expect_json 'len(d["motors"]) == 6 and all(set(m) >= {"mean_power_w", "rms_tracking_error_deg", "peak_abs_torque_nm"} for m in d["motors"])'
expect_json 'd["smoothness"]["yaw_reference"] == "trend" and d["smoothness"]["cycles"]["period_source"] == "gait_period"'
expect_json 'd["power"]["specific_resistance"] > 0 and d["settings"]["speed_m_s"] == 0.25 and "dynamics" in d["settings"]'
cp "$E2E_OUT" "$E2E_TMP/walk.json"
expect_true "log header" grep -q "^cost,yaw,pitch,roll$" "$E2E_TMP/att.csv"
cp "$E2E_TMP/att.csv" "$E2E_TMP/first.csv"
expect_ok simulate --robot swhegpro --mode swheg --duration 2 --log "$E2E_TMP/att.csv" --json
expect_true "same JSON bytes on every run" cmp -s "$E2E_OUT" "$E2E_TMP/walk.json"
expect_true "same log bytes on every run" cmp -s "$E2E_TMP/att.csv" "$E2E_TMP/first.csv"
expect_ok smoothness --log "$E2E_TMP/att.csv" --json
expect_json 'd["logged_cost_check"]["max_abs_error"] < 1e-9'
# The legged modes follow the tables `wheelleg gait` writes: the same phase offsets and speeds.
read -r period stance ts tf < <(python3 -c 'import json,sys; g=json.load(open(sys.argv[1]))["gait"]; print(g["period_s"], g["stance_s"], g["theta_s_deg"], g["theta_f_deg"])' "$E2E_TMP/walk.json")
expect_ok gait --gait tripod --mode swheg --period-s "$period" --stance-s "$stance" --theta-s-deg "$ts" --theta-f-deg "$tf" --json
expect_true "simulate's gait is the gait table's" python3 -c '
import json, sys
g = json.load(open(sys.argv[1]))["gait"]; t = json.load(open(sys.argv[2]))
assert g["phase_offsets_cycles"] == t["phase_offsets_cycles"], (g, t)
assert abs(g["stance_speed_deg_s"] - t["stance_speed_deg_s"]) < 1e-9 and abs(g["flight_speed_deg_s"] - t["flight_speed_deg_s"]) < 1e-9
' "$E2E_TMP/walk.json" "$E2E_OUT"
expect_ok gait --gait symmetric --modules 4 --mode rhex --period-s 1 --stance-s 0.55 --theta-s-deg -30 --theta-f-deg 30 --json
expect_json 'd["phase_offsets_cycles"] == {"RF": 0.0, "RR": 0.5, "LF": 0.0, "LR": 0.5} and d["modules"] == 4'
expect_ok simulate --robot swhegpro --mode wheel --terrain grass --duration 1
expect_true "text output has a status and the mode" grep -Eq "^duration_reached: .*wheel mode on grass" "$E2E_OUT"
expect_ok simulate --robot swhegpro --mode rhex --gait symmetric --terrain step:100 --duration 6 --json
expect_json 'd["status"] == "climbed" and d["steps_climbed"] == 1 and d["smoothness"] is not None'

# Bad input to simulate: exit 2 naming the flag, before anything is simulated or written.
expect_exit 2 "--speed" simulate --robot swhegpro --speed 3 --log "$E2E_TMP/bad.csv"
expect_exit 2 "--speed" simulate --robot swhegpro --mode rhex --speed 1.5
expect_exit 2 "--speed" simulate --robot swhegpro --speed nan
expect_exit 2 "--speed.*stall" simulate --robot swhegpro --speed 0.005
expect_exit 2 "--duration" simulate --robot swhegpro --duration 0.001
expect_exit 2 "--duration" simulate --robot swhegpro --duration 61
expect_exit 2 "--duration" simulate --robot swhegpro --terrain uneven --duration 40 --log "$E2E_TMP/bad.csv"
expect_exit 2 "--gait" simulate --robot swhegpro --mode wheel --gait tripod
expect_exit 2 "--gait" simulate --robot swhegpro --gait gallop
expect_exit 2 "--modules" simulate --robot swhegpro --modules 8
expect_exit 2 "--load-kg" simulate --robot swhegpro --load-kg -1
expect_exit 2 "--load-kg" simulate --robot swhegpro --load-kg inf
expect_exit 2 "--rod" simulate --robot swhegpro --rod 90
expect_exit 2 "--terrain" simulate --robot swhegpro --terrain step:2000
expect_exit 2 "--tread" simulate --robot swhegpro --tread 300
expect_exit 2 "--mode" simulate --robot swhegpro3 --tread 300 --riser 160 --mode rhex
expect_exit 2 "--tread" simulate --robot swhegpro3 --riser 160
expect_exit 2 "no-such-dir" simulate --robot swhegpro --duration 1 --log "$E2E_TMP/no-such-dir/x.csv"
expect_true "no log left by a failed run" test ! -e "$E2E_TMP/bad.csv"

finish
