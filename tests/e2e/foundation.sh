#!/usr/bin/env bash
# End-to-end tests of the foundation commands and the error contract.
source "$(dirname "$0")/lib.sh"

# --version and --help
expect_ok --version
expect_true "--version prints the version" grep -q "wheelleg 0" "$E2E_OUT"
for sub in stair specific-resistance max-load drive run reproduce; do
  expect_ok "$sub" --help
done

# stair
expect_ok stair --tread 300 --riser 120 --json
expect_json_keys tread_mm riser_mm slope_deg type
expect_json 'abs(d["slope_deg"] - 21.80) < 0.005 and d["type"] == "C"'
expect_ok stair --tread 300 --riser 120
expect_true "text output names the type" grep -q "type C" "$E2E_OUT"
expect_ok stair --tread 500 --riser 120 --json
expect_json 'd["type"] == "none"'

# specific-resistance
expect_ok specific-resistance --power 20.475 --velocity 0.332 --mass 10.08 --json
expect_json_keys specific_resistance
expect_json 'abs(d["specific_resistance"] - 0.623) < 0.002'

# max-load
expect_ok max-load --json
expect_json_keys max_load_kg
expect_json 'abs(d["max_load_kg"] - 26.6) < 0.1'
expect_ok max-load --robot swhegpro3 --json
expect_json 'd["robot"] == "swhegpro3"'

# drive
expect_ok drive --v 0.3 --omega 0 --json
expect_json_keys left_wheel_rad_s right_wheel_rad_s left_motor_rad_s right_motor_rad_s turning_radius_m
expect_json 'd["turning_radius_m"] is None and d["motion"] == "straight"'
expect_ok drive --v 0.3 --omega 0.5 --json
expect_json 'abs(d["turning_radius_m"] - 0.6) < 1e-12'

# run
expect_ok run stair_taxonomy --json
expect_json_keys problem result claims
expect_ok run "$(dirname "$0")/../../problems/swhegpro_energy.json" --out "$E2E_TMP/run"
expect_true "run --out writes result.json" test -s "$E2E_TMP/run/result.json"

# reproduce: checked in e2e/reproduce.sh, on the suite's one reproduce run (fixture).

# Error classes: exit 2, stdout empty, stderr names the flag / file and JSON path.
expect_exit 2 "subcommand" 
expect_exit 2 "bogus|not expected|subcommand" bogus
expect_exit 2 "--frobnicate" stair --tread 300 --riser 120 --frobnicate
expect_exit 2 "--riser" stair --tread 300
expect_exit 2 "--tread" stair --tread -3 --riser 120
expect_exit 2 "--tread" stair --tread abc --riser 120
expect_exit 2 "--tread" stair --tread nan --riser 120
expect_exit 2 "--tread" stair --tread inf --riser 120
expect_exit 2 "--velocity" specific-resistance --power 1 --velocity 0 --mass 1
expect_exit 2 "--omega" drive --v 0.1 --omega nan
expect_exit 2 "--robot" max-load --robot no-such-robot

# Robot files: malformed, ill-typed, unknown and missing keys, out-of-range values.
python3 - "$E2E_TMP" "$(dirname "$0")/../../data/robots/swhegpro.json" <<'PY'
import json, sys, copy
tmp, src = sys.argv[1], sys.argv[2]
base = json.load(open(src))
def write(name, doc):
    with open(f"{tmp}/{name}", "w") as f:
        f.write(doc if isinstance(doc, str) else json.dumps(doc))
write("malformed.json", "{ not json")
d = copy.deepcopy(base); d["specifications"]["rim_radius_mm"] = -3; write("negative.json", d)
d = copy.deepcopy(base); d["specifications"]["total_mass_kg"] = "heavy"; write("string.json", d)
d = copy.deepcopy(base); d["specifications"]["colour"] = 1; write("unknown.json", d)
d = copy.deepcopy(base); del d["drive_train"]["push_rod_force_n"]; write("missing.json", d)
d = copy.deepcopy(base); d["specifications"]["drive_motor_count"] = 2.5; write("nonint.json", d)
write("problem_bad.json", {"schema": "wheelleg.problem/1", "study": "no_such_study", "parameters": {}})
write("problem_param.json", {"schema": "wheelleg.problem/1", "study": "stair_taxonomy", "parameters": {"stairs": [{"id": "x", "tread_mm": 0, "riser_mm": 100}]}})
PY
expect_exit 2 "malformed.json: malformed JSON" max-load --robot "$E2E_TMP/malformed.json"
expect_exit 2 "negative.json: /specifications/rim_radius_mm: expected a positive number, got -3" max-load --robot "$E2E_TMP/negative.json"
expect_exit 2 "string.json: /specifications/total_mass_kg: expected a positive number" max-load --robot "$E2E_TMP/string.json"
expect_exit 2 "unknown.json: /specifications/colour: unknown key" max-load --robot "$E2E_TMP/unknown.json"
expect_exit 2 "missing.json: /drive_train: missing required key \"push_rod_force_n\"" max-load --robot "$E2E_TMP/missing.json"
expect_exit 2 "nonint.json: /specifications/drive_motor_count: expected an integer" max-load --robot "$E2E_TMP/nonint.json"
expect_exit 2 "problem_bad.json: /study: expected a known study type" run "$E2E_TMP/problem_bad.json"
expect_exit 2 "problem_param.json: /parameters/stairs/0/tread_mm: expected a stair tread in \[10, 2000\] mm \(at least 10 mm: .*spoke" run "$E2E_TMP/problem_param.json"
expect_exit 2 "no-such-problem" run no-such-problem

# A failed write leaves no file behind and reports the path.
touch "$E2E_TMP/plainfile"
expect_exit 2 "plainfile/sub" run stair_taxonomy --out "$E2E_TMP/plainfile/sub"
# reproduce refuses an impossible output folder before computing anything.
expect_exit 2 "plainfile/sub" reproduce --out "$E2E_TMP/plainfile/sub"
# Internal failure: exit 1, stdout empty, stderr says so.

WHEELLEG_FAULT_INJECT=internal "$WHEELLEG" stair --tread 300 --riser 120 --json >"$E2E_OUT" 2>"$E2E_ERR"; rc=$?
expect_true "internal failure exits 1" test "$rc" -eq 1
expect_true "internal failure leaves stdout empty" test ! -s "$E2E_OUT"
expect_true "internal failure is reported" grep -q "internal error" "$E2E_ERR"
finish
