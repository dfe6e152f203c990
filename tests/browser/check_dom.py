#!/usr/bin/env python3
"""Checks a dumped DOM of report.html: every figure holds an inline <svg> with drawn paths.
Usage: check_dom.py DOM.html EXPECTED_FIGURES"""
import sys
from html.parser import HTMLParser


class Figures(HTMLParser):
    def __init__(self):
        super().__init__()
        self.figures = []       # [(id, svg count, drawn path count)]
        self.in_figure = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "figure":
            self.in_figure = True
            self.figures.append([a.get("id", "?"), 0, 0])
        elif self.in_figure and tag == "svg":
            self.figures[-1][1] += 1
        elif self.in_figure and tag == "path" and (a.get("d") or "").strip():
            self.figures[-1][2] += 1

    def handle_endtag(self, tag):
        if tag == "figure":
            self.in_figure = False


def main():
    dom = open(sys.argv[1], encoding="utf-8").read()
    expected = int(sys.argv[2])
    p = Figures()
    p.feed(dom)
    bad = [f for f in p.figures if f[1] < 1 or f[2] < 1]
    for f in p.figures:
        print(f"  {f[0]}: {f[1]} svg, {f[2]} drawn paths")
    if len(p.figures) != expected:
        raise SystemExit(f"expected {expected} figures in the DOM, found {len(p.figures)}")
    if bad:
        raise SystemExit(f"figures without an SVG or without drawn paths: {[f[0] for f in bad]}")
    print(f"{len(p.figures)} figures, each with an inline SVG and drawn paths")


if __name__ == "__main__":
    main()
