// wheelleg drive [--robot R] --v M_S --omega RAD_S [--json]
#include <iostream>
#include <memory>

#include "common.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/models/closed_forms.hpp"

namespace wheelleg::cli {

namespace {
/// Slowest turn `drive` takes, rad/s (one turn in 73 days); 0 drives straight.
constexpr double kMinYawRate_rad_s = 1e-6;

struct DriveOptions {
  std::string robot;
  double v_m_s = 0, omega_rad_s = 0;
  bool json = false;
};

void run_drive(const DriveOptions& o) {
  const Robot r = load_robot_option(o.robot);
  const double track_m = r.specs.leg_to_leg_mm / 1000.0;
  const double radius_m = r.specs.rim_radius_mm / 1000.0;
  auto d = differential_drive(o.v_m_s, o.omega_rad_s, track_m, radius_m, r.drive.reduction_ratio,
                              r.drive.belt_ratio);
  nlohmann::json radius = d.turning_radius_m ? nlohmann::json(*d.turning_radius_m) : nlohmann::json(nullptr);
  if (o.json) {
    print_json({{"robot", r.name},
                {"v_m_s", o.v_m_s},
                {"omega_rad_s", o.omega_rad_s},
                {"left_wheel_rad_s", d.left_wheel_rad_s},
                {"right_wheel_rad_s", d.right_wheel_rad_s},
                {"left_motor_rad_s", d.left_motor_rad_s},
                {"right_motor_rad_s", d.right_motor_rad_s},
                {"turning_radius_m", radius},
                {"motion", d.turning_radius_m ? (*d.turning_radius_m == 0 ? "spin" : "turn") : "straight"},
                {"track_m", track_m},
                {"wheel_radius_m", radius_m},
                {"motor_per_wheel_ratio", r.drive.reduction_ratio * r.drive.belt_ratio}});
  } else {
    std::cout << r.name << ": wheel speeds left " << io::format_number(d.left_wheel_rad_s, 5)
              << " rad/s, right " << io::format_number(d.right_wheel_rad_s, 5)
              << " rad/s; motor speeds left " << io::format_number(d.left_motor_rad_s, 5)
              << " rad/s, right " << io::format_number(d.right_motor_rad_s, 5) << " rad/s; ";
    if (d.turning_radius_m) std::cout << "turning radius " << io::format_number(*d.turning_radius_m, 5) << " m\n";
    else std::cout << "straight line (infinite turning radius)\n";
  }
}
}  // namespace

void setup_drive(CLI::App& app) {
  auto opt = std::make_shared<DriveOptions>();
  auto* sub = app.add_subcommand("drive", "Wheeled-mode joint speeds and turning radius (differential drive)");
  add_robot_option(*sub, opt->robot, "swhegpro");
  sub->add_option("--v", opt->v_m_s, "Forward speed, m/s")->required()->check(number_in("a speed", -100, 100, "m/s", true));
  sub->add_option("--omega", opt->omega_rad_s, "Yaw rate, rad/s: 0 drives straight; a turn is at least 1e-6 rad/s (the turning radius divides by it)")->required()->check(zero_or_magnitude_in("a yaw rate", kMinYawRate_rad_s, 1000, "rad/s",
                                    "a slower turn is straight driving: the wheel speeds would differ by under 1e-7 m/s, "
                                    "which no encoder resolves, and the turning radius would pass 100,000 km; give 0"));
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_drive(*opt); });
}

}  // namespace wheelleg::cli
