// wheelleg reproduce [--out DIR] [--json]
#include <iostream>
#include <memory>

#include "common.hpp"
#include "progress_bar.hpp"
#include "wheelleg/studies/reproduce.hpp"

namespace wheelleg::cli {

namespace {
struct ReproduceOptions {
  std::string out_dir = "reports";
  bool json = false;
};

void run_reproduce(const ReproduceOptions& o) {
  auto results = reproduce_to(o.out_dir, kSwhegLogsDir, stderr_progress("reproduce"));
  const auto& s = results.at("summary");
  if (o.json) {
    print_json({{"out", o.out_dir}, {"summary", s},
                {"files", {o.out_dir + "/results.json", o.out_dir + "/report.md", o.out_dir + "/report.html",
                           o.out_dir + "/figures/", o.out_dir + "/replays/"}}});
  } else {
    std::cout << "reproduce: " << s.at("passed").get<int>() << " of " << s.at("total").get<int>()
              << " claims pass; wrote " << o.out_dir << "/results.json, " << o.out_dir << "/report.md, "
              << o.out_dir << "/report.html, " << o.out_dir << "/figures/ and " << o.out_dir << "/replays/\n";
    for (const auto& c : results.at("claims")) {
      if (!c.at("pass").get<bool>())
        std::cout << "  FAIL " << c.at("id").get<std::string>()
                  << (c.at("documented").get<bool>() ? " (documented)" : " (UNEXPECTED)") << "\n";
    }
    std::cout << reproduce_verdict_line(results) << "\n";
  }
}
}  // namespace

void setup_reproduce(CLI::App& app) {
  auto opt = std::make_shared<ReproduceOptions>();
  auto* sub = app.add_subcommand("reproduce", "Run every study and compare with the paper's claims");
  add_output_folder_option(*sub, "--out", opt->out_dir, "Output folder")->capture_default_str();
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_reproduce(*opt); });
}

}  // namespace wheelleg::cli
