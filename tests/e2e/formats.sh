#!/usr/bin/env bash
# docs/formats.md documents every output: this runs each command that writes CSV or JSON,
# extracts the CSV column headers and the top-level JSON keys it writes, and fails for every
# one that docs/formats.md does not name in backticks (`name`).
source "$(dirname "$0")/lib.sh"
DOC="$(cd "$(dirname "$0")/../.." && pwd)/docs/formats.md"
[[ -f $DOC ]] || { echo "missing $DOC"; exit 1; }
T="$E2E_TMP/work"
mkdir -p "$T"
cd "$T"
pass() { _e2e_ok; }
fail() { _e2e_bad "$*"; }

documented() { grep -qF "\`$1\`" "$DOC"; }

# check_json LABEL CMD...: the top-level keys of the JSON object on stdout.
check_json() {
  local label=$1; shift
  local out
  if ! out=$("$@" 2>/dev/null); then fail "$label: command failed: $*"; return; fi
  local keys
  keys=$(printf '%s' "$out" | python3 -c 'import json,sys; print("\n".join(json.load(sys.stdin).keys()))') ||
    { fail "$label: stdout is not one JSON object"; return; }
  local k missing=""
  for k in $keys; do documented "$k" || missing+=" $k"; done
  if [[ -z $missing ]]; then pass "$label: every top-level key documented"; else fail "$label: undocumented keys:$missing"; fi
}

# check_json_file LABEL FILE
check_json_file() {
  local label=$1 file=$2
  [[ -f $file ]] || { fail "$label: $file not written"; return; }
  check_json "$label" cat "$file"
}

# check_csv LABEL FILE: the header row's columns (comment lines starting with # skipped).
check_csv() {
  local label=$1 file=$2
  [[ -f $file ]] || { fail "$label: $file not written"; return; }
  local header
  header=$(grep -v '^#' "$file" | head -1 | tr -d '\r')
  [[ -n $header ]] || { fail "$label: no header"; return; }
  local c missing=""
  IFS=',' read -ra cols <<<"$header"
  for c in "${cols[@]}"; do documented "$c" || missing+=" $c"; done
  if [[ -z $missing ]]; then pass "$label: every column documented (${#cols[@]})"; else fail "$label: undocumented columns:$missing"; fi
}

W=$WHEELLEG
check_json "stair --json" $W stair --tread 300 --riser 120 --json
check_json "specific-resistance --json" $W specific-resistance --power 30 --velocity 0.3 --mass 9 --json
check_json "max-load --json" $W max-load --json
check_json "drive --json" $W drive --v 0.3 --omega 0.5 --json
check_json "rod-length --json" $W rod-length --tread 300 --riser 160 --json
check_json "rod-length --objective clearance --json" $W rod-length --tread 300 --riser 160 --objective clearance --json
check_json "plan --json" $W plan --tread 300 --riser 120 --json  # (300 x 120: 0.6 s of CPU; 300 x 160 2.5 s)
check_json "wheelbase --json" $W wheelbase --tread 300 --riser 160 --json --csv sweep.csv
check_csv "wheelbase --csv" sweep.csv
check_json "climb --json" $W climb --tread 300 --riser 160 --wheelbase 510 --csv climb.csv --json
check_csv "climb --csv (with --wheelbase)" climb.csv
$W climb --tread 300 --riser 160 --contact rigid --csv climb_rigid.csv >/dev/null 2>&1
check_csv "climb --csv --contact rigid" climb_rigid.csv
$W rod-table --tread 280:300:10 --riser 120:160:20 -o rod.csv >/dev/null 2>&1
check_csv "rod-table csv" rod.csv
check_json_file "rod-table FILE.meta.json" rod.csv.meta.json
$W rod-table --tread 280:300:10 --riser 120:160:20 --no-climb -o rod_nc.csv >/dev/null 2>&1
check_csv "rod-table --no-climb csv" rod_nc.csv
check_json "rod-table --format json" $W rod-table --tread 280:300:10 --riser 120:160:20 --format json
check_json "rim-angle --json" $W rim-angle --rod 115 --json
$W rim-angle --table --rod 100:130:1 -o rim.csv >/dev/null 2>&1
check_csv "rim-angle --table csv" rim.csv
check_json "rim-angle --table --format json" $W rim-angle --table --rod 100:130:1 --format json
$W gait --gait tripod --mode swheg --period-s 1 --stance-s 0.6 --theta-s-deg -30 --theta-f-deg 30 -o gait.csv >/dev/null 2>&1
check_csv "gait csv" gait.csv
check_json "gait --json" $W gait --gait tripod --mode swheg --period-s 1 --stance-s 0.6 --theta-s-deg -30 --theta-f-deg 30 --json
check_json "rim optimize --json" $W rim optimize --json
check_json "rim tradeoff --json" $W rim tradeoff --json --csv tradeoff.csv
check_csv "rim tradeoff --csv" tradeoff.csv
cat >design.json <<'EOF'
{"centre_rod_mm": 60, "rod_base_x_mm": -5.8, "rod_base_y_mm": -94.83, "open_angle_deg": 60}
EOF
check_json "rim evaluate --json" $W rim evaluate --design design.json --json
printf 'yaw,pitch,roll\n' >log.csv
python3 -c 'import math
for i in range(600): print("0,%.6f,%.6f" % (0.05*math.sin(2*math.pi*i/50), 0.02*math.cos(2*math.pi*i/50)))' >>log.csv
check_json "smoothness --json" $W smoothness --log log.csv --slope-deg 25 --json
check_json "export mjcf --json" $W export mjcf -o robot.xml --json
check_json "export outline --json" $W export outline --format csv -o outline.csv --json
check_csv "export outline csv" outline.csv
check_json "simulate --json" $W simulate --tread 300 --riser 160 --steps 1 --duration 10 --log sim.csv --json
check_csv "simulate --log" sim.csv
# Replay pages (issue 23): the --json `html` object, the page's data keys and table columns.
check_replay_page() {
  local label=$1 page=$2
  [[ -f $page ]] || { fail "$label: $page not written"; return; }
  local missing
  missing=$(python3 - "$page" "$DOC" <<'PY'
import json, re, sys
html, doc = open(sys.argv[1]).read(), open(sys.argv[2]).read()
m = re.search(r'<script type="application/json" class="wl-data">(.*?)</script>', html, re.S)
d = json.loads(m.group(1))
names = list(d) + [k for k in ("scene2d", "scene3d") if k in d for k in d[k]]
for c in d["table"]["columns"]:
    names.append(re.sub(r"^pose_.+(_x_mm|_y_mm|_z_mm|_qw|_qx|_qy|_qz)$", r"pose_<body>\1", c["name"]))
print(" ".join(n for n in dict.fromkeys(names) if "`%s`" % n not in doc))
PY
)
  if [[ -z $missing ]]; then pass "$label: data keys and columns documented"; else fail "$label: undocumented:$missing"; fi
}
check_json "climb --html --json" $W climb --tread 300 --riser 160 --steps 1 --wheelbase 510 --html climb.html --json
check_replay_page "climb --html" climb.html
check_json "simulate --html --json" $W simulate --tread 300 --riser 160 --steps 1 --duration 3 --html sim.html --json
check_replay_page "simulate --html" sim.html
check_json "export outline --html --json" $W export outline --html stroke.html --json
check_replay_page "export outline --html (swhegpro3)" stroke.html
$W export outline --robot swhegpro --html sleg.html >/dev/null 2>&1
check_replay_page "export outline --html (swhegpro)" sleg.html
check_json "export mjcf --robot swhegpro --json" $W export mjcf --robot swhegpro --terrain uneven -o pro.xml --json
check_json "simulate --robot swhegpro --json" $W simulate --robot swhegpro --duration 1.5 --log pro_sim.csv --json
check_csv "simulate --robot swhegpro --log" pro_sim.csv
$W gait --gait symmetric --modules 4 --mode rhex --period-s 1 --stance-s 0.6 --theta-s-deg -30 --theta-f-deg 30 -o gait4.csv >/dev/null 2>&1
check_csv "gait --modules 4 csv" gait4.csv
check_json "problems --json" $W problems --json
check_json "run --json" $W run stair_taxonomy --json --out run_out
check_json_file "run DIR/result.json" run_out/result.json
# reproduce DIR/results.json: checked in e2e/reproduce.sh, on the suite's one reproduce run.
finish
