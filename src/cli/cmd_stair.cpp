// wheelleg stair --tread MM --riser MM [--json]
#include <iostream>
#include <memory>

#include "common.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/models/stair.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::cli {

namespace {
struct StairOptions {
  double tread_mm = 0;
  double riser_mm = 0;
  bool json = false;
};

void run_stair(const StairOptions& o) {
  Stair s{o.tread_mm, o.riser_mm};
  const double slope_deg = rad_to_deg(stair_slope_rad(s));
  const std::string type = to_string(classify_stair(s));
  if (o.json) {
    print_json({{"tread_mm", s.tread_mm}, {"riser_mm", s.riser_mm}, {"slope_deg", slope_deg},
                {"type", type}});
  } else {
    std::cout << "stair " << text_mm(s.tread_mm) << " x " << text_mm(s.riser_mm)
              << " mm: slope " << text_deg(slope_deg) << " deg, type " << type << "\n";
  }
}
}  // namespace

void setup_stair(CLI::App& app) {
  auto opt = std::make_shared<StairOptions>();
  auto* sub = app.add_subcommand("stair", "Slope and A/B/C type of a stair");
  sub->add_option("--tread", opt->tread_mm, "Tread (the paper's L), mm")->required()->check(kStairTreadMm);
  sub->add_option("--riser", opt->riser_mm, "Riser (the paper's H), mm")->required()->check(kStairRiserMm);
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_stair(*opt); });
}

}  // namespace wheelleg::cli
