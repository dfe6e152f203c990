#!/usr/bin/env python3
"""Checks of the replay pages in a browser (issue 23), on Chromium's dumped DOM and net log.

  check_replay.py net NETLOG                  print the requests made for the page; exit 1 if any
  check_replay.py built DOM COUNT             COUNT replays built (view drawn, controls, readout)
  check_replay.py readout DOM FRAME climb CSV        the readout at FRAME is the CSV's row FRAME
  check_replay.py readout DOM FRAME sim LOG          time and attitude are the --log's sample FRAME
  check_replay.py readout DOM FRAME stroke WHEELLEG ROBOT   extension/rod and largest radius are
                                                     what `export outline` computes there
Python 3 standard library only."""
import csv
import json
import math
import subprocess
import sys
import tempfile
from html.parser import HTMLParser


def page_requests(netlog):
    """URLs requested on behalf of a page (a file:// page's network isolation key or a null
    initiator); the browser's own background requests carry neither."""
    d = json.load(open(netlog))
    types = {v: k for k, v in d["constants"]["logEventTypes"].items()}
    urls = []
    for e in d["events"]:
        if types.get(e["type"]) != "URL_REQUEST_START_JOB":
            continue
        p = e.get("params", {})
        nik = p.get("network_isolation_key", "")
        initiator = p.get("initiator", "")
        if "file://" in nik or initiator == "null" or initiator.startswith("file:"):
            urls.append(p.get("url", "?"))
    return urls


class Replays(HTMLParser):
    """The replay elements of a dumped DOM: attributes, readout cells, what their view holds."""

    def __init__(self):
        super().__init__()
        self.replays = []
        self.stack = []        # open elements: (tag, replay index or None, role)
        self.cell = None       # [replay, key, kind] while inside a readout cell
        self.value = None      # text of the value span

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        cls = (a.get("class") or "").split()
        role = None
        current = self.stack[-1][1] if self.stack else None
        if "wl-replay" in cls:
            self.replays.append({"attrs": a, "cells": {}, "views": [], "controls": 0})
            current = len(self.replays) - 1
        elif current is not None:
            r = self.replays[current]
            if "wl-view" in cls:
                role = "view"
            if any(s[2] == "view" for s in self.stack) and tag in ("svg", "canvas"):
                r["views"].append(tag)
            if tag in ("button", "input", "select"):
                r["controls"] += 1
            if "wl-cell" in cls:
                key = a.get("data-column") or a.get("data-markers")
                self.cell = [current, key]
            if "wl-v" in cls and self.cell:
                self.value = ""
                role = "value"
        if tag not in ("input", "br", "img", "meta", "link", "hr"):
            self.stack.append((tag, current, role))

    def handle_endtag(self, tag):
        while self.stack:
            t, _, role = self.stack.pop()
            if role == "value" and self.cell:
                self.replays[self.cell[0]]["cells"][self.cell[1]] = self.value
                self.value = None
                self.cell = None
            if t == tag:
                break

    def handle_data(self, data):
        if self.value is not None:
            self.value += data


def parse(dom):
    p = Replays()
    p.feed(open(dom, encoding="utf-8").read())
    return p.replays


def fail(msg):
    raise SystemExit("FAIL: " + msg)


def check_built(dom, count):
    rs = parse(dom)
    if len(rs) != count:
        fail("%d replays in the DOM, expected %d" % (len(rs), count))
    for r in rs:
        rid = r["attrs"].get("id")
        if not r["views"]:
            fail("%s: no drawing (svg or canvas) in its view" % rid)
        if r["controls"] < 6:
            fail("%s: %d controls" % (rid, r["controls"]))
        if "frame" not in r["cells"] or "data-frame" not in r["attrs"]:
            fail("%s: no frame readout" % rid)
    print("%d replays built, each with a view, controls and a readout" % len(rs))


def the_replay(dom, frame):
    rs = parse(dom)
    if len(rs) != 1:
        fail("%d replays on the page" % len(rs))
    r = rs[0]
    if r["attrs"].get("data-frame") != str(frame) or r["cells"].get("frame") != str(frame):
        fail("the page is at frame %s (readout %s), the hash asked for %d" % (r["attrs"].get("data-frame"), r["cells"].get("frame"), frame))
    return r


def check_climb(r, frame, csv_path):
    rows = list(csv.reader(open(csv_path, newline="")))
    header, row = rows[0], rows[1 + frame]
    shown = 0
    for name, value in zip(header, row):
        if name not in r["cells"]:
            fail("column %s is not in the readout" % name)
        if r["cells"][name] != value:
            fail("frame %d, %s: the readout shows %r, the CSV has %r" % (frame, name, r["cells"][name], value))
        shown += 1
    if "contact phase" not in r["cells"]:
        fail("no contact phase in the readout")
    print("climb frame %d: all %d readout columns equal the CSV row, digit for digit (contact phase %s)"
          % (frame, shown, r["cells"]["contact phase"].strip()))


def check_sim(r, frame, log_path):
    rows = list(csv.DictReader(open(log_path, newline="")))
    s = rows[frame]
    expect = {"time_s": (frame / 100.0, 0.005), "body_pitch_deg": (-math.degrees(float(s["pitch"])), 5e-4),
              "roll_deg": (math.degrees(float(s["roll"])), 5e-4), "yaw_deg": (math.degrees(float(s["yaw"])), 5e-4)}
    for name, (want, tol) in expect.items():
        got = float(r["cells"][name])
        if abs(got - want) > tol + 1e-9:
            fail("frame %d, %s: the readout shows %s, the --log gives %.6f" % (frame, name, r["cells"][name], want))
    print("simulate frame %d: time, body pitch, roll and yaw equal the --log's sample %d at the readout's precision"
          % (frame, frame))


def check_stroke(r, frame, wheelleg, robot):
    key, flag = ("extension_mm", "--extension") if "extension_mm" in r["cells"] else ("rod_mm", "--rod")
    value = r["cells"][key]
    if r["cells"].get("configuration", "").startswith("closed") and key == "extension_mm":
        fail("pick a frame of the opened wheel (frame %d is the closed one)" % frame)
    with tempfile.TemporaryDirectory() as d:
        out = subprocess.run([wheelleg, "export", "outline", "--robot", robot, flag, value, "--format", "csv", "-o",
                              d + "/o.csv", "--json"], capture_output=True, text=True, check=True).stdout
    want = json.loads(out)["max_radius_mm"]
    got = float(r["cells"]["max_radius_mm"])
    # The readout's extension is rounded to 0.001 mm; the largest radius moves less than 2 mm per mm.
    if abs(got - want) > 2.5e-3:
        fail("frame %d at %s = %s: largest radius %s, export outline gives %.6f" % (frame, key, value, got, want))
    print("stroke frame %d: %s %s, largest radius %s = export outline's %.3f" % (frame, key, value, got, want))


def main():
    cmd = sys.argv[1]
    if cmd == "net":
        urls = page_requests(sys.argv[2])
        for u in urls:
            print(u)
        sys.exit(1 if urls else 0)
    if cmd == "built":
        check_built(sys.argv[2], int(sys.argv[3]))
        return
    if cmd == "readout":
        dom, frame, kind = sys.argv[2], int(sys.argv[3]), sys.argv[4]
        r = the_replay(dom, frame)
        if kind == "climb":
            check_climb(r, frame, sys.argv[5])
        elif kind == "sim":
            check_sim(r, frame, sys.argv[5])
        elif kind == "stroke":
            check_stroke(r, frame, sys.argv[5], sys.argv[6])
        else:
            fail("unknown kind " + kind)
        return
    fail("unknown command " + cmd)


if __name__ == "__main__":
    main()
