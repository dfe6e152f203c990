#pragma once
/// @file outline_writer.hpp
/// Writers of an exact outline (models/outline.hpp) for CAD and for figures: SVG (arcs as
/// `A` path commands), DXF (ARC and LINE entities, through dxflib) and CSV (one row per
/// segment or arc). All in mm with the hub at the origin; SVG flips y so that +y is up on
/// screen. Numbers are written with a fixed format, so the bytes are deterministic.
#include <string>

#include "wheelleg/models/outline.hpp"

namespace wheelleg::io {

/// A number with `decimals` fixed decimals, "-0.000" folded to "0.000".
std::string fixed(double v, int decimals = 4);

/// SVG path data ("M ... A ..." / "M ... L ...") of one arc or segment, in SVG coordinates
/// (x, -y) scaled by `scale` and shifted by (dx, dy) after the flip.
struct SvgFrame {
  double scale = 1, dx = 0, dy = 0;
};
std::string svg_path_data(const planar::Arc& arc, const SvgFrame& f = {});
std::string svg_path_data(const planar::Segment& s, const SvgFrame& f = {});
/// Every primitive of the outline as one path-data string.
std::string svg_path_data(const Outline& o, const SvgFrame& f = {});

/// A standalone SVG document of the outline in mm (viewBox in mm, 1 user unit = 1 mm), with
/// the hub marked and each part a <path> of its own.
std::string outline_svg(const Outline& o);
/// CSV: kind,part,x1_mm,y1_mm,x2_mm,y2_mm,cx_mm,cy_mm,radius_mm,start_deg,end_deg (a segment
/// leaves the arc columns empty; an arc gives its start and end points as x1..y2 and runs
/// counter-clockwise from start_deg to end_deg).
std::string outline_csv(const Outline& o);
/// DXF (AutoCAD 2000, ASCII) through dxflib: one ARC entity per arc (angles in degrees,
/// counter-clockwise), one LINE per segment, on layer OUTLINE; units mm ($INSUNITS = 4).
std::string outline_dxf(const Outline& o);

}  // namespace wheelleg::io
