// wheelleg smoothness --log FILE [--from N] [--to N] [--yaw mean|trend|ignore]
//                     [--slope-deg S] [--period N] [--rate-hz HZ] [--json]
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "common.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/attitude_log.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/smoothness_report.hpp"
#include "wheelleg/models/smoothness.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::cli {

namespace {
struct SmoothnessOptions {
  std::string log;
  std::size_t from = 0;
  std::size_t to = 0;  // 0 = end of log
  std::string yaw = "mean";
  std::optional<double> slope_deg;
  std::size_t period = 0;  // 0 = estimate
  double rate_hz = 100.0;
  bool json = false;
};

void run_smoothness(const SmoothnessOptions& o) {
  std::error_code ec;
  if (!std::filesystem::exists(o.log, ec)) throw InputError("--log: " + o.log + ": no such file");
  if (std::filesystem::is_directory(o.log, ec)) throw InputError("--log: " + o.log + ": is a directory, not a log file");
  auto log = io::read_attitude_log(o.log);
  const std::size_t n_all = log.samples.size();
  const std::size_t to = o.to == 0 ? n_all : o.to;
  if (to > n_all) throw InputError("--to: " + std::to_string(to) + " is past the log's " + std::to_string(n_all) + " samples");
  if (o.from >= to) throw InputError("--from: must be below --to (" + std::to_string(o.from) + " >= " + std::to_string(to) + ")");
  std::vector<AttitudeSample> window(log.samples.begin() + static_cast<std::ptrdiff_t>(o.from),
                                     log.samples.begin() + static_cast<std::ptrdiff_t>(to));
  io::SmoothnessRequest req;
  req.yaw = o.yaw == "mean" ? YawReference::Mean : (o.yaw == "trend" ? YawReference::LinearTrend : YawReference::Ignore);
  req.yaw_name = o.yaw;
  req.period_samples = o.period;
  req.slope_deg = o.slope_deg;
  req.rate_hz = o.rate_hz;
  nlohmann::json out = io::smoothness_report_json(window, req);
  out["log"] = o.log;
  out["window"] = {o.from, to};
  // Windows of one log must agree: the whole log's period estimate against this window's.
  if (o.period == 0 && (o.from > 0 || to < n_all) && out["cycles"]["period_source"] == "autocorrelation") {
    std::vector<double> all_J = cost_series_rad(log.samples, req.yaw);
    if (const auto whole = estimate_period(all_J, 5, all_J.size() / 2)) {
      const double w = static_cast<double>(out["cycles"]["period_samples"].get<std::size_t>());
      if (std::abs(static_cast<double>(whole->period_samples) - w) > 0.1 * w)
        out["warnings"].push_back("the whole log gives a period of " + std::to_string(whole->period_samples) +
                                  " samples, this window " + io::format_number(w) + "; give --period");
    }
  }
  for (const auto& w : out["warnings"]) std::cerr << "wheelleg: warning: smoothness: " << w.get<std::string>() << "\n";
  if (!log.logged_cost.empty()) {
    double worst = 0;
    for (std::size_t i = 0; i < n_all; ++i) {
      worst = std::max(worst, std::fabs(log.logged_cost[i] - io::swheg_logged_cost(log.samples[i])));
    }
    out["logged_cost_check"] = {{"formula", "1000 (pitch^2 + roll^2)"}, {"max_abs_error", worst}};
  }
  if (o.json) {
    print_json(out);
  } else {
    const auto& c = out["cycles"];
    std::cout << o.log << ": " << out["samples"].get<std::size_t>() << " samples, J mean "
              << io::format_number(out["J"]["mean_deg"].get<double>(), 4) << " deg, max "
              << io::format_number(out["J"]["max_deg"].get<double>(), 4) << " deg";
    if (c["count"].get<std::size_t>() > 0)
      std::cout << "; DeltaJ_bar " << io::format_number(c["delta_J_bar_deg"].get<double>(), 4) << " deg over "
                << c["count"].get<std::size_t>() << " cycles of " << c["period_samples"].get<std::size_t>() << " samples"
                << (c["period_confidence"].is_number()
                        ? " (period confidence " + io::format_number(c["period_confidence"].get<double>(), 2) + ")"
                        : std::string());
    else
      std::cout << "; no whole cycle found";
    if (o.slope_deg) std::cout << "; D_bar " << io::format_number(out["deviation"]["D_bar_deg"].get<double>(), 4) << " deg";
    std::cout << "\n";
  }
}
}  // namespace

void setup_smoothness(CLI::App& app) {
  auto opt = std::make_shared<SmoothnessOptions>();
  auto* sub = app.add_subcommand("smoothness", "Motion-smoothness metrics J, D_bar and DeltaJ_bar of an IMU attitude log");
  sub->add_option("--log", opt->log, "Attitude CSV (columns yaw, pitch, roll in rad; optional cost)")->required();
  sub->add_option("--from", opt->from, "First sample of the window (0-based)")->check(whole_number_in(0, 1L << 40));
  sub->add_option("--to", opt->to, "One past the last sample of the window (default: end)")->check(whole_number_in(1, 1L << 40));
  sub->add_option("--yaw", opt->yaw, "Yaw reference: mean heading, linear trend, or ignore")
      ->check(one_of({"mean", "trend", "ignore"}))->capture_default_str();
  sub->add_option("--slope-deg", opt->slope_deg, "Stair slope S, deg (enables D_bar)")->check(number_in("a stair slope", 0.1, 90, "deg", true));
  sub->add_option("--period", opt->period, "Cycle length in samples (default: autocorrelation estimate)")
      ->check(whole_number_in(2, 1L << 30));
  sub->add_option("--rate-hz", opt->rate_hz, "Sample rate, Hz (logs have no time column)")->check(number_in("a sample rate", 0.001, 100000, "Hz", true))->capture_default_str();
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_smoothness(*opt); });
}

}  // namespace wheelleg::cli
