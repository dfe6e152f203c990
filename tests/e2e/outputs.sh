#!/usr/bin/env bash
# Output targets (issue 24, docs/formats.md "Output targets"): regular files are replaced
# atomically, /dev/null, FIFOs and /dev/stdout are written directly, symbolic links are
# followed, and every bad target is refused while the command line is parsed.
source "$(dirname "$0")/lib.sh"
cd "$E2E_TMP"

table=(rod-table --tread 250:300:25 --riser 120:160:20 --no-climb)
expect_ok "${table[@]}" -o ref.csv
expect_true "the reference table has its sidecar" test -s ref.csv.meta.json

# /dev/null: written directly, no sidecar beside it, the facts on stderr.
expect_ok "${table[@]}" -o /dev/null
expect_true "nothing on stdout with -o /dev/null" test ! -s "$E2E_OUT"
expect_true "the CSV facts go to stderr" grep -q "max_bilinear_error_mm = .*written to /dev/null" "$E2E_ERR"
expect_true "no /dev/null.meta.json" test ! -e /dev/null.meta.json
expect_ok climb --tread 300 --riser 160 --csv /dev/null --json
expect_json "d['csv'] == '/dev/null'"
expect_ok export outline --format svg -o /dev/null
expect_ok gait --period-s 1 --stance-s 0.6 --theta-s-deg -30 --theta-f-deg 30 -o /dev/null

# A FIFO: the reader gets exactly the bytes a regular file would hold; the FIFO stays a FIFO.
mkfifo table.fifo
cat table.fifo >from_fifo.csv &
reader=$!
expect_ok "${table[@]}" -o table.fifo
wait "$reader"
expect_true "a FIFO gets the table's bytes" cmp -s ref.csv from_fifo.csv
expect_true "the FIFO is still a FIFO" test -p table.fifo
expect_true "no temporary file beside the FIFO" bash -c '! ls -A . | grep -q "\.tmp\."'
mkfifo climb.fifo
cat climb.fifo >climb_fifo.csv &
reader=$!
expect_ok climb --tread 300 --riser 160 --csv climb.fifo
wait "$reader"
expect_ok climb --tread 300 --riser 160 --csv climb_ref.csv
expect_true "climb --csv into a FIFO" cmp -s climb_ref.csv climb_fifo.csv

# /dev/stdout: the same bytes as no -o, in a pipe and redirected into a file.
"$WHEELLEG" "${table[@]}" 2>/dev/null | cat >no_o.csv
"$WHEELLEG" "${table[@]}" -o /dev/stdout 2>/dev/null | cat >piped.csv
expect_true "-o /dev/stdout in a pipe is stdout" cmp -s no_o.csv piped.csv
"$WHEELLEG" "${table[@]}" -o /dev/stdout >redirected.csv 2>/dev/null
expect_true "-o /dev/stdout redirected to a file is that file" cmp -s no_o.csv redirected.csv
expect_true "the CSV rows on stdout are the file's rows" cmp -s ref.csv no_o.csv

# A symbolic link is followed: the file it names is replaced, the link stays.
mkdir real
echo old >real/t.csv
ln -s real/t.csv link.csv
expect_ok "${table[@]}" -o link.csv
expect_true "the link is still a link" test -L link.csv
expect_true "the linked file holds the table" cmp -s ref.csv real/t.csv

# Refused, before any work, naming the flag and the path; nothing is created.
mkdir folder
ln -s nowhere/x.csv dangling.csv
expect_exit 2 '^wheelleg: --output: folder: is a folder' "${table[@]}" -o folder
expect_exit 2 '^wheelleg: --output: nofolder/t.csv: folder nofolder does not exist' "${table[@]}" -o nofolder/t.csv
expect_exit 2 '^wheelleg: --csv: dangling.csv: a symbolic link to a path that does not exist' climb --tread 300 --riser 160 --csv dangling.csv
expect_exit 2 '^wheelleg: --log: nofolder/log.csv: folder nofolder does not exist' simulate --tread 300 --riser 160 --log nofolder/log.csv
expect_exit 2 'ref.csv: exists and is not a folder' run stair_taxonomy --out ref.csv
expect_exit 2 '^wheelleg: --out: /dev/null: exists and is not a folder .*mktemp -d' run stair_taxonomy --out /dev/null
mkdir sidecar.csv.meta.json
expect_exit 2 'sidecar.csv.meta.json: is a folder' "${table[@]}" -o sidecar.csv
expect_true "no file left by the refusals" test ! -e nofolder -a ! -e sidecar.csv
finish
