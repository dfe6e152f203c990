#include "wheelleg/io/outline_writer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <unistd.h>

#include <dl_dxf.h>
#include <dl_writer_ascii.h>

#include "wheelleg/units.hpp"

namespace wheelleg::io {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s(buf);
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

namespace {
std::string pt(planar::Vec2 p, const SvgFrame& f) {
  return fixed(f.scale * p.x + f.dx) + " " + fixed(-f.scale * p.y + f.dy);
}
}  // namespace

std::string svg_path_data(const planar::Arc& arc, const SvgFrame& f) {
  // Counter-clockwise with y up is sweep-flag 1 once y is flipped. A (near) full circle is
  // drawn as two halves, since an SVG arc cannot start and end at the same point.
  const double r = f.scale * arc.radius_mm;
  std::string d = "M " + pt(arc.start_point(), f);
  const int pieces = arc.sweep_rad > 1.5 * kPi ? 2 : 1;
  for (int i = 1; i <= pieces; ++i) {
    const double a = arc.start_rad + arc.sweep_rad * i / pieces;
    const bool large = arc.sweep_rad / pieces > kPi;
    d += " A " + fixed(r) + " " + fixed(r) + " 0 " + (large ? "1" : "0") + " 1 " + pt(arc.point_at(a), f);
  }
  return d;
}

std::string svg_path_data(const planar::Segment& s, const SvgFrame& f) {
  return "M " + pt(s.a, f) + " L " + pt(s.b, f);
}

std::string svg_path_data(const Outline& o, const SvgFrame& f) {
  std::string d;
  for (const auto& a : o.arcs) d += (d.empty() ? "" : " ") + svg_path_data(a.arc, f);
  for (const auto& s : o.segments) d += (d.empty() ? "" : " ") + svg_path_data(s.segment, f);
  return d;
}

std::string outline_svg(const Outline& o) {
  const double r = std::ceil(o.max_radius_mm() + 5.0);
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fixed(2 * r, 0) << "mm\" height=\"" << fixed(2 * r, 0)
    << "mm\" viewBox=\"" << fixed(-r, 0) << " " << fixed(-r, 0) << " " << fixed(2 * r, 0) << " " << fixed(2 * r, 0)
    << "\">\n"
    << "<title>" << o.robot << " outline" << (o.configuration.empty() ? "" : ", " + o.configuration)
    << " (mm, hub at the origin)</title>\n"
    << "<g fill=\"none\" stroke=\"black\" stroke-width=\"0.5\">\n";
  for (const auto& a : o.arcs) s << "<path id=\"" << a.part << "\" d=\"" << svg_path_data(a.arc) << "\"/>\n";
  for (const auto& g : o.segments) s << "<path id=\"" << g.part << "\" d=\"" << svg_path_data(g.segment) << "\"/>\n";
  s << "</g>\n<circle id=\"hub\" cx=\"0\" cy=\"0\" r=\"1\" fill=\"black\"/>\n</svg>\n";
  return s.str();
}

std::string outline_csv(const Outline& o) {
  std::ostringstream s;
  s << "kind,part,x1_mm,y1_mm,x2_mm,y2_mm,cx_mm,cy_mm,radius_mm,start_deg,end_deg\n";
  for (const auto& g : o.segments)
    s << "segment," << g.part << "," << fixed(g.segment.a.x, 6) << "," << fixed(g.segment.a.y, 6) << ","
      << fixed(g.segment.b.x, 6) << "," << fixed(g.segment.b.y, 6) << ",,,,,\n";
  for (const auto& a : o.arcs) {
    const auto p = a.arc.start_point(), q = a.arc.end_point();
    s << "arc," << a.part << "," << fixed(p.x, 6) << "," << fixed(p.y, 6) << "," << fixed(q.x, 6) << ","
      << fixed(q.y, 6) << "," << fixed(a.arc.centre.x, 6) << "," << fixed(a.arc.centre.y, 6) << ","
      << fixed(a.arc.radius_mm, 6) << "," << fixed(a.arc.start_rad * 180.0 / kPi, 6) << ","
      << fixed((a.arc.start_rad + a.arc.sweep_rad) * 180.0 / kPi, 6) << "\n";
  }
  return s.str();
}

std::string outline_dxf(const Outline& o) {
  // dxflib writes through a file of its own: a private temporary file, read back and removed.
  namespace fs = std::filesystem;
  const fs::path tmp = fs::temp_directory_path() / ("wheelleg-outline-" + std::to_string(::getpid()) + ".dxf");
  struct Remove {
    fs::path p;
    ~Remove() {
      std::error_code ec;
      fs::remove(p, ec);
    }
  } remove_tmp{tmp};
  {
    DL_Dxf dxf;
    const DL_Codes::version v = DL_Codes::AC1015;
    std::unique_ptr<DL_WriterA> dw(dxf.out(tmp.string().c_str(), v));
    if (!dw) throw std::runtime_error("dxflib: cannot open a temporary file " + tmp.string());
    dxf.writeHeader(*dw);
    dw->dxfString(9, "$INSUNITS");
    dw->dxfInt(70, 4);  // millimetres
    dw->sectionEnd();
    dw->sectionTables();
    dxf.writeVPort(*dw);
    dw->tableLinetypes(3);
    dxf.writeLinetype(*dw, DL_LinetypeData("BYBLOCK", "BYBLOCK", 0, 0, 0.0));
    dxf.writeLinetype(*dw, DL_LinetypeData("BYLAYER", "BYLAYER", 0, 0, 0.0));
    dxf.writeLinetype(*dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
    dw->tableEnd();
    dw->tableLayers(2);
    dxf.writeLayer(*dw, DL_LayerData("0", 0), DL_Attributes("", DL_Codes::black, 100, "CONTINUOUS", 1.0));
    dxf.writeLayer(*dw, DL_LayerData("OUTLINE", 0), DL_Attributes("", DL_Codes::black, 100, "CONTINUOUS", 1.0));
    dw->tableEnd();
    dw->tableStyle(1);
    // "Standard" exactly: dxflib records the handle that DIMSTYLE refers to (group 340) only
    // for a style of that name, and otherwise writes an uninitialised member there (found by
    // the sanitizer build: two runs gave different bytes).
    dxf.writeStyle(*dw, DL_StyleData("Standard", 0, 2.5, 1.0, 0.0, 0, 2.5, "txt", ""));
    dw->tableEnd();
    dxf.writeView(*dw);
    dxf.writeUcs(*dw);
    dw->tableAppid(1);
    dxf.writeAppid(*dw, "ACAD");
    dw->tableEnd();
    dxf.writeDimStyle(*dw, 1, 1, 1, 1, 1);
    dxf.writeBlockRecord(*dw);
    dw->tableEnd();
    dw->sectionEnd();
    dw->sectionBlocks();
    dxf.writeBlock(*dw, DL_BlockData("*Model_Space", 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(*dw, "*Model_Space");
    dxf.writeBlock(*dw, DL_BlockData("*Paper_Space", 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(*dw, "*Paper_Space");
    dxf.writeBlock(*dw, DL_BlockData("*Paper_Space0", 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(*dw, "*Paper_Space0");
    dw->sectionEnd();
    dw->sectionEntities();
    const DL_Attributes attr("OUTLINE", 256, -1, "BYLAYER", 1.0);
    for (const auto& a : o.arcs) {
      // A whole circle (the hub plate) is a CIRCLE: an ARC from 0 to 360 deg is ambiguous.
      if (a.arc.sweep_rad >= 2 * kPi - 1e-12) {
        dxf.writeCircle(*dw, DL_CircleData(a.arc.centre.x, a.arc.centre.y, 0.0, a.arc.radius_mm), attr);
        continue;
      }
      const double a1 = a.arc.start_rad * 180.0 / kPi;
      dxf.writeArc(*dw, DL_ArcData(a.arc.centre.x, a.arc.centre.y, 0.0, a.arc.radius_mm, a1,
                                   a1 + a.arc.sweep_rad * 180.0 / kPi),
                   attr);
    }
    for (const auto& g : o.segments)
      dxf.writeLine(*dw, DL_LineData(g.segment.a.x, g.segment.a.y, 0.0, g.segment.b.x, g.segment.b.y, 0.0), attr);
    dw->sectionEnd();
    dxf.writeObjects(*dw);
    dxf.writeObjectsEnd(*dw);
    dw->dxfEOF();
    dw->close();
  }
  std::ifstream in(tmp, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (!in && !in.eof()) throw std::runtime_error("dxflib: cannot read back " + tmp.string());
  return ss.str();
}

}  // namespace wheelleg::io
