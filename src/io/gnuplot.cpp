#include "wheelleg/io/gnuplot.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "wheelleg/io/atomic_file.hpp"

namespace wheelleg::io {

namespace fs = std::filesystem;

std::string gnuplot_svg_terminal(int width, int height) {
  return "set terminal svg size " + std::to_string(width) + "," + std::to_string(height) +
         " fixed enhanced font 'sans,12' background rgb 'white'\nset output '" + kGnuplotOutput + "'\n";
}

std::string gnuplot_figure_head(int width, int height) {
  return gnuplot_svg_terminal(width, height) +
         "set encoding utf8\nset datafile separator ','\nset grid lc rgb '#dddddd'\nset key box opaque\n";
}

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

std::string run_gnuplot(const std::string& script, const std::vector<std::pair<std::string, std::string>>& files) {
  std::string tmpl = (fs::temp_directory_path() / "wheelleg-gnuplot-XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("gnuplot: cannot create a temporary folder");
  const fs::path dir(tmpl);
  struct Cleanup {
    fs::path p;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(p, ec);
    }
  } cleanup{dir};
  // A signal while gnuplot runs removes the folder too (atomic_file.hpp's cleanup handlers).
  std::vector<TempPathGuard> guards;
  guards.emplace_back(dir.string(), true);
  for (const std::string& name : {std::string("plot.gp"), std::string("gnuplot.log"), std::string(kGnuplotOutput)})
    guards.emplace_back((dir / name).string(), false);
  for (const auto& f : files) guards.emplace_back((dir / f.first).string(), false);
  for (const auto& [name, content] : files) {
    std::ofstream out(dir / name, std::ios::binary);
    out << content;
  }
  {
    std::ofstream out(dir / "plot.gp", std::ios::binary);
    out << script;
  }
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot plot.gp >gnuplot.log 2>&1";
  const int rc = std::system(cmd.c_str());
  const std::string log = slurp(dir / "gnuplot.log");
  if (rc != 0 || !fs::exists(dir / kGnuplotOutput))
    throw std::runtime_error("gnuplot failed (is gnuplot-nox installed? scripts/install-deps.sh installs it): " + log);
  return slurp(dir / kGnuplotOutput);
}

}  // namespace wheelleg::io
