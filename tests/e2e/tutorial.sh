#!/usr/bin/env bash
# docs/tutorial.md runs as written: every "$ wheelleg ..." (and "$ python3 ...") line of its
# console blocks is run in order, in an empty folder, after writing the files of its
# ```json FILENAME blocks; each must exit 0.
source "$(dirname "$0")/lib.sh"
DOC="$(cd "$(dirname "$0")/../.." && pwd)/docs/tutorial.md"
W="$E2E_TMP/work"
mkdir -p "$W"
cd "$W"
commands=0
# Files first (the tutorial writes them before the commands that read them).
python3 - "$DOC" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
for name, body in re.findall(r"```json (\S+)\n(.*?)```", text, re.S):
    open(name, "w").write(body)
PY
while IFS= read -r line; do
  cmd=${line#\$ }
  commands=$((commands + 1))
  if [[ $cmd == wheelleg\ * ]]; then
    read -ra words <<<"${cmd#wheelleg }"
    expect_ok "${words[@]}"
  else
    if bash -c "$cmd" >"$E2E_OUT" 2>"$E2E_ERR"; then _e2e_ok; else _e2e_bad "tutorial command failed: $cmd: $(head -c 300 "$E2E_ERR")"; fi
  fi
done < <(awk '/^```console/{c=1; next} /^```/{c=0} c && /^\$ /' "$DOC")
expect_true "the tutorial has commands ($commands)" test "$commands" -ge 8
expect_true "run wrote my_result/result.json" test -f my_result/result.json
expect_true "the user's problem has no paper verdicts" python3 -c "
import json; r = json.load(open('my_result/result.json')); assert r['compared_with_paper'] is False and r['claims'] == []"
expect_true "the firmware header compiles as C99" cc -std=c99 -Wall -Wextra -Werror -fsyntax-only -x c stairs.h
finish
