// wheelleg merge DIR... --out DIR [--json] [--threads N]
//
// Reads every partial-K-of-N.json in the given folders (written by `optimize --shard K/N`),
// checks they belong to one run (same problem and robot file, same shard count, each shard
// once) and writes exactly the files the unsharded `optimize --out DIR` writes.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "common.hpp"
#include "wheelleg/design/optimize.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/atomic_file.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/json_reader.hpp"

namespace wheelleg::cli {

void print_design_summary(const nlohmann::json& result);

namespace {
struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out_dir;
  bool json = false;
  int threads = 0;
};

void run_merge(const MergeOptions& o) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const auto& d : o.dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) throw InputError("DIR: \"" + d + "\" is not a folder");
    std::vector<std::string> here;
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string n = e.path().filename().string();
      if (e.is_regular_file() && n.rfind("partial-", 0) == 0 && e.path().extension() == ".json") here.push_back(e.path().string());
    }
    std::sort(here.begin(), here.end());
    files.insert(files.end(), here.begin(), here.end());
  }
  if (files.empty()) throw InputError("DIR: no partial-K-of-N.json files in the given folders");
  if (files.size() > static_cast<std::size_t>(design::kMaxShards)) throw InputError("DIR: more than 100000 partial files");
  std::vector<std::pair<std::string, nlohmann::json>> partials;
  for (const auto& f : files) partials.emplace_back(f, io::parse_json_text(io::read_text_file(f), f));
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const design::RunOutput out = design::merge_partials(partials, threads);
  io::ensure_directory(o.out_dir);
  for (const auto& [name, content] : out.files) io::write_file_atomic(o.out_dir + "/" + name, content);
  if (o.json) print_json(out.result);
  else print_design_summary(out.result);
}
}  // namespace

void setup_merge(CLI::App& app) {
  auto opt = std::make_shared<MergeOptions>();
  auto* sub = app.add_subcommand("merge", "Combine the partial results of `optimize --shard K/N` into the unsharded files");
  sub->add_option("dirs", opt->dirs, "Folders holding partial-K-of-N.json files")->required();
  add_output_folder_option(*sub, "--out", opt->out_dir, "Folder for the merged files")->required();
  add_json_flag(*sub, opt->json);
  sub->add_option("--threads", opt->threads, "Threads for the final evaluations (default: all cores)")->check(CLI::Range(1, 256));
  sub->callback([opt]() { run_merge(*opt); });
}

}  // namespace wheelleg::cli
