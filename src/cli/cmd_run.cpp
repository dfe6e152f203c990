// wheelleg run PROBLEM.json [--out DIR] [--json]
#include <iostream>
#include <memory>
#include <optional>

#include "common.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/studies/study.hpp"

namespace wheelleg::cli {

namespace {
struct RunOptions {
  std::string problem;
  std::string out_dir;
  bool json = false;
};

void run_run(const RunOptions& o) {
  // The folder appears only when the study has succeeded: everything is staged beside it.
  std::optional<io::StagedFolder> stage;
  if (!o.out_dir.empty()) stage.emplace(o.out_dir);
  StudyOutput out = run_problem_file(o.problem, stage ? stage->path() : "");
  nlohmann::json claims = nlohmann::json::array();
  int passed = 0;
  for (const auto& c : out.claims) {
    claims.push_back(claim_to_json(c));
    passed += c.pass ? 1 : 0;
  }
  nlohmann::json doc = {{"problem", o.problem},
                        {"result", out.result},
                        {"compared_with_paper", out.compared_with_paper},
                        {"paper_comparison", out.paper_comparison},
                        {"claims", claims}};
  if (!o.out_dir.empty()) {
    io::write_file_atomic(stage->path() + "/result.json", io::dump_json(doc));
    stage->commit();
  }
  if (o.json) {
    print_json(doc);
  } else {
    std::cout << o.problem << ": done";
    if (!out.claims.empty()) std::cout << ", " << passed << " of " << out.claims.size() << " paper claims pass";
    if (!o.out_dir.empty()) std::cout << "; wrote " << o.out_dir << "/result.json";
    std::cout << "\n";
    if (!out.compared_with_paper) std::cout << "  paper comparison: " << out.paper_comparison << "\n";
    for (const auto& c : out.claims) {
      std::cout << "  " << (c.pass ? "pass " : "FAIL ") << c.id << ": computed "
                << text_json(c.computed_value) << ", paper " << text_json(c.paper_value) << "\n";
    }
  }
}
}  // namespace

void setup_run(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  auto* sub = app.add_subcommand("run", "Run one study described by a problem file");
  sub->add_option("problem", opt->problem,
                  "Problem file (JSON), or the name of a built-in problem (`wheelleg problems` lists them; "
                  "names work from any directory)")->required();
  add_output_folder_option(*sub, "--out", opt->out_dir, "Folder to write result.json (and study files) into");
  add_json_flag(*sub, opt->json);
  sub->callback([opt]() { run_run(*opt); });
}

}  // namespace wheelleg::cli
