#!/usr/bin/env bash
# End-to-end tests of design optimisation (issue 13): optimize, --pareto, --evaluate, --shard and
# merge (byte equality with the unsharded run), and the error contract.
source "$(dirname "$0")/lib.sh"
T=$E2E_TMP

# A cheap problem (the SWhegPro rim: no stairs) and a small SWhegPro3 population problem.
cat >"$T/rim.json" <<'JSON'
{"schema": "wheelleg.problem/1", "study": "design", "robot": "swhegpro",
 "parameters": {
  "variables": [{"pointer": "/rim_transform/centre_rod_mm", "lower": 30, "upper": 80, "unit": "mm"},
                {"pointer": "/rim_transform/open_rod_mm", "lower": 105, "upper": 130, "unit": "mm"}],
  "objective": {"metric": "rim_arc_mm", "sense": "maximize"},
  "constraints": [{"metric": "leg_max_radius_mm", "sense": "<=", "limit": 130}],
  "pareto": {"metric": "leg_max_radius_mm", "sense": "minimize", "from": 120, "to": 130},
  "rim": {"limits": {"min_clearance_mm": 1, "max_radius_mm": 130, "reach_band_mm": 2, "actuator_min_mm": 100,
                     "actuator_max_mm": 130, "transmission_min_deg": 40, "transmission_max_deg": 140,
                     "min_lever_arm_mm": 40}, "path_steps": 4},
  "solver": {"global_evaluations": 20, "local_evaluations": 10, "seeds": [1, 2, 3]}}}
JSON
cat >"$T/pop.json" <<'JSON'
{"schema": "wheelleg.problem/1", "study": "design", "robot": "swhegpro3",
 "parameters": {
  "variables": [{"pointer": "/specifications/hip_to_hip_mm", "lower": 430, "upper": 600, "unit": "mm"}],
  "population": {"file": "data/stairs/paper_stairs.json", "population": "five"},
  "objective": {"metric": "mean_rmse_mm", "sense": "minimize"},
  "solver": {"global_evaluations": 2, "local_evaluations": 2, "population_size": 2}}}
JSON

expect_ok optimize --help
# Progress (issue 12): silent in a pipe, a bar on a terminal, the same stdout.
expect_progress optimize optimize "$T/rim.json" --json
expect_progress evaluate optimize "$T/pop.json" --evaluate --json
expect_ok optimize "$T/rim.json" --json --out "$T/one"
expect_json_keys mode problem solver feasible variables optimum paper_design history
expect_json 'd["solver"]["evaluations"] == 90 and set(d["solver"]["starts"][0]) >= {"global", "local", "converged", "seed"}'
expect_json 'd["solver"]["starts"][0]["global"]["status"] == "MAXEVAL_REACHED" and d["solver"]["starts"][0]["global"]["algorithm"] == "GN_ISRES"'
expect_json 'd["optimum"]["metrics"]["leg_max_radius_mm"] <= 130 + 1e-6 and "rim_arc_mm" in d["paper_design"]["metrics"]'
expect_true "design.json written" test -s "$T/one/design.json"
expect_true "no pareto files without a front" test ! -e "$T/one/pareto.csv"

# --pareto: CSV and SVG with the paper marked; sharded in any split, merged to the same bytes.
expect_ok optimize "$T/rim.json" --pareto 3 --out "$T/full" --threads 1
expect_true "pareto.csv has 3 points" test "$(tail -n +2 "$T/full/pareto.csv" | wc -l)" -eq 3
expect_true "pareto.svg is an SVG" grep -q "<svg" "$T/full/pareto.svg"
expect_true "paper design marked" grep -q "^paper," "$T/full/pareto_marks.csv"
for k in 1 2 3 4 5; do expect_ok optimize "$T/rim.json" --pareto 3 --shard "$k/5" --out "$T/parts"; done
expect_true "five partials" test "$(ls "$T/parts" | wc -l)" -eq 5
expect_ok merge "$T/parts" --out "$T/merged" --json
expect_json 'd["mode"] == "optimize"'
for f in design.json pareto.csv pareto_marks.csv pareto.svg; do
  expect_true "merged $f equals the unsharded run" cmp -s "$T/full/$f" "$T/merged/$f"
done
# Partials spread over several folders merge the same way.
mkdir -p "$T/p1" "$T/p2"
cp "$T/parts"/partial-1-of-5.json "$T/parts"/partial-2-of-5.json "$T/p1/"
cp "$T/parts"/partial-3-of-5.json "$T/parts"/partial-4-of-5.json "$T/parts"/partial-5-of-5.json "$T/p2/"
expect_ok merge "$T/p1" "$T/p2" --out "$T/merged2"
expect_true "merged from two folders" cmp -s "$T/full/design.json" "$T/merged2/design.json"
expect_exit 2 "shard 3 of 5 is missing" merge "$T/p1" --out "$T/bad"
expect_true "failed merge writes nothing" test ! -e "$T/bad/design.json"
expect_exit 2 "also given by" merge "$T/parts" "$T/p1" --out "$T/bad"

# Population evaluation, sharded over stairs.
expect_ok optimize "$T/pop.json" --evaluate --out "$T/eval" --json
expect_json 'd["mode"] == "evaluate" and 0 <= d["metrics"]["climbable_fraction"] <= 1 and d["problem"]["population"]["stairs"] == 5'
expect_true "per-stair rows" test "$(tail -n +2 "$T/eval/per_stair.csv" | wc -l)" -eq 5
expect_ok optimize "$T/pop.json" --evaluate --shard 1/2 --out "$T/ep"
expect_ok optimize "$T/pop.json" --evaluate --shard 2/2 --out "$T/ep" --threads 1
expect_ok merge "$T/ep" --out "$T/em"
for f in evaluation.json per_stair.csv; do
  expect_true "merged $f equals the unsharded evaluation" cmp -s "$T/eval/$f" "$T/em/$f"
done
expect_ok optimize "$T/pop.json" --json
expect_json 'd["solver"]["converged"] == False and d["solver"]["status"] == "MAXEVAL_REACHED"'

# Error contract: exit 2, stdout empty, stderr names the flag or file and pointer.
expect_exit 2 "--shard" optimize "$T/rim.json" --shard 0/3 --out "$T/x"
expect_exit 2 "--shard" optimize "$T/rim.json" --shard 2/3
expect_exit 2 "--pareto" optimize "$T/pop.json" --pareto 3
expect_exit 2 "--threads" optimize "$T/rim.json" --threads 0
python3 - "$T/pop.json" "$T/bad_pointer.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); d["parameters"]["variables"][0]["pointer"] = "/specifications/nope_mm"
json.dump(d, open(sys.argv[2], "w"))
PY
expect_exit 2 "bad_pointer.json: /parameters/variables/0/pointer" optimize "$T/bad_pointer.json"
python3 - "$T/pop.json" "$T/bad_pop.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); d["parameters"]["population"] = {"kind": "sampled", "seed": 1, "count": 2000000, "regions": []}
json.dump(d, open(sys.argv[2], "w"))
PY
expect_exit 2 "bad_pop.json: /parameters/population/count" optimize "$T/bad_pop.json"
expect_exit 2 "study" optimize swhegpro_rim
expect_exit 2 "no partial" merge "$T" --out "$T/y"
finish
