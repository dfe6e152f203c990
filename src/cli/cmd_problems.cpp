// wheelleg problems [--json]
//
// Lists the built-in problems (problems/*.json, embedded in the binary): `wheelleg run NAME`
// runs one from any directory.
#include <iostream>
#include <memory>

#include "common.hpp"
#include "wheelleg/studies/study.hpp"

namespace wheelleg::cli {

namespace {
struct ProblemsOptions {
  bool json = false;
};

void run_problems(const ProblemsOptions& o) {
  const auto list = builtin_problems();
  if (o.json) {
    nlohmann::json j = {{"problems", nlohmann::json::array()}};
    for (const auto& p : list)
      j["problems"].push_back({{"name", p.name},
                               {"study", p.study},
                               {"robot", p.robot},
                               {"compare_with_paper", p.compare_with_paper},
                               {"description", p.description}});
    print_json(j);
    return;
  }
  std::size_t width = 0;
  for (const auto& p : list) width = std::max(width, p.name.size());
  for (const auto& p : list) {
    // One line each: the description up to its first sentence end or parenthesis.
    std::string d = p.description.substr(0, p.description.find_first_of(":(;"));
    while (!d.empty() && (d.back() == ' ' || d.back() == '.')) d.pop_back();
    std::cout << p.name << std::string(width + 2 - p.name.size(), ' ') << (p.compare_with_paper ? "[paper] " : "        ")
              << d << "\n";
  }
}
}  // namespace

void setup_problems(CLI::App& app) {
  auto opt = std::make_shared<ProblemsOptions>();
  auto* sub = app.add_subcommand("problems", "List the built-in problems, one line each (run one with `wheelleg run NAME`)");
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_problems(*opt); });
}

}  // namespace wheelleg::cli
