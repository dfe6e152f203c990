#!/usr/bin/env python3
"""Table-driven bad-input suite (issue 9).

Cases are generated, not written one by one:
  * from the built-in files by mutation: every number of both robot files and of every
    problem file's "parameters" is replaced by values of the wrong type or no double can
    hold ({} , {"value": {}}, "text", null, [], true, 1e999, NaN, -1e308, 1e308, a deleted
    key, ...), the rim design file and a synthetic IMU log likewise;
  * from the flag table by boundary values: the flags of every subcommand are read from
    its --help, and every numeric flag gets NaN, infinities, overflow, empty, padded,
    comma-decimal and hex text; every range flag and every file flag its own set;
  * plus every example of the issue text and the kill tests (SIGTERM/SIGINT mid-write).

Each case runs in a fresh empty folder with a fixed time bound and must:
  * exit 2 (invalid input) or 0 (answered; a JSON answer must parse with no NaN/null
    numbers standing for a non-finite result), never 1, never a signal;
  * on exit 2: print nothing on stdout and name the flag or "file: /pointer" on stderr,
    and leave no file or folder behind;
  * never leave a temporary file (".tmp.") or a staged folder (".stage.") behind.

Usage: run.py --wheelleg BIN --source SRC_DIR [--jobs N] [--timeout-scale F] [--list]
"""
import argparse
import concurrent.futures
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

DEFAULT_TIMEOUT_S = 120  # per case; a hang is what this catches, not slowness

# ---------------------------------------------------------------- helpers


class Case:
    def __init__(self, cid, args, expect="error", names=None, files=None, timeout=DEFAULT_TIMEOUT_S,
                 kill=None):
        self.id = cid
        self.args = args            # list of str/bytes (bytes for non-UTF-8 arguments)
        self.expect = expect        # "error" (exit 2), "ok" (exit 0) or "either"
        self.names = names or []    # regexes; on exit 2 stderr must match one of them
        self.files = files or {}    # name -> bytes, written into the case folder first
        self.timeout = timeout
        self.kill = kill            # (signal, seconds): send the signal after that long


def flag_pattern(flag):
    return re.escape(flag) + r"\b"


def file_pattern(name):
    # "<file>: /pointer" or "<file>: malformed JSON ..." or "<file>: line N" or another
    # message that starts with the file name.
    return re.escape(name) + r"(: /|: malformed JSON|: line \d+|: nesting|: |$)"


def dumps(doc):
    return json.dumps(doc, indent=2).encode()


def leaves(doc, ptr=""):
    """(pointer, value) of every scalar leaf, in document order."""
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from leaves(v, ptr + "/" + k.replace("~", "~0").replace("/", "~1"))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from leaves(v, ptr + "/" + str(i))
    else:
        yield ptr, doc


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def set_at(doc, ptr, value, delete=False):
    parts = [p.replace("~1", "/").replace("~0", "~") for p in ptr.split("/")[1:]]
    node = doc
    for p in parts[:-1]:
        node = node[int(p)] if isinstance(node, list) else node[p]
    last = parts[-1]
    key = int(last) if isinstance(node, list) else last
    if delete:
        del node[key]
    else:
        node[key] = value


RAW = object()  # marker: the mutation is raw JSON text, not a Python value

# Mutations of a number: (label, value or (RAW, text)). All are invalid for any number a
# file holds: wrong type, not a double (1e999, NaN, Infinity), or far outside every range.
NUMBER_MUTATIONS = [
    ("object", {}),
    ("value_object", {"value": {}}),
    ("value_no_assumption", {"value": 1}),
    ("string", "12"),
    ("null", None),
    ("array", []),
    ("bool", True),
    ("overflow", (RAW, "1e999")),
    ("nan", (RAW, "NaN")),
    ("infinity", (RAW, "-Infinity")),
    ("huge", 1e308),
    ("minus_huge", -1e308),
    ("deleted", "DELETE"),
]
# Problem parameters: the same without the values a parameter may legitimately accept
# (+-1e308 would be valid for an unbounded offset and start a long study).
TYPE_MUTATIONS = [m for m in NUMBER_MUTATIONS if m[0] not in ("huge", "minus_huge", "deleted")]


def mutate(doc, ptr, mutation):
    label, value = mutation
    d = json.loads(json.dumps(doc))
    if value == "DELETE":
        set_at(d, ptr, None, delete=True)
        return dumps(d)
    if isinstance(value, tuple) and value[0] is RAW:
        marker = "__BADINPUT_RAW__"
        set_at(d, ptr, marker)
        return dumps(d).replace(('"' + marker + '"').encode(), value[1].encode())
    set_at(d, ptr, value)
    return dumps(d)


# ---------------------------------------------------------------- the flag table

SUBCOMMANDS = [
    "stair", "specific-resistance", "max-load", "drive", "run", "reproduce", "smoothness", "gait",
    "wheelbase", "climb", "rod-length", "rod-table", "plan", "rim-angle", "rim optimize",
    "rim evaluate", "rim tradeoff", "export mjcf", "export outline", "simulate",
]

# A valid, cheap invocation of each subcommand; a flag under test is appended (the last
# occurrence wins in CLI11... so flags given here are replaced, not repeated).
BASE = {
    "stair": ["--tread", "300", "--riser", "120", "--json"],
    "specific-resistance": ["--power", "10", "--velocity", "0.5", "--mass", "5", "--json"],
    "max-load": ["--json"],
    "drive": ["--v", "0.3", "--omega", "0.1", "--json"],
    "run": ["stair_taxonomy", "--json"],
    "smoothness": ["--log", "log.csv", "--json"],
    "gait": ["--period-s", "1", "--stance-s", "0.5", "--theta-s-deg", "-30", "--theta-f-deg", "30", "--json"],
    "wheelbase": ["--tread", "300", "--riser", "160", "--json"],
    "climb": ["--tread", "300", "--riser", "160", "--json"],
    "rod-length": ["--tread", "300", "--riser", "160", "--json"],
    "rod-table": ["--tread", "250:300:25", "--riser", "120:160:20", "--no-climb"],
    "plan": ["--tread", "300", "--riser", "160", "--json"],
    "rim-angle": ["--rod", "115", "--json"],
    "rim optimize": ["--json"],
    "rim evaluate": ["--design", "design.json", "--json"],
    "rim tradeoff": ["--json"],
    "export mjcf": ["-o", "model.xml", "--json"],
    "export outline": ["--format", "svg", "-o", "outline.svg", "--json"],
    "simulate": ["--tread", "300", "--riser", "160", "--steps", "1", "--duration", "5", "--json"],
    "reproduce": ["--json"],
}
# Subcommands whose valid runs take long (seconds to minutes): only values that must be
# refused are tried on them.
EXPENSIVE = {"plan", "rim optimize", "rim tradeoff", "reproduce", "wheelbase", "simulate"}

BAD_NUMBER_TEXT = ["nan", "NaN", "inf", "-inf", "1e999", "abc", "", " 5", "5 ", "1,5", "--"]
EDGE_NUMBER_TEXT = ["1e308", "-1e308", "0", "-0", "-1", "1e-320", "0x1p3"]  # refused or answered
RANGE_TEXT = [" 250:300:25", "250:300:25 ", "nan:300:25", "250:inf:25", "250:300:0", "250:300:-1",
              "300:250:25", "250:300", "250:300:25:1", "250:300:1e-9", "1,5:300:25", "", "::", "abc",
              "1e999:2e999:1", "250 :300:25"]
INPUT_PATHS = ["missing.json", ".", "/dev/zero", "empty.json", "notjson.json", "array.json",
               b"\xff\xfe.json"]
OUTPUT_PATHS = ["nofolder/x.out", ".", "/dev/null", b"\xff.out", "existing_folder"]
OUTPUT_FOLDERS = ["/dev/null", b"\xff.out", "empty.json", "empty.json/sub"]  # --out: a folder, created if missing

RANGE_FLAGS = {("rod-table", "--tread"), ("rod-table", "--riser"), ("rim-angle", "--rod")}
INPUT_FLAGS = {"--robot", "--log", "--design", "--problem"}
OUTPUT_FLAGS = {"--csv", "-o", "--output", "--out", "--html"}


def parse_help(wheelleg, sub):
    out = subprocess.run([wheelleg] + sub.split() + ["--help"], capture_output=True, text=True,
                         timeout=60).stdout
    flags = []
    for line in out.splitlines():
        m = re.match(r"\s+(?:-\w,)?(--[a-z0-9-]+)(?:\s+([A-Z]{3,}\S*))?", line)
        if not m or m.group(1) in ("--help", "--version"):
            continue
        flags.append((m.group(1), m.group(2) or ""))
    return flags


def rotate(values, start, count):
    return [values[(start + k) % len(values)] for k in range(min(count, len(values)))]


def flag_cases(wheelleg):
    cases = []
    n_numeric = 0
    for sub in SUBCOMMANDS:
        base = BASE[sub]
        expensive = sub in EXPENSIVE
        for flag, kind in parse_help(wheelleg, sub):
            if flag == "--json" or not kind or kind.startswith("REQUIRED"):
                continue  # a switch
            key = "%s %s" % (sub, flag)
            name = [flag_pattern(flag)]
            numeric = kind.split(":")[0] in ("FLOAT", "INT", "UINT")
            if numeric:
                # A rotating share of the values per flag; over all flags every value is tried.
                n_numeric += 1
                for v in rotate(BAD_NUMBER_TEXT, n_numeric, 6):
                    cases.append(Case("flag %s=%r" % (key, v), sub.split() + strip_flag(base, flag) + [flag + "=" + v],
                                      "error", name))
                if not expensive:
                    # An edge value may be refused by a check across flags, naming another one.
                    for v in rotate(EDGE_NUMBER_TEXT, n_numeric, 4):
                        cases.append(Case("flag %s=%r" % (key, v), sub.split() + strip_flag(base, flag) + [flag + "=" + v],
                                          "either", [r"--[a-z]"]))
            elif (sub, flag) in RANGE_FLAGS:
                table = ["--table"] if sub == "rim-angle" else []
                for v in RANGE_TEXT:
                    cases.append(Case("range %s=%r" % (key, v),
                                      sub.split() + strip_flag(base, flag) + table + [flag + "=" + v] +
                                      (["-o", "t.csv"] if sub == "rod-table" else []),
                                      "error", name))
            elif flag == "--out":
                for v in OUTPUT_FOLDERS:
                    label = v.decode("latin-1") if isinstance(v, bytes) else v
                    names = name + ([file_pattern(v)] if isinstance(v, str) else [])
                    cases.append(Case("output %s=%r" % (key, label), sub.split() + strip_flag(base, flag) + [flag, v],
                                      "error", names))
            elif (sub, flag) in (("simulate", "--log"), ("simulate", "--html")):
                continue  # an output of an expensive command: its folder cases are run's and rod-table's
            elif flag in INPUT_FLAGS:
                for v in INPUT_PATHS:
                    label = v.decode("latin-1") if isinstance(v, bytes) else v
                    names = name + ([file_pattern(v)] if isinstance(v, str) else [])
                    cases.append(Case("input %s=%r" % (key, label), sub.split() + strip_flag(base, flag) + [flag, v],
                                      "error", names))
            elif flag in OUTPUT_FLAGS and not expensive:
                # Without --json (gait --json prints a summary instead of writing the table);
                # rim-angle writes files only as a table.
                obase = [b for b in strip_flag(base, flag) if b != "--json"]
                if sub == "rim-angle":
                    obase = ["--table", "--rod", "100:130:1"]
                for v in OUTPUT_PATHS:
                    label = v.decode("latin-1") if isinstance(v, bytes) else v
                    names = name + ([file_pattern(v)] if isinstance(v, str) else [])
                    cases.append(Case("output %s=%r" % (key, label), sub.split() + obase + [flag, v],
                                      "error", names))
            elif not expensive:
                # Other text flags (choices, names): junk must be refused.
                for v in ["", "no-such-choice", " friction"]:
                    cases.append(Case("text %s=%r" % (key, v), sub.split() + strip_flag(base, flag) + [flag + "=" + v],
                                      "error", name))
    return cases


def strip_flag(base, flag):
    """`base` without `flag` and its value."""
    out, skip = [], False
    for i, a in enumerate(base):
        if skip:
            skip = False
            continue
        if a == flag or (flag == "-o" and a == "--output") or (flag == "--output" and a == "-o"):
            skip = True
            continue
        out.append(a)
    return out


# ---------------------------------------------------------------- file mutations


def file_cases(src):
    cases = []
    robots = {"swhegpro": "data/robots/swhegpro.json", "swhegpro3": "data/robots/swhegpro3.json"}
    for rname, rel in robots.items():
        doc = json.load(open(os.path.join(src, rel)))
        nums = [(p, v) for p, v in leaves(doc) if is_number(v)]
        for i, (ptr, _) in enumerate(nums):
            for k in (i, i + 5):  # two mutations per number, rotating through the list
                m = NUMBER_MUTATIONS[k % len(NUMBER_MUTATIONS)]
                cases.append(Case("robot %s %s %s" % (rname, ptr, m[0]), ["max-load", "--robot", "R.json", "--json"],
                                  "error", [file_pattern("R.json")], files={"R.json": mutate(doc, ptr, m)}))
        for v in ["NaN", "Infinity", "inf", "", " swheg", "a/b", "x" * 65]:
            cases.append(Case("robot %s /name=%r" % (rname, v), ["max-load", "--robot", "R.json", "--json"],
                              "error", [file_pattern("R.json") + ".*/name|R.json: /name"],
                              files={"R.json": mutate(doc, "/name", ("s", v))}))
        raw = dumps(doc).replace(b'"name": "%s"' % rname.encode(), b'"name": "\xff\xfe"')
        cases.append(Case("robot %s /name non-UTF-8" % rname, ["max-load", "--robot", "R.json", "--json"],
                          "error", [file_pattern("R.json")], files={"R.json": raw}))
        # Deep nesting, in place of a number and as the whole file.
        deep = dumps(doc).replace(b'"schema"', b'"deep": ' + b"[" * 100000 + b"]" * 100000 + b', "schema"', 1)
        cases.append(Case("robot %s deep nesting" % rname, ["max-load", "--robot", "R.json", "--json"],
                          "error", [file_pattern("R.json")], files={"R.json": deep}))
    # Geometry the model cannot assemble: every length of the SWhegPro3 linkage scaled.
    doc = json.load(open(os.path.join(src, robots["swhegpro3"])))
    for key in ["r1_mm", "r2_mm", "L1_mm", "L2_mm", "L3_mm", "rod_base_length_mm", "l_mm"]:
        for scale in (0.01, 100):
            d = json.loads(json.dumps(doc))
            node = d["wheel_linkage"]
            v = node[key]["value"] if isinstance(node[key], dict) else node[key]
            node[key] = v * scale
            cases.append(Case("robot swhegpro3 /wheel_linkage/%s x%g" % (key, scale),
                              ["climb", "--tread", "300", "--riser", "160", "--robot", "R.json", "--json"],
                              "either", [file_pattern("R.json"), "--extension", "--robot"], files={"R.json": dumps(d)}))

    # Problem files: every number of "parameters", one type mutation each (rotating).
    pdir = os.path.join(src, "problems")
    for fn in sorted(os.listdir(pdir)):
        doc = json.load(open(os.path.join(pdir, fn)))
        nums = [(p, v) for p, v in leaves(doc.get("parameters", {}), "/parameters") if is_number(v)]
        for i, (ptr, _) in enumerate(nums):
            m = TYPE_MUTATIONS[i % len(TYPE_MUTATIONS)]
            cases.append(Case("problem %s %s %s" % (fn, ptr, m[0]), ["run", "P.json", "--out", "out"],
                              "error", [file_pattern("P.json")], files={"P.json": mutate(doc, ptr, m)}))
        for label, value in [("schema", "wheelleg.problem/2"), ("study", "no_such_study"), ("robot", "NaN"),
                             ("robot", "/dev/zero"), ("parameters", [])]:
            d = json.loads(json.dumps(doc))
            d[label] = value
            cases.append(Case("problem %s /%s=%r" % (fn, label, value), ["run", "P.json", "--out", "out"],
                              "error", [file_pattern("P.json")], files={"P.json": dumps(d)}))
    # Bounds of the work a problem asks for (the issue's examples and their kin).
    bounds = [
        ("swhegpro3_climb.json", "/parameters/ranges/A/step_mm", [1e-9, 1e-3, 1e9, 0, -1]),
        ("swhegpro3_climb.json", "/parameters/reading_step_mm", [1e-9, 1e9]),
        ("swhegpro3_max_step.json", "/parameters/landing_mm", [1e12, 1e300, 0, -5]),
        ("swhegpro3_max_step.json", "/parameters/scan_step_mm", [1e-9, 1e9]),
        ("swhegpro3_rod_length.json", "/parameters/type_range_step_mm", [1e-9, 1e9]),
        ("swhegpro3_sim.json", "/parameters/steps", [1000000000, 0, 1.5]),
        ("swhegpro3_sim.json", "/parameters/duration_s", [1e9, 0]),
        ("swhegpro3_wheelbase.json", "/parameters/step_mm", [1e-9, 1e9, 0]),
        ("swhegpro3_wheelbase.json", "/parameters/samples_per_cycle", [1000000000, 2 ** 40, 0]),
        ("swhegpro_rim.json", "/parameters/path_steps", [1000000000, 0]),
        ("swhegpro_rim.json", "/parameters/limits/max_radius_mm", [1e300]),
        ("swhegpro_rim_mapping.json", "/parameters/rod_step_mm", [1e-9, 1e9]),
        ("swhegpro_rim_mapping.json", "/parameters/hub_height_samples", [1000000000, 2 ** 40]),
    ]
    for fn, ptr, values in bounds:
        doc = json.load(open(os.path.join(pdir, fn)))
        try:
            set_at(json.loads(json.dumps(doc)), ptr, 0)
        except (KeyError, IndexError, TypeError):
            continue
        for v in values:
            cases.append(Case("problem bound %s %s=%r" % (fn, ptr, v), ["run", "P.json", "--out", "out"],
                              "error", [re.escape("P.json: " + ptr)], files={"P.json": mutate(doc, ptr, ("v", v))}))

    # Rim design files.
    design = {"centre_rod_mm": 55, "rod_base_x_mm": 98.4, "rod_base_y_mm": -21.5, "open_angle_deg": 17}
    for ptr, _ in leaves(design):
        for m in NUMBER_MUTATIONS:
            cases.append(Case("design %s %s" % (ptr, m[0]), ["rim", "evaluate", "--design", "D.json", "--json"],
                              "error", [file_pattern("D.json")], files={"D.json": mutate(design, ptr, m)}))
    for label, text in [("extra key", b'{"centre_rod_mm": 55, "rod_base_x_mm": 98.4, "rod_base_y_mm": -21.5, '
                                      b'"open_angle_deg": 17, "x": 1}'),
                        ("array", b"[]"), ("empty", b""), ("truncated", b'{"centre_rod_mm": 5'),
                        ("binary", bytes(range(256)))]:
        cases.append(Case("design %s" % label, ["rim", "evaluate", "--design", "D.json", "--json"], "error",
                          [file_pattern("D.json")], files={"D.json": text}))
    return cases


def imu_log(rows=400, fmt=lambda i, y, p, r: "%.6f,%.6f,%.6f,%.6f" % (1000 * (p * p + r * r), y, p, r)):
    lines = ["cost,yaw,pitch,roll"]
    for i in range(rows):
        y, p, r = 0.01 * math.sin(i / 7.0), 0.05 * math.sin(i / 11.0), 0.03 * math.cos(i / 13.0)
        lines.append(fmt(i, y, p, r))
    return ("\n".join(lines) + "\n").encode()


def imu_cases():
    good = imu_log().decode().split("\n")
    cases = []

    def with_row(row, text):
        lines = list(good)
        lines[row] = text
        return "\n".join(lines).encode()

    bad_rows = {
        "comma decimal": "0,5,0,01,0,05,0,03",
        "comma decimal in one cell": "1.0,0.01,0,05,0.03",
        "NaN": "1.0,0.01,NaN,0.03",
        "nan": "1.0,0.01,nan,0.03",
        "inf": "1.0,0.01,0.05,inf",
        "Infinity": "1.0,Infinity,0.05,0.03",
        "overflow": "1.0,0.01,1e999,0.03",
        "empty cell": "1.0,,0.05,0.03",
        "extra cell": "1.0,0.01,0.05,0.03,7",
        "missing cell": "1.0,0.01,0.05",
        "text": "1.0,0.01,abc,0.03",
        "leading space": "1.0,0.01, 0.05,0.03",
        "trailing space": "1.0,0.01,0.05 ,0.03",
        "hex": "1.0,0x1p-3,0.05,0.03",
        "semicolons": "1.0;0.01;0.05;0.03",
        "quoted": '1.0,"0.01",0.05,0.03',
    }
    for label, row in bad_rows.items():
        cases.append(Case("imu %s" % label, ["smoothness", "--log", "L.csv", "--json"], "error",
                          [re.escape("L.csv: line 101")], files={"L.csv": with_row(100, row)}))
    whole = {
        "empty file": b"",
        "header only": b"cost,yaw,pitch,roll\n",
        "no pitch column": imu_log().replace(b"cost,yaw,pitch,roll", b"cost,yaw,pich,roll"),
        "binary": bytes(range(256)) * 4,
        "BOM header": b"\xef\xbb\xbf" + imu_log().replace(b"cost,", b"", 1).replace(b"\n", b"\n", 1),
    }
    for label, data in whole.items():
        cases.append(Case("imu %s" % label, ["smoothness", "--log", "L.csv", "--json"], "error",
                          [file_pattern("L.csv")], files={"L.csv": data}))
    # Valid variants must still be answered.
    cases.append(Case("imu CRLF (valid)", ["smoothness", "--log", "L.csv", "--json"], "ok",
                      files={"L.csv": imu_log().replace(b"\n", b"\r\n")}))
    cases.append(Case("imu exponent form (valid)", ["smoothness", "--log", "L.csv", "--json"], "ok",
                      files={"L.csv": imu_log(fmt=lambda i, y, p, r: "%e,%e,%e,%e" % (1000 * (p * p + r * r), y, p, r))}))
    return cases


# ---------------------------------------------------------------- the issue's examples


def issue_cases():
    c = []
    add = lambda cid, args, expect="error", names=(), **kw: c.append(Case("issue " + cid, args, expect, list(names), **kw))
    add("wheelbase --max=1e5", ["wheelbase", "--tread", "300", "--riser", "160", "--max=1e5"], "error", [flag_pattern("--max")])
    add("wheelbase --tread=1e5", ["wheelbase", "--tread=1e5", "--riser", "160"], "error", [flag_pattern("--tread")])
    add("climb --tread=1e5", ["climb", "--tread=1e5", "--riser", "160", "--csv", "c.csv"], "error", [flag_pattern("--tread")])
    add("rod-table 1e8 cells", ["rod-table", "--tread", "1:10000:1", "--riser", "1:10000:1", "-o", "big.csv"],
        "error", ["--tread"])
    add("rod-table 1e8 cells --no-climb", ["rod-table", "--tread", "1:10000:1", "--riser", "1:10000:1", "-o", "big.csv",
                                           "--no-climb"], "error", ["--tread"])
    add("rim-angle --rod 100:130:1e-9", ["rim-angle", "--table", "--rod", "100:130:1e-9"], "error", [flag_pattern("--rod")])
    add("--tread= 5", ["stair", "--tread= 5", "--riser", "100"], "error", [flag_pattern("--tread")])
    add("leading-space range", ["rod-table", "--tread", " 250:300:25", "--riser", "120:160:20", "--no-climb"],
        "error", [flag_pattern("--tread")])
    add("non-UTF-8 output name", ["rod-table", "--tread", "250:300:25", "--riser", "120:160:20", "--no-climb", "-o",
                                  b"\xff\xfe.csv"], "error", ["-o|--output|argument"])
    add("run BAD.json --out out", ["run", "P.json", "--out", "out"], "error", [file_pattern("P.json")],
        files={"P.json": b'{"schema": "wheelleg.problem/1", "study": "stair_taxonomy", "parameters": {"stairs": {}}}'})
    add("reproduce --out into a file", ["reproduce", "--out", "afile"], "error", ["afile"], files={"afile": b"x"})
    add("robot body_width_mm {}", ["max-load", "--robot", "R.json"], "error", [re.escape("R.json: /specifications/body_width_mm")],
        files={"R.json": None})  # filled in by main() from the built-in file
    add("robot Infinity", ["max-load", "--robot", "R.json"], "error", [file_pattern("R.json")], files={"R.json": None})
    return c


# ---------------------------------------------------------------- running


def run_case(case, wheelleg, scale):
    work = tempfile.mkdtemp(prefix="badinput-")
    try:
        for name, data in case.files.items():
            with open(os.path.join(work, name), "wb") as f:
                f.write(data)
        os.mkdir(os.path.join(work, "existing_folder"))
        before = snapshot(work)
        argv = [os.fsencode(wheelleg)] + [a if isinstance(a, bytes) else a.encode() for a in case.args]
        t0 = time.monotonic()
        timeout = case.timeout * scale
        proc = subprocess.Popen(argv, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                stdin=subprocess.DEVNULL)
        try:
            if case.kill:
                try:
                    out, err = proc.communicate(timeout=case.kill[1] * scale)
                except subprocess.TimeoutExpired:
                    proc.send_signal(case.kill[0])
                    out, err = proc.communicate(timeout=timeout)
            else:
                out, err = proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.communicate()
            return "no answer within %.0f s" % timeout
        rc = proc.returncode
        after = snapshot(work)
        created = sorted(after - before)
        stray = [p for p in created if ".tmp." in p or ".stage." in p]
        err_text = err.decode("utf-8", "replace")
        if case.kill:
            if stray:
                return "signal %d left %s" % (case.kill[0], stray)
            if rc not in (0, -case.kill[0], 128 + case.kill[0]):
                return "exit %d after signal %d: %s" % (rc, case.kill[0], err_text[:300])
            if rc != 0 and created:
                return "killed run left %s" % created
            return None
        if rc < 0:
            return "died of signal %d: %s" % (-rc, err_text[-600:])
        if rc not in (0, 2):
            return "exit %d: %s" % (rc, err_text[:400])
        if stray:
            return "left temporary paths %s" % stray
        if rc == 2:
            if case.expect == "ok":
                return "exit 2 on valid input: %s" % err_text[:300]
            if out:
                return "stdout not empty on error: %r" % out[:200]
            if created:
                return "error left %s behind" % created
            if case.names and not any(re.search(p, err_text) for p in case.names):
                return "stderr names neither %s: %s" % (" nor ".join(case.names), err_text[:300])
            return None
        # rc == 0
        if case.expect == "error":
            return "accepted (exit 0) but must be refused; stdout %r" % out[:200]
        if b"--json" in [a if isinstance(a, bytes) else a.encode() for a in case.args]:
            try:
                json.loads(out.decode("utf-8"), parse_constant=lambda s: (_ for _ in ()).throw(ValueError(s)))
            except (ValueError, UnicodeDecodeError) as e:
                return "exit 0 but stdout is not one JSON document (%s): %r" % (e, out[:200])
        return None
    finally:
        shutil.rmtree(work, ignore_errors=True)


def snapshot(root):
    found = set()
    for dirpath, dirnames, filenames in os.walk(root):
        for n in dirnames + filenames:
            found.add(os.path.relpath(os.path.join(dirpath, n), root))
    return found


def kill_cases():
    cases = []
    big = ["rod-table", "--tread", "1:1000:1", "--riser", "1:1000:1", "--no-climb", "-o", "big.csv"]
    for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
        cases.append(Case("kill rod-table -o mid-write by %s" % signal.Signals(sig).name, big, "either", kill=(sig, 1.0)))
    cases.append(Case("kill run --out mid-study by SIGTERM", ["run", "swhegpro3_wheelbase", "--out", "out"], "either",
                      kill=(signal.SIGTERM, 1.0)))
    cases.append(Case("kill reproduce mid-run by SIGINT", ["reproduce", "--out", "rep"], "either",
                      kill=(signal.SIGINT, 2.0)))
    return cases


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--wheelleg", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout-scale", type=float, default=float(os.environ.get("BADINPUT_TIMEOUT_SCALE", "1")))
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--filter", default="")
    a = ap.parse_args()
    a.wheelleg = os.path.abspath(a.wheelleg)

    robot3 = json.load(open(os.path.join(a.source, "data/robots/swhegpro3.json")))
    robot = json.load(open(os.path.join(a.source, "data/robots/swhegpro.json")))
    cases = issue_cases()
    for c in cases:  # the two issue cases built from the robot file
        if c.id.endswith("body_width_mm {}"):
            c.files["R.json"] = mutate(robot, "/specifications/body_width_mm", ("o", {}))
        elif c.id.endswith("robot Infinity"):
            c.files["R.json"] = mutate(robot3, "/specifications/body_width_mm", ("i", (RAW, "Infinity")))
    cases += kill_cases() + file_cases(a.source) + imu_cases() + flag_cases(a.wheelleg)
    log = imu_log()
    design = b'{"centre_rod_mm": 55, "rod_base_x_mm": 98.4, "rod_base_y_mm": -21.5, "open_angle_deg": 17}'
    for c in cases:  # inputs the base invocations and the path cases refer to
        c.files.setdefault("log.csv", log)
        c.files.setdefault("design.json", design)
        c.files.setdefault("empty.json", b"")
        c.files.setdefault("notjson.json", b"{robot")
        c.files.setdefault("array.json", b"[1, 2]")
    cases = [c for c in cases if a.filter in c.id]
    ids = [c.id for c in cases]
    dup = {i for i in ids if ids.count(i) > 1}
    if dup:
        print("duplicate case ids: %s" % sorted(dup)[:5])
        return 1
    if a.list:
        for c in cases:
            print(c.id)
        print("%d cases" % len(cases))
        return 0
    t0 = time.monotonic()
    failures = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        futures = {ex.submit(run_case, c, a.wheelleg, a.timeout_scale): c for c in cases}
        for f in concurrent.futures.as_completed(futures):
            why = f.result()
            if why:
                failures.append((futures[f].id, why))
    for cid, why in sorted(failures):
        print("FAIL: %s: %s" % (cid, why))
    print("%d passed, %d failed (%d cases, %.0f s)" % (
        len(cases) - len(failures), len(failures), len(cases), time.monotonic() - t0))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
