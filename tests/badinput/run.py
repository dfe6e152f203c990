#!/usr/bin/env python3
"""Table-driven bad-input suite (issues 9 and 24).

Cases are generated, not written one by one:
  * from the built-in files by mutation: every number of both robot files and of every
    problem file's "parameters" is replaced by values of the wrong type or no double can
    hold ({} , {"value": {}}, "text", null, [], true, 1e999, NaN, -1e308, 1e308, a deleted
    key, ...), the rim design file and a synthetic IMU log likewise;
  * from the flag table by boundary values: the flags of every subcommand are read from
    its --help, and every numeric flag gets NaN, infinities, overflow, empty, padded,
    comma-decimal and hex text; every range flag and every file flag its own set;
  * plus every example of the issue text and the kill tests (SIGTERM/SIGINT mid-write);
  * issue 24, by class (the case id starts with it):
      - "denormal": the smallest positive double, its negative and 0 for every numeric flag of
        every subcommand (the flags read from --help, so a new flag is covered at once), and
        as each number of every range flag: exit 0 or 2, never 1;
      - "late": every value of every built-in problem file replaced by one of the wrong type,
        and a table of deep semantic mistakes (an id no stair has, a stair beyond the bounds):
        exit 2 naming the file and pointer within 100 ms of CPU (user + sys of the child, from
        wait4, scaled with --timeout-scale), i.e. before any study starts;
      - "output": every output flag (type OUTPUT_FILE / OUTPUT_FOLDER in --help) with bad
        targets, refused before any work (CPU-bounded on expensive commands), and with /dev/null
        and a FIFO, which are written directly; a flag whose help says it writes a file but
        is not declared as an output flag is itself a failure;
      - "issue24": the measured cases of the issue.

Each case runs in a fresh empty folder with a fixed time bound and must:
  * exit 2 (invalid input) or 0 (answered; a JSON answer must parse with no NaN/null
    numbers standing for a non-finite result), never 1, never a signal;
  * on exit 2: print nothing on stdout and name the flag or "file: /pointer" on stderr,
    and leave no file or folder behind;
  * never leave a temporary file (".tmp.") or a staged folder (".stage.") behind;
  * with a CPU bound: answer within it (user + sys time of the child process).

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
import threading
import time

DEFAULT_TIMEOUT_S = 120  # per case; a hang is what this catches, not slowness

# ---------------------------------------------------------------- helpers


class Case:
    def __init__(self, cid, args, expect="error", names=None, files=None, timeout=DEFAULT_TIMEOUT_S,
                 kill=None, cpu=None, fifo=None, static_failure=None, complete=None):
        self.id = cid
        self.args = args            # list of str/bytes (bytes for non-UTF-8 arguments)
        self.expect = expect        # "error" (exit 2), "ok" (exit 0) or "either"
        self.names = names or []    # regexes; on exit 2 stderr must match one of them
        self.files = files or {}    # name -> bytes, written into the case folder first
        self.timeout = timeout
        self.kill = kill            # (signal, seconds): send the signal after that long
        self.cpu = cpu              # seconds of CPU (user + sys of the child) the answer may take
        self.fifo = fifo            # name of a FIFO to create in the case folder, read to EOF
        self.static_failure = static_failure  # a failure found while generating the cases
        self.complete = complete    # kill cases: (folder, created) -> True when created is a whole output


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
OUTPUT_PATHS = ["nofolder/x.out", ".", b"\xff.out", "existing_folder", "dangling.out", "empty.json/x.out"]
OUTPUT_FOLDERS = ["/dev/null", b"\xff.out", "empty.json", "empty.json/sub"]  # --out: a folder, created if missing

RANGE_FLAGS = {("rod-table", "--tread"), ("rod-table", "--riser"), ("rim-angle", "--rod")}
INPUT_FLAGS = {"--robot", "--log", "--design", "--problem"}
# Output flags are found by their type in --help (cli::add_output_file_option and
# add_output_folder_option); a flag whose help says it writes but has neither type fails.
OUTPUT_FILE_KIND, OUTPUT_FOLDER_KIND = "OUTPUT_FILE", "OUTPUT_FOLDER"
WRITES = re.compile(r"\b(write|writes|written)\b", re.I)
CPU_BOUND_S = 0.1  # issue 24: a malformed input fails within 100 ms of CPU
DENORMALS = ["5e-324", "-5e-324", "0"]


def parse_help(wheelleg, sub, descriptions=None):
    """(flag, type) of every option in `sub --help`; `descriptions`, when a dict, gets each
    flag's help text."""
    out = subprocess.run([wheelleg] + sub.split() + ["--help"], capture_output=True, text=True,
                         timeout=60).stdout
    flags = []
    current = None
    for line in out.splitlines():
        m = re.match(r"\s+(?:-\w,)?(--[a-z0-9-]+)(?:\s+([A-Z]{3,}\S*))?", line)
        if not m:
            if current and descriptions is not None and line.startswith(" " * 10):
                descriptions[current] = descriptions.get(current, "") + " " + line.strip()
            continue
        current = None
        if m.group(1) in ("--help", "--version"):
            continue
        current = m.group(1)
        if descriptions is not None:
            descriptions[current] = line[m.end():].strip()
        flags.append((m.group(1), m.group(2) or ""))
    return flags


def rotate(values, start, count):
    return [values[(start + k) % len(values)] for k in range(min(count, len(values)))]


# Flags that exclude one of the base invocation's: (subcommand, flag) -> the base to use.
ALT_BASE = {
    ("rim-angle", "--angle"): ["--json"],
    ("export outline", "--rod"): ["--robot", "swhegpro", "--format", "svg", "-o", "outline.svg", "--json"],
}
# Numbers inside the range flags, for the denormal class: each position in turn.
RANGE_DENORMAL = {
    ("rod-table", "--tread"): "250:300:25", ("rod-table", "--riser"): "120:160:20", ("rim-angle", "--rod"): "100:130:1",
    ("export mjcf", "--stair"): "300:160:1",
}


def denormal_cases(sub, flag, kind, base):
    """Issue 24: the smallest positive double, its negative and 0, never exit 1."""
    cases = []
    key = "%s %s" % (sub, flag)
    args = ALT_BASE.get((sub, flag), strip_flag(base, flag))
    if kind.split(":")[0] in ("FLOAT", "INT", "UINT"):
        for v in DENORMALS:
            cases.append(Case("denormal %s=%s" % (key, v), sub.split() + args + [flag + "=" + v], "either", [r"--[a-z]"]))
    elif (sub, flag) in RANGE_DENORMAL:
        parts = RANGE_DENORMAL[(sub, flag)].split(":")
        extra = (["--table"] if sub == "rim-angle" else []) + (["-o", "t.out"] if sub != "export mjcf" else [])
        for i in range(len(parts)):
            for v in DENORMALS:
                text = ":".join(parts[:i] + [v] + parts[i + 1:])
                cases.append(Case("denormal %s=%s" % (key, text), sub.split() + args + extra + [flag + "=" + text],
                                  "either", [r"--[a-z]"]))
    return cases


def flag_cases(wheelleg):
    cases = []
    n_numeric = 0
    for sub in SUBCOMMANDS:
        base = BASE[sub]
        expensive = sub in EXPENSIVE
        descriptions = {}
        for flag, kind in parse_help(wheelleg, sub, descriptions):
            if flag == "--json" or not kind or kind.startswith("REQUIRED"):
                continue  # a switch
            key = "%s %s" % (sub, flag)
            name = [flag_pattern(flag)]
            cases += denormal_cases(sub, flag, kind, base)
            is_output = OUTPUT_FILE_KIND in kind or OUTPUT_FOLDER_KIND in kind
            if not is_output and flag not in INPUT_FLAGS and WRITES.search(descriptions.get(flag, "")):
                # Its targets would not be checked before the work: declare it as an output flag.
                cases.append(Case("output %s is declared as an output flag" % key, [], static_failure=(
                    "its help says it writes (%r) but its type is %r, not OUTPUT_FILE or OUTPUT_FOLDER: add it with "
                    "cli::add_output_file_option, so its target is checked before any work" % (descriptions[flag][:80], kind))))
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
            elif OUTPUT_FOLDER_KIND in kind:
                for v in OUTPUT_FOLDERS:
                    label = v.decode("latin-1") if isinstance(v, bytes) else v
                    names = name + ([file_pattern(v)] if isinstance(v, str) else [])
                    cases.append(Case("output %s=%r" % (key, label), sub.split() + strip_flag(base, flag) + [flag, v],
                                      "error", names))
            elif OUTPUT_FILE_KIND in kind:
                if expensive:
                    continue  # an output of an expensive command: issue24_cases checks it before the work
                # Without --json (gait --json prints a summary instead of writing the table);
                # rim-angle writes files only as a table.
                obase = [b for b in strip_flag(base, flag) if b != "--json"]
                if sub == "rim-angle":
                    obase = ["--table", "--rod", "100:130:1"]
                for v in OUTPUT_PATHS:
                    label = v.decode("latin-1") if isinstance(v, bytes) else v
                    names = name + ([file_pattern(v)] if isinstance(v, str) else [])
                    cases.append(Case("output %s=%r" % (key, label), sub.split() + obase + [flag, v], "error", names))
                # Non-regular targets are written directly (issue 24).
                cases.append(Case("output %s=/dev/null (written directly)" % key, sub.split() + obase + [flag, "/dev/null"],
                                  "ok"))
                cases.append(Case("output %s=FIFO (written directly)" % key, sub.split() + obase + [flag, "f.fifo"],
                                  "ok", fifo="f.fifo"))
            elif flag in INPUT_FLAGS:
                for v in INPUT_PATHS:
                    label = v.decode("latin-1") if isinstance(v, bytes) else v
                    names = name + ([file_pattern(v)] if isinstance(v, str) else [])
                    cases.append(Case("input %s=%r" % (key, label), sub.split() + strip_flag(base, flag) + [flag, v],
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


# ---------------------------------------------------------------- late validation (issue 24)

def wrong_type(v):
    """A value of the wrong type for any key: a string for a number or a flag, a number for a text."""
    return 12345 if isinstance(v, str) else "x"


# Deep semantic mistakes no type check catches: (problem file, pointer, value). "LAST" stands
# for the last index of the list. Each must fail before the study starts.
LATE_SEMANTIC = [
    ("swhegpro3_sim.json", "/parameters/unstable_stair", "x"),  # the issue's 33 s example
    ("swhegpro3_sim.json", "/parameters/stairs/LAST/paper_case", "x"),
    ("swhegpro3_sim.json", "/parameters/stairs/LAST/riser_mm", 5),
    ("swhegpro3_sim.json", "/parameters/stairs/LAST/id", "A1"),
    ("swhegpro3_sim.json", "/parameters/shrink/stairs/LAST", "x"),
    ("swhegpro3_sim.json", "/parameters/shrink/objectives/LAST", "x"),
    ("swhegpro3_sim.json", "/parameters/kinematics/grid/riser_mm/LAST", 1e308),
    ("swhegpro3_sim.json", "/parameters/wheelbase/sweep_mm/LAST", 1e308),
    ("swhegpro3_sim.json", "/parameters/wheelbase/tread_mm", 5),
    ("swhegpro3_sim.json", "/parameters/speed_rad_s", 1e-9),
    ("swhegpro3_climb.json", "/parameters/shrink/LAST", "x"),
    ("swhegpro3_climb.json", "/parameters/unstable/LAST", "x"),
    ("swhegpro3_climb.json", "/parameters/stairs/LAST/tread_mm", 1e308),
    ("swhegpro3_climb.json", "/parameters/ranges/C/riser_mm/0", 5),
    ("swhegpro3_rod_length.json", "/parameters/stairs/LAST/tread_mm", 1e308),
    ("swhegpro3_rod_length.json", "/parameters/stairs/LAST/riser_mm", 1e308),
    ("swhegpro3_rod_length.json", "/parameters/type_range_step_mm", 0.01),
    ("swhegpro3_wheelbase.json", "/parameters/check_stairs/LAST/riser_mm", 1e308),
    ("swhegpro3_wheelbase.json", "/parameters/check_stairs/LAST/id", "A1"),
    ("swhegpro3_wheelbase.json", "/parameters/tread_mm", 1),
    ("swhegpro3_max_step.json", "/parameters/resolution_mm", 1e-9),
    ("stair_taxonomy.json", "/parameters/stairs/LAST/tread_mm", 1e308),
    ("swhegpro_energy.json", "/parameters/runs/LAST/velocity_m_s", 1e-320),
    ("swhegpro_drive.json", "/parameters/commands/LAST/omega_rad_s", 1e-320),
    ("swhegpro_gaits.json", "/parameters/gaits/LAST/side_offset_cycles", 2),
    ("swhegpro_rim.json", "/parameters/tradeoff/max_radius_mm/step", 1e-9),
    ("swhegpro_rim.json", "/parameters/tradeoff/seeds/LAST", -1),
    ("swhegpro_rim_mapping.json", "/parameters/hub_height_samples", 1000000000),
    ("swhegpro3_design_spokes.json", "/parameters/pareto/metric", "x"),
    ("swhegpro3_design_spokes.json", "/parameters/population/population", "x"),
    ("swhegpro3_design_spokes.json", "/parameters/variables/LAST/pointer", "/wheel_linkage/nope_mm"),
    ("swhegpro3_design_wheelbase.json", "/parameters/constraints/LAST/metric", "x"),
    ("swhegpro3_design_wheelbase.json", "/parameters/variables/LAST/unit", "deg"),
    ("swhegpro_design_rim.json", "/parameters/rim/limits/transmission_max_deg/value", 1e308),
    ("swhegpro_design_rim.json", "/parameters/solver/seeds/LAST", -5),
]


def resolve_last(doc, ptr):
    parts = ptr.split("/")[1:]
    node, out = doc, []
    for p in parts:
        if p == "LAST":
            p = str(len(node) - 1)
        out.append(p)
        if isinstance(node, list):
            node = node[int(p)]
        elif isinstance(node, dict) and p in node:
            node = node[p]
    return "/" + "/".join(out)


def late_cases(src):
    """Every value of every built-in problem with the wrong type, and LATE_SEMANTIC: exit 2
    naming the file and pointer within CPU_BOUND_S of CPU, before the study starts."""
    cases = []
    pdir = os.path.join(src, "problems")
    for fn in sorted(os.listdir(pdir)):
        doc = json.load(open(os.path.join(pdir, fn)))
        run = ["run", "P.json", "--out", "out"]
        # `optimize` reads design problems through the same parser: its own cases are the
        # semantic ones and the root keys (it has its own root reader).
        optimize = [["optimize", "P.json", "--out", "out"]] if doc.get("study") == "design" else []
        mutations = [(ptr, wrong_type(v), [run] + (optimize if ptr.count("/") == 1 else [])) for ptr, v in leaves(doc)]
        if "compare_with_paper" not in doc:
            mutations.append(("/compare_with_paper", "x", [run] + optimize))
        mutations += [(resolve_last(doc, ptr), v, [run] + optimize) for f, ptr, v in LATE_SEMANTIC if f == fn]
        for ptr, v, commands in mutations:
            for cmd in commands:
                cases.append(Case("late %s %s %s=%s" % (cmd[0], fn, ptr, json.dumps(v)), cmd, "error",
                                  [re.escape("P.json: " + ptr)], files={"P.json": mutate(doc, ptr, ("v", v))},
                                  cpu=CPU_BOUND_S))
    return cases


def issue24_cases():
    c = []
    add = lambda cid, args, expect="error", names=(), **kw: c.append(Case("issue24 " + cid, args, expect, list(names), **kw))
    # Exit 1 on invalid input, now exit 2 naming the flag or the file and line.
    add("drive --omega=1e-320", ["drive", "--v", "0.3", "--omega=1e-320", "--json"], "error", [flag_pattern("--omega")])
    add("drive --omega=-1e-320", ["drive", "--v", "0.3", "--omega=-1e-320"], "error", [flag_pattern("--omega")])
    for extra in ([], ["--json"]):
        add("gait --stance-s=1e-320 %s" % " ".join(extra),
            ["gait", "--period-s", "1", "--stance-s=1e-320", "--theta-s-deg", "-30", "--theta-f-deg", "30"] + extra,
            "error", [flag_pattern("--stance-s")])
    add("gait flight 1e-6 s", ["gait", "--period-s", "1", "--stance-s=0.999999", "--theta-s-deg", "-30", "--theta-f-deg", "30",
                                "--json"], "error", [flag_pattern("--stance-s")])
    good = imu_log().decode().split("\n")
    for column, row in [("yaw", "1.0,1e308,0.05,0.03"), ("pitch", "1.0,0.01,1e308,0.03"), ("roll", "1.0,0.01,0.05,-1e308"),
                        ("cost", "1e308,0.01,0.05,0.03"), ("pitch 1e20", "1.0,0.01,1e20,0.03")]:
        lines = list(good)
        lines[100] = row
        add("smoothness huge %s cell" % column, ["smoothness", "--log", "L.csv", "--json"], "error",
            [re.escape("L.csv: line 101: column '%s'" % column.split()[0])], files={"L.csv": "\n".join(lines).encode()})
    # Slow but bounded: a 1 mm stair is refused at once (a physical minimum, with the reason).
    add("climb --tread 1 --riser 1 --steps 1000", ["climb", "--tread", "1", "--riser", "1", "--steps", "1000"], "error",
        [flag_pattern("--tread") + ".*spoke"], cpu=CPU_BOUND_S)
    add("climb --tread 300 --riser 5", ["climb", "--tread", "300", "--riser", "5"], "error", [flag_pattern("--riser")])
    add("rod-table LO below 10 mm", ["rod-table", "--tread", "1:300:1", "--riser", "120:160:20", "--no-climb"], "error",
        [flag_pattern("--tread")])
    add("simulate --riser=5e-324", ["simulate", "--tread", "300", "--riser=5e-324", "--steps", "1"], "error", [flag_pattern("--riser")])
    add("simulate --speed=0.01", ["simulate", "--tread", "300", "--riser", "160", "--steps", "1", "--speed=0.01"], "error",
        [flag_pattern("--speed") + ".*stall"], cpu=CPU_BOUND_S * 3)
    add("export mjcf --stair 1:1:3", ["export", "mjcf", "--stair", "1:1:3", "-o", "m.xml"], "error", [flag_pattern("--stair")])
    # Non-regular targets are written directly: rod-table to /dev/null (with the climb verdicts).
    add("rod-table -o /dev/null", ["rod-table", "--tread", "250:300:25", "--riser", "120:160:20", "-o", "/dev/null"], "ok")
    add("rod-table -o FIFO", ["rod-table", "--tread", "250:300:25", "--riser", "120:160:20", "-o", "f.fifo"], "ok", fifo="f.fifo")
    add("run --out /dev/null says how", ["run", "stair_taxonomy", "--out", "/dev/null"], "error", ["--out.*mktemp -d"])
    # Every output target is checked before the first computation (each of these would
    # compute for seconds to minutes first): a bounded CPU time proves it.
    early = [
        (["rod-table", "--tread", "10:1009:1", "--riser", "10:1009:1", "--no-climb", "-o", "nofolder/x.csv"], "--output"),
        (["rod-table", "--tread", "250:300:1", "--riser", "120:160:1", "-o", "existing_folder"], "--output"),
        (["rod-table", "--tread", "250:300:1", "--riser", "120:160:1", "-o", "x.csv"], "x.csv.meta.json"),
        (["wheelbase", "--tread", "300", "--riser", "160", "--csv", "."], "--csv"),
        (["simulate", "--tread", "300", "--riser", "160", "--log", "nofolder/log.csv"], "--log"),
        (["rim", "tradeoff", "--csv", "existing_folder"], "--csv"),
        (["climb", "--tread", "300", "--riser", "160", "--steps", "1000", "--csv", "dangling.out"], "--csv"),
        (["export", "mjcf", "-o", "existing_folder"], "--output"),
        (["export", "outline", "--format", "dxf", "-o", "nofolder/o.dxf"], "--output"),
        (["simulate", "--tread", "300", "--riser", "160", "--html", "nofolder/r.html"], "--html"),
        (["climb", "--tread", "300", "--riser", "160", "--steps", "1000", "--html", "existing_folder"], "--html"),
        (["export", "outline", "--html", "dangling.out"], "--html"),
        (["gait", "--period-s", "3600", "--stance-s", "1800", "--theta-s-deg", "-30", "--theta-f-deg", "30", "--rate-hz", "270",
          "-o", "nofolder/g.csv"], "--output"),
        (["rim-angle", "--table", "--rod", "100:130:0.001", "-o", "nofolder/r.csv"], "--output"),
        (["run", "swhegpro3_sim", "--out", "empty.json"], "--out"),
        (["run", "swhegpro3_sim", "--out", "empty.json/sub"], "--out"),
        (["reproduce", "--out", "/dev/null"], "--out"),
        (["optimize", "swhegpro3_design_spokes", "--out", "/dev/null"], "--out"),
    ]
    for args, name in early:
        files = {"x.csv.meta.json": None} if name == "x.csv.meta.json" else {}
        add("output checked before work: %s" % " ".join(args), args, "error", [re.escape(name)], cpu=CPU_BOUND_S,
            files=files)
    return c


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


def wait_child(proc, timeout, kill=None):
    """Waits for `proc` (stdout/stderr go to files) and returns (exit code, CPU seconds), the CPU
    time being the child's own user + sys from wait4; None on timeout (the child is killed).
    `kill` = (signal, seconds): sent once after that long."""
    t0 = time.monotonic()
    sent = False
    while True:
        pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
        if pid == proc.pid:
            proc.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
            return proc.returncode, usage.ru_utime + usage.ru_stime
        elapsed = time.monotonic() - t0
        if kill and not sent and elapsed >= kill[1]:
            proc.send_signal(kill[0])
            sent = True
        if elapsed > timeout:
            proc.kill()
            os.wait4(proc.pid, 0)
            proc.returncode = -9
            return None
        time.sleep(0.005)


def fifo_reader(path, sink):
    """Reads the FIFO at `path` to EOF into sink (a list), as a consumer such as `cat` would."""
    with open(path, "rb") as f:
        sink.append(f.read())


def run_case(case, wheelleg, scale):
    if case.static_failure:
        return case.static_failure
    work = tempfile.mkdtemp(prefix="badinput-")
    io_dir = tempfile.mkdtemp(prefix="badinput-io-")
    reader = None
    try:
        for name, data in case.files.items():
            if data is None:  # a folder where a file is expected
                os.mkdir(os.path.join(work, name))
                continue
            with open(os.path.join(work, name), "wb") as f:
                f.write(data)
        os.mkdir(os.path.join(work, "existing_folder"))
        os.symlink("no_such_folder/x.out", os.path.join(work, "dangling.out"))
        if case.fifo:
            os.mkfifo(os.path.join(work, case.fifo))
            got = []
            reader = threading.Thread(target=fifo_reader, args=(os.path.join(work, case.fifo), got), daemon=True)
            reader.start()
        before = snapshot(work)
        argv = [os.fsencode(wheelleg)] + [a if isinstance(a, bytes) else a.encode() for a in case.args]
        timeout = case.timeout * scale
        with open(os.path.join(io_dir, "out"), "wb") as fo, open(os.path.join(io_dir, "err"), "wb") as fe:
            proc = subprocess.Popen(argv, cwd=work, stdout=fo, stderr=fe, stdin=subprocess.DEVNULL)
            done = wait_child(proc, timeout, case.kill and (case.kill[0], case.kill[1] * scale))
        if case.fifo:
            # A command that never opened the FIFO leaves the reader blocked: open it to end it.
            if reader.is_alive():
                os.close(os.open(os.path.join(work, case.fifo), os.O_WRONLY | os.O_NONBLOCK))
            reader.join(10)
        if done is None:
            return "no answer within %.0f s" % timeout
        rc, cpu = done
        out = open(os.path.join(io_dir, "out"), "rb").read()
        err = open(os.path.join(io_dir, "err"), "rb").read()
        after = snapshot(work)
        created = sorted(after - before)
        stray = [p for p in created if ".tmp." in p or ".stage." in p]
        err_text = err.decode("utf-8", "replace")
        if case.kill:
            if stray:
                return "signal %d left %s" % (case.kill[0], stray)
            if rc not in (0, -case.kill[0], 128 + case.kill[0]):
                return "exit %d after signal %d: %s" % (rc, case.kill[0], err_text[:300])
            # A signal that arrives once every output is in place finds nothing to undo: the run
            # is complete though its exit says it was killed. Anything else left is a defect.
            if rc != 0 and created and not (case.complete and case.complete(work, created)):
                return "killed run left %s" % created
            return None
        if rc < 0:
            return "died of signal %d: %s" % (-rc, err_text[-600:])
        if rc not in (0, 2):
            return "exit %d: %s" % (rc, err_text[:400])
        if stray:
            return "left temporary paths %s" % stray
        if case.cpu is not None and cpu > case.cpu * scale:
            return "answered (exit %d) after %.3f s of CPU, more than the bound of %.3f s: %s" % (
                rc, cpu, case.cpu * scale, err_text[:200])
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
        if case.fifo and not (got and got[0]):
            return "exit 0 but nothing was written to the FIFO"
        if b"--json" in [a if isinstance(a, bytes) else a.encode() for a in case.args]:
            try:
                json.loads(out.decode("utf-8"), parse_constant=lambda s: (_ for _ in ()).throw(ValueError(s)))
            except (ValueError, UnicodeDecodeError) as e:
                return "exit 0 but stdout is not one JSON document (%s): %r" % (e, out[:200])
        return None
    finally:
        shutil.rmtree(work, ignore_errors=True)
        shutil.rmtree(io_dir, ignore_errors=True)


def snapshot(root):
    found = set()
    for dirpath, dirnames, filenames in os.walk(root):
        for n in dirnames + filenames:
            found.add(os.path.relpath(os.path.join(dirpath, n), root))
    return found


def whole_table(work, created):
    """True when `created` is exactly the CSV and its sidecar, both whole: the sidecar parses and
    the CSV has its header, row_count rows and a final newline (a kill after the commit)."""
    if created != ["big.csv", "big.csv.meta.json"]:
        return False
    try:
        meta = json.load(open(os.path.join(work, "big.csv.meta.json")))
        data = open(os.path.join(work, "big.csv"), "rb").read()
    except (OSError, ValueError):
        return False
    return data.endswith(b"\n") and data.count(b"\n") == 1 + int(meta["row_count"])


def kill_cases():
    cases = []
    big = ["rod-table", "--tread", "10:1009:1", "--riser", "10:999:1", "--no-climb", "-o", "big.csv"]
    for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
        cases.append(Case("kill rod-table -o mid-write by %s" % signal.Signals(sig).name, big, "either", kill=(sig, 1.0),
                          complete=whole_table))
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
    cases += late_cases(a.source) + issue24_cases()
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
