// The stair as exact segments and corners (paper, section "Work Scenario Definition").
#include "wheelleg/models/stair_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace wheelleg {

using planar::Vec2;

std::string to_string(StairPart p) {
  switch (p) {
    case StairPart::Ground: return "ground";
    case StairPart::Tread: return "tread";
    case StairPart::Landing: return "landing";
    case StairPart::Riser: return "riser";
    case StairPart::Nosing: return "nosing";
  }
  return "?";
}

StairGeom build_stair(const StairProfile& s) {
  StairGeom g;
  auto add = [&](Vec2 a, Vec2 b, Vec2 n, StairPart part, int step) {
    StairSeg q;
    q.seg = {a, b};
    q.n = n;
    q.len = planar::norm(b - a);
    q.e = (1.0 / q.len) * (b - a);
    q.part = part;
    q.step = step;
    g.segs.push_back(q);
    return static_cast<int>(g.segs.size()) - 1;
  };
  const double L = s.tread_mm, H = s.riser_mm;
  add({-s.approach_mm, 0}, {0, 0}, {0, 1}, StairPart::Ground, 0);
  for (int k = 1; k <= s.steps; ++k) {
    const double x = (k - 1) * L;
    const int r = add({x, (k - 1) * H}, {x, k * H}, {-1, 0}, StairPart::Riser, k);
    const bool top = k == s.steps;
    const int t = add({x, k * H}, {top ? x + s.landing_mm : k * L, k * H}, {0, 1},
                      top ? StairPart::Landing : StairPart::Tread, k);
    g.corners.push_back(StairCorner{{x, k * H}, k, t, r});
  }
  return g;
}

double stair_height_mm(const StairProfile& s, double x) {
  if (x < 0) return 0;
  const double k = std::floor(x / s.tread_mm) + 1;
  return std::min(k, static_cast<double>(s.steps)) * s.riser_mm;
}

}  // namespace wheelleg
