#!/usr/bin/env bash
# Messages a new user meets (issue 10) and the bounds of every flag-driven loop (issue 9):
# each names the subcommand or flag and says what was expected, exit 2, stdout empty.
source "$(dirname "$0")/lib.sh"
cd "$E2E_TMP"

# Unknown names, with the closest valid one.
expect_exit 2 'unknown subcommand "frobnicate"' frobnicate
expect_exit 2 'did you mean "wheelbase"' wheelbas --tread 300 --riser 160
expect_exit 2 'unknown option -v; did you mean --version' -v
expect_exit 2 'unknown option --tred; did you mean --tread' wheelbase --tred 300 --riser 160
expect_exit 2 'a subcommand is required \(one of .*stair' 
expect_exit 2 'rim: a subcommand is required \(one of optimize, evaluate, tradeoff' rim
# CLI11's own messages replaced.
expect_exit 2 '^wheelleg: --tread: given twice \(300, then 200\); give it once' stair --tread 300 --tread 200 --riser 160
expect_exit 2 '^wheelleg: --riser: required; expected Riser' stair --tread 300
expect_exit 2 '^wheelleg: --riser: missing value; expected Riser' stair --tread 300 --riser
expect_exit 2 '^wheelleg: --steps: expected a whole number from 1 to 1000, got 2.5' climb --tread 300 --riser 160 --steps 2.5
expect_exit 2 'unexpected argument "300"' stair 300
expect_exit 2 '^wheelleg: --format: expected one of \{csv,json,c-header,ros2-yaml\}, got "xml"' rim-angle --table --rod 100:130:1 --format xml
expect_exit 2 '^wheelleg: --contact: expected one of \{friction,rigid\}, got "rigd"; did you mean rigid' climb --tread 300 --riser 160 --contact rigd
# Values with nothing after '=' or with spaces are refused, not read as something else.
expect_exit 2 "^wheelleg: --tread: empty value after '='" stair --tread= 5 --riser 160
expect_exit 2 '^wheelleg: --tread: " 240:300:20" has a leading or trailing space' rod-table --tread " 240:300:20" --riser 80:160:20 --no-climb
expect_exit 2 '^wheelleg: --tread: " 300" has a leading or trailing space; expected Tread' stair --tread " 300" --riser 160
# Ranges must land on HI; the nearest ranges that do are offered.
expect_exit 2 '240:450:8 does not land on HI = 450 \(the last point would be 448\); nearest ranges that do: 240:448:8 or 240:456:8' rod-table --tread 240:450:8 --riser 80:160:20 --no-climb
expect_ok rod-table --tread 240:448:8 --riser 80:160:20 --no-climb -o t.csv
expect_true "rod-table's last tread is HI" grep -qE '^448(\.0+)?,' t.csv
expect_exit 2 '--rod: 100:130:0.7 does not land on HI' rim-angle --table --rod 100:130:0.7
# Help: choices and limits are shown.
expect_ok rod-table --help
expect_true "rod-table --format help lists the choices" grep -q 'csv,json,c-header,ros2-yaml' "$E2E_OUT"
expect_true "rod-table help states the cell limit" grep -q '1e8 cells' "$E2E_OUT"
# The valid extension range is one fact: rod-length, climb, wheelbase and their --help.
expect_ok rod-length --tread 300 --riser 160
range=$(grep -oE 'valid extension \[[^]]*\] mm' "$E2E_OUT" | sed 's/valid extension //')
expect_true "rod-length states the valid extension range" test -n "$range"
for cmd in climb wheelbase rod-length; do
  expect_ok $cmd --help
  expect_true "$cmd --help shows the valid extension $range" grep -qF "swhegpro3: $range" "$E2E_OUT"
done
expect_exit 2 "^wheelleg: --extension: .*valid extension range $(printf '%s' "$range" | sed 's/[][]/\\&/g')" climb --tread 300 --riser 160 --extension 1000
expect_exit 2 "^wheelleg: --extension: .*valid extension range" wheelbase --tread 300 --riser 160 --extension -5
# Fewer than 50 sweep points with a user's step: a warning, not a refusal.
expect_ok wheelbase --tread 300 --riser 160 --min 450 --max 600 --step 5
expect_true "the coarse sweep warns" grep -q 'warning: --step: 5 mm gives 31 sweep points' "$E2E_ERR"
# Text output rounds to 0.001 mm / 0.01 deg; --full-precision and --json keep every digit.
expect_ok rod-length --tread 300 --riser 160
expect_true "rod-length text has at most 3 decimals in mm" bash -c "! grep -qE '[0-9]\.[0-9]{4,} mm' '$E2E_OUT'"
expect_ok rod-length --tread 300 --riser 160 --full-precision
expect_true "--full-precision prints more digits" grep -qE '[0-9]\.[0-9]{6,} mm' "$E2E_OUT"
expect_ok rim-angle --rod 115
expect_true "rim-angle text has at most 2 decimals in deg" bash -c "! grep -qE '[0-9]\.[0-9]{3,} deg' '$E2E_OUT'"

# Issue 9: every number from a flag inside a documented physical range, every loop bounded
# up front (exit 2 naming the limit, fast).
expect_exit 2 '^wheelleg: --max: expected a wheelbase in \(0, 3000\] mm, got 1e5' wheelbase --tread 300 --riser 160 --max=1e5
expect_exit 2 '^wheelleg: --tread: expected a stair tread in \[10, 2000\] mm, got 1e5' wheelbase --tread=1e5 --riser 160
expect_exit 2 '^wheelleg: --tread: expected a stair tread in \[10, 2000\] mm, got 1e5' climb --tread=1e5 --riser 160 --csv c.csv
expect_true "no CSV from a refused climb" test ! -e c.csv
expect_exit 2 '^wheelleg: --tread: 10:10009:1 has 1e\+04 points|--tread: every value must be at most 2000' rod-table --tread 10:10009:1 --riser 10:10009:1
expect_exit 2 'limit of 1e8' rod-table --tread 10:2000:0.01 --riser 10:1000:1 --no-climb
expect_exit 2 'climb verdicts are limited to 1000000 cells' rod-table --tread 100:1000:0.5 --riser 100:200:0.1
expect_exit 2 '^wheelleg: --rod: 100:130:1e-9 has .* points, more than the limit of 100000' rim-angle --table --rod 100:130:1e-9
expect_exit 2 'more than the limit of 20000' wheelbase --tread 300 --riser 160 --min 450 --max 2900 --step 0.01
expect_exit 2 '^wheelleg: --rate-hz: one period must hold between 2 and 1000000 samples' gait --gait tripod --mode swheg --period-s 100 --stance-s 60 --theta-s-deg -30 --theta-f-deg 30 --rate-hz 90000
expect_exit 2 '^wheelleg: --steps: expected a whole number from 1 to 1000' climb --tread 300 --riser 160 --steps 5000
expect_exit 2 '^wheelleg: --riser: expected a stair riser in \[10, 1000\] mm' rod-length --tread 300 --riser 5000
expect_exit 2 '^wheelleg: --mass: expected a mass in \[0.001, 10000\] kg' specific-resistance --power 30 --velocity 0.3 --mass 1e9
expect_exit 2 '^wheelleg: --angle: expected an angle in \[-360, 360\] deg' rim-angle --angle 1e9

# Problems: a listing, names that work anywhere, no paper verdicts for a user's own problem.
expect_ok problems
expect_true "problems lists swhegpro_energy on one line" grep -q '^swhegpro_energy ' "$E2E_OUT"
expect_ok problems --json
expect_json 'len(d["problems"]) >= 12 and all("name" in p and "compare_with_paper" in p for p in d["problems"])'
expect_ok run swhegpro3_wheelbase --json
expect_json 'd["compared_with_paper"] and len(d["claims"]) > 0'
expect_exit 2 'the built-in problem "swhegpro_energy" runs from any directory as `wheelleg run swhegpro_energy`' run problems/swhegpro_energy.json
cat >mine.json <<'EOF'
{
  "schema": "wheelleg.problem/1",
  "study": "stair_taxonomy",
  "description": "My stairs",
  "compare_with_paper": true,
  "parameters": {"stairs": [{"id": "home", "tread_mm": 280, "riser_mm": 170}]}
}
EOF
run run mine.json --json
if [[ $E2E_RC -eq 0 ]]; then
  expect_json 'not d["compared_with_paper"] and d["claims"] == [] and "not applicable" in d["paper_comparison"]'
else
  _e2e_bad "run mine.json failed: $(head -c 300 "$E2E_ERR")"
fi
finish
