#!/usr/bin/env bash
# End-to-end tests of `wheelleg rim-angle` and `wheelleg rim optimize|evaluate|tradeoff`.
source "$(dirname "$0")/lib.sh"

for sub in rim-angle rim; do expect_ok "$sub" --help; done

# rim-angle: forward, inverse, stroke status, errors
expect_ok rim-angle --rod 100 --json
expect_json_keys rod_mm joint_mm theta_trans_deg status
expect_json 'abs(d["theta_trans_deg"]) < 1e-9 and d["status"] == "ok"'
expect_json 'abs(math.hypot(*d["joint_mm"]) - 55) < 1e-9 and abs(math.hypot(d["joint_mm"][0]-98.4, d["joint_mm"][1]+21.5) - 100) < 1e-9'
expect_ok rim-angle --rod 150 --json
expect_json 'd["status"] == "outside_stroke" and d["theta_trans_deg"] > 36'
expect_ok rim-angle --rod 115
expect_true "text names the angle" grep -q "theta_trans" "$E2E_OUT"
expect_ok rim-angle --angle 20 --json
expect_json 'abs(d["theta_trans_deg"] - 20) < 1e-12 and 100 < d["rod_mm"] < 130'
expect_exit 2 "--rod" rim-angle --rod 20
expect_exit 2 "--rod" rim-angle --rod 200 --json
expect_exit 2 "--rod" rim-angle --rod abc
expect_exit 2 "--angle" rim-angle --angle 175
expect_exit 2 "--rod" rim-angle --rod 100 --angle 5
expect_exit 2 "--robot|rim_transform" rim-angle --robot swhegpro3 --rod 100

# rim-angle --table, every format, -o with the CSV sidecar
expect_ok rim-angle --table --rod 100:130:0.5 --format csv
expect_true "csv has 61 rows + header" test "$(wc -l < "$E2E_OUT")" -eq 62
for f in json c-header ros2-yaml; do expect_ok rim-angle --table --rod 100:130:1 --format "$f"; done
expect_ok rim-angle --table --rod 100:130:1 --format csv -o "$E2E_TMP/rim.csv"
expect_true "stdout empty with -o" test ! -s "$E2E_OUT"
expect_true "csv written" test -s "$E2E_TMP/rim.csv"
expect_true "sidecar written" python3 -c "import json,sys; m=json.load(open('$E2E_TMP/rim.csv.meta.json')); assert m['row_count']==31" 
expect_exit 2 "--rod" rim-angle --table --rod 130:100:1 --format csv
expect_exit 2 "--rod" rim-angle --table --rod 10:130:1 --format csv
expect_exit 2 "--format" rim-angle --table --rod 100:130:1 --format xml
expect_exit 2 "" rim-angle --table --rod 100:130:1 --format csv -o "$E2E_TMP/no/such/dir/x.csv"

# rim optimize
expect_ok rim optimize --json
expect_json_keys design objective_mm feasible constraints paper_design_evaluation solver
expect_json 'd["feasible"] and d["objective_mm"] >= d["paper_design_evaluation"]["objective_mm"]'
expect_json 'set(d["solver"]) >= {"algorithm","evaluations","status","starts"} and d["solver"]["status"] != "MAXEVAL_REACHED"'
expect_json 'all(set(c) >= {"name","value","limit","active"} for c in d["constraints"])'
expect_json 'set(d["design"]) == {"centre_rod_mm","rod_base_x_mm","rod_base_y_mm","open_angle_deg"}'
cp "$E2E_OUT" "$E2E_TMP/opt1.json"
expect_ok rim optimize --json
expect_true "same bytes every run" cmp -s "$E2E_OUT" "$E2E_TMP/opt1.json"
expect_ok rim optimize

# rim evaluate
echo '{"centre_rod_mm": 55, "rod_base_x_mm": 98.4, "rod_base_y_mm": -21.5, "open_angle_deg": 17}' > "$E2E_TMP/paper.json"
expect_ok rim evaluate --design "$E2E_TMP/paper.json" --json
expect_json 'd["feasible"] is True and abs(d["objective_mm"] - 257.65) < 0.01'
echo '{"centre_rod_mm": 55, "rod_base_x_mm": 98.4, "rod_base_y_mm": -21.5, "open_angle_deg": 45}' > "$E2E_TMP/wide.json"
expect_ok rim evaluate --design "$E2E_TMP/wide.json" --json
expect_json 'd["feasible"] is False and "leg_max_radius_mm" in d["violated"]'
echo '{"centre_rod_mm": 55, "rod_base_x_mm": 98.4, "open_angle_deg": 17}' > "$E2E_TMP/missing.json"
expect_exit 2 "missing.json: .*rod_base_y_mm" rim evaluate --design "$E2E_TMP/missing.json"
echo '{"centre_rod_mm": 55, "rod_base_x_mm": 98.4, "rod_base_y_mm": -21.5, "open_angle_deg": 17, "x": 1}' > "$E2E_TMP/extra.json"
expect_exit 2 "extra.json: .*x" rim evaluate --design "$E2E_TMP/extra.json"
echo '{"centre_rod_mm": 250, "rod_base_x_mm": 98.4, "rod_base_y_mm": -21.5, "open_angle_deg": 17}' > "$E2E_TMP/long.json"
expect_exit 2 "long.json: /centre_rod_mm" rim evaluate --design "$E2E_TMP/long.json" --json
expect_exit 2 "--design" rim evaluate

# bounds with lower > upper
python3 - "$(dirname "$0")/../../problems/swhegpro_rim.json" "$E2E_TMP/badbounds.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["parameters"]["bounds"]["centre_rod_mm"] = [80, 30]
json.dump(d, open(sys.argv[2], "w"))
PY
expect_exit 2 "badbounds.json: /parameters/bounds/centre_rod_mm" rim optimize --problem "$E2E_TMP/badbounds.json"

# rim tradeoff
expect_progress "rim tradeoff" rim tradeoff --json
expect_ok rim tradeoff --json --csv "$E2E_TMP/tradeoff.csv"
expect_json 'len(d["points"]) == 5 and d["points"][0]["max_radius_limit_mm"] == 110 and d["points"][-1]["max_radius_limit_mm"] == 150'
expect_true "tradeoff csv written" test "$(wc -l < "$E2E_TMP/tradeoff.csv")" -eq 6

# studies
expect_ok run swhegpro_rim_mapping --json
expect_json 'any(c["id"] == "rim.mapping.linear_max_dev" for c in d["claims"])'
expect_ok run swhegpro_rim --json
expect_json 'any(c["id"] == "rim.optimum.feasible" and c["pass"] for c in d["claims"])'

# Bounds that overflow or fix a variable are invalid input, named by JSON path.
python3 - "$E2E_TMP" "$(dirname "$0")/../../problems/swhegpro_rim.json" <<'PY'
import json, sys
tmp, src = sys.argv[1], sys.argv[2]
d = json.load(open(src)); d["parameters"]["bounds"]["rod_base_x_mm"] = [-1e308, 1e308]
json.dump(d, open(f"{tmp}/huge_bounds.json", "w"))
d = json.load(open(src)); d["parameters"]["bounds"]["centre_rod_mm"] = [55, 55]
json.dump(d, open(f"{tmp}/equal_bounds.json", "w"))
PY
expect_exit 2 "huge_bounds.json: /parameters/bounds/rod_base_x_mm/0: expected a number in" rim optimize --problem "$E2E_TMP/huge_bounds.json"
expect_exit 2 "equal_bounds.json: /parameters/bounds/centre_rod_mm: expected \[lower, upper\] with lower < upper, got \[55, 55\]" run "$E2E_TMP/equal_bounds.json"

finish
