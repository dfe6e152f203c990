#!/usr/bin/env bash
# ctest fixture `reproduce` (FIXTURES_SETUP): the one `wheelleg reproduce` run of a ctest
# invocation. Run from the source folder, like `make reproduce`, so the default SWheg logs
# folder (../shared/data/swheg-logs) resolves the same way. Writes OUT/ (results.json,
# report.md, report.html, figures/), OUT.stdout.json (the --json summary on stdout) and
# OUT.tty.txt (what it drew on stderr, a pseudo-terminal here, so that its progress bar can
# be checked at no extra cost). The report tests (tests/test_report.cpp, e2e/foundation.sh)
# read them.
set -euo pipefail
exe=$1 out=$2
rm -rf "$out" "$out.stdout.json" "$out.tty.txt"
python3 "$(dirname "$0")/pty_stderr.py" "$out.tty.txt" -- "$exe" reproduce --out "$out" --json >"$out.stdout.json"
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); assert d["summary"]["total"] > 0, d' "$out.stdout.json"
echo "reproduce fixture written to $out"
