// wheelleg specific-resistance --power W --velocity M_S --mass KG [--json]
#include <iostream>
#include <memory>

#include "common.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/models/closed_forms.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::cli {

namespace {
struct SrOptions {
  double power_w = 0, velocity_m_s = 0, mass_kg = 0;
  bool json = false;
};

void run_sr(const SrOptions& o) {
  const double sr = specific_resistance(o.power_w, o.mass_kg, o.velocity_m_s);
  if (o.json) {
    print_json({{"specific_resistance", sr}, {"power_w", o.power_w},
                {"velocity_m_s", o.velocity_m_s}, {"mass_kg", o.mass_kg},
                {"gravity_m_s2", kGravity_m_s2}});
  } else {
    std::cout << "specific resistance SR = P / (M g v) = " << io::format_number(sr, 4) << "\n";
  }
}
}  // namespace

void setup_specific_resistance(CLI::App& app) {
  auto opt = std::make_shared<SrOptions>();
  auto* sub = app.add_subcommand("specific-resistance", "Specific resistance SR = P / (M g v)");
  sub->add_option("--power", opt->power_w, "Mean power, W")->required()->check(number_in("a power", 1e-6, 100000, "W", true));
  sub->add_option("--velocity", opt->velocity_m_s, "Mean forward speed, m/s")->required()->check(number_in("a speed", 1e-6, 100, "m/s", true));
  sub->add_option("--mass", opt->mass_kg, "Robot mass, kg")->required()->check(number_in("a mass", 0.001, 10000, "kg", true));
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_sr(*opt); });
}

}  // namespace wheelleg::cli
