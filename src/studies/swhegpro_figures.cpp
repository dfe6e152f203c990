// Figures of the "swhegpro_sim" study (issue 20): J(t) per mode and terrain, four against
// six modules, the stairs, the step scan and SR against the energy table. Plotted by gnuplot
// from the CSV written here, from the study's result only (studies/figures.hpp).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "wheelleg/io/gnuplot.hpp"
#include "wheelleg/io/outline_writer.hpp"
#include "wheelleg/studies/swhegpro_sim_studies.hpp"

namespace wheelleg {

namespace {

std::string f4(double v) { return io::fixed(v, 4); }

/// The J(t) series of a run of the study's result, or nullptr.
const nlohmann::json* find_series(const nlohmann::json& res, const std::string& mode, int modules, const std::string& terrain_prefix) {
  for (const auto& s : res.at("J_series"))
    if (s.at("mode") == mode && s.at("modules") == modules && s.at("terrain").get<std::string>().rfind(terrain_prefix, 0) == 0) return &s;
  return nullptr;
}

struct Curve {
  std::string title;
  const nlohmann::json* series;
};

/// A column name for a curve: its panel's and its own title, lower case, letters and digits
/// joined by single '_' ("uneven:1 (heightfield)", "RHex, 4 modules" -> uneven_1_heightfield_rhex_4_modules).
std::string column_name(const std::string& panel, const std::string& curve) {
  std::string out;
  for (char c : panel + " " + curve) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u)) out += static_cast<char>(std::tolower(u));
    else if (!out.empty() && out.back() != '_') out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

/// CSV t_s,<panel 1 curve 1>,<panel 1 curve 2>,...,<panel 2 curve 1>,... (empty cells where a
/// curve is shorter): every panel's data in the one CSV beside the SVG.
std::string series_csv(const std::vector<std::pair<std::string, std::vector<Curve>>>& panels) {
  std::string csv = "t_s";
  std::size_t n = 0;
  double dt = 0.05;
  std::vector<const nlohmann::json*> cols;
  for (const auto& [title, curves] : panels)
    for (const auto& c : curves) {
      csv += "," + column_name(title, c.title);
      cols.push_back(c.series);
      if (c.series) n = std::max(n, c.series->at("J_deg").size()), dt = c.series->at("dt_s").get<double>();
    }
  csv += "\n";
  for (std::size_t i = 0; i < n; ++i) {
    csv += f4(dt * static_cast<double>(i));
    for (const auto* c : cols) {
      csv += ",";
      if (c && i < c->at("J_deg").size()) csv += f4(c->at("J_deg")[i].get<double>());
    }
    csv += "\n";
  }
  return csv;
}

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#7f7f7f"};

/// One multiplot panel per (title, curves); J against time in the window.
Figure panels_figure(const std::string& name, const std::string& title, const std::string& caption,
                     const std::vector<std::pair<std::string, std::vector<Curve>>>& panels) {
  Figure fig;
  fig.name = name;
  fig.title = title;
  fig.caption = caption;
  const std::string csv = name + ".csv";
  fig.data.push_back({csv, series_csv(panels)});
  std::string script = io::gnuplot_figure_head(760, 300 * static_cast<int>(panels.size())) + "set multiplot layout " +
                       std::to_string(panels.size()) + ",1\nset key outside right top\nset xlabel 'time in the smoothness window (s)'\nset ylabel 'J (deg)'\n";
  std::size_t column = 2;
  for (const auto& [ptitle, curves] : panels) {
    script += "set title '" + ptitle + "'\nplot ";
    for (std::size_t c = 0; c < curves.size(); ++c)
      script += std::string(c ? ", \\\n  " : "") + "'" + csv + "' skip 1 using 1:" + std::to_string(column++) + " with lines lw 1.5 lc rgb '" +
                kColours[c % 6] + "' title '" + curves[c].title + "'";
    script += "\n";
  }
  script += "unset multiplot\n";
  fig.svg = io::run_gnuplot(script, fig.data);
  return fig;
}

Figure fig_step_scan(const nlohmann::json& step) {
  std::string csv = "mode,mode_index,height_mm,crossed\n";
  int idx = 0;
  std::string tics;
  for (const auto& m : step.at("modes")) {
    for (const auto& r : m.at("runs"))
      csv += m.at("mode").get<std::string>() + "," + std::to_string(idx) + "," + f4(r.at("height_mm").get<double>()) + "," +
             (r.at("status") == "climbed" ? "1" : "0") + "\n";
    tics += std::string(idx ? ", " : "") + "'" + m.at("mode").get<std::string>() + " mode' " + std::to_string(idx);
    ++idx;
  }
  Figure fig;
  fig.name = "swhegpro_step_scan";
  fig.title = "SWhegPro highest single step: the bisection of each legged mode (symmetric gait)";
  fig.caption = "Each point is one MuJoCo run at that step height (" + f4(step.at("resolution_mm").get<double>()) +
                " mm grid): crossed (every hub on the top landing) or not (tipped over, stalled, or the duration ran out); dashed: the "
                "paper's 'about 17.5 cm'.";
  fig.data = {{fig.name + ".csv", csv}};
  fig.svg = io::run_gnuplot(
      io::gnuplot_figure_head(760, 380) + "set xlabel 'step height (mm)'\nset lmargin 14\nset offsets 10, 10, 0, 0\nset ytics (" + tics + ")\nset yrange [-0.7:" +
          std::to_string(idx) + "-0.3]\nset key below\nset arrow from 175, graph 0 to 175, graph 1 nohead dt 2 lc rgb '#7f7f7f'\n"
          "plot '" + fig.name + ".csv' skip 1 using 3:($4 > 0 ? $2 : NaN) with points pt 7 ps 1.6 lc rgb '#2ca02c' title 'crossed', \\\n  '" +
          fig.name + ".csv' skip 1 using 3:($4 > 0 ? NaN : $2) with points pt 2 ps 1.6 lc rgb '#d62728' title 'not crossed'\n",
      fig.data);
  return fig;
}

Figure fig_sr(const nlohmann::json& energy) {
  std::string csv = "index,run,paper_sr,computed_sr\n", tics;
  int i = 0;
  for (const auto& r : energy) {
    const std::string label = r.at("mode").get<std::string>() + " " + r.at("terrain").get<std::string>().substr(0, r.at("terrain").get<std::string>().find(':'));
    csv += std::to_string(i) + "," + label + "," + f4(r.at("paper_sr").get<double>()) + "," +
           (r.at("specific_resistance").is_number() ? f4(r.at("specific_resistance").get<double>()) : std::string("")) + "\n";
    tics += std::string(i ? ", " : "") + "'" + label + "' " + std::to_string(i);
    ++i;
  }
  Figure fig;
  fig.name = "swhegpro_sr";
  fig.title = "SWhegPro specific resistance per mode and terrain: MuJoCo (mechanical) against the energy table (battery)";
  fig.caption = "SR = P / (M g v) at the paper's measured speed of each run. Computed: the motors' mean positive mechanical power; "
                "paper: the power meter's battery power (wheeled rows for wheel mode, legged rows for both legged modes). Log scale.";
  fig.data = {{fig.name + ".csv", csv}};
  fig.svg = io::run_gnuplot(
      io::gnuplot_figure_head(760, 420) + "set logscale y\nset ylabel 'specific resistance'\nset xtics (" + tics +
          ") rotate by -30\nset xrange [-0.5:" + std::to_string(i) + "-0.5]\nset key below\n"
          "plot '" + fig.name + ".csv' skip 1 using 1:3 with points pt 5 ps 1.5 lc rgb '#7f7f7f' title 'paper (battery power)', \\\n  '" +
          fig.name + ".csv' skip 1 using 1:4 with points pt 7 ps 1.5 lc rgb '#1f77b4' title 'MuJoCo (mechanical power)'\n",
      fig.data);
  return fig;
}

}  // namespace

std::vector<Figure> swhegpro_sim_figures(const nlohmann::json& res) {
  std::vector<Figure> out;
  const std::string uneven = res.at("uneven").at(0).at("terrain").get<std::string>();
  auto three = [&](const std::string& terrain) {
    return std::vector<Curve>{{"wheel", find_series(res, "wheel", 6, terrain)},
                              {"RHex", find_series(res, "rhex", 6, terrain)},
                              {"SWheg", find_series(res, "swheg", 6, terrain)}};
  };
  out.push_back(panels_figure("swhegpro_J_ground", "SWhegPro J(t) in the three modes on flat and on uneven ground (MuJoCo, six modules)",
                              "J = sqrt(roll^2 + pitch^2 + yaw^2), yaw about its linear trend, over each run's smoothness window (after "
                              "the settling time), 20 Hz; legged modes in the tripod gait, 0.25 m/s.",
                              {{"flat ground", three("flat")}, {uneven + " (heightfield)", three(uneven)}}));
  auto fours = [&](const std::string& terrain) {
    return std::vector<Curve>{{"RHex, 4 modules", find_series(res, "rhex", 4, terrain)}, {"RHex, 6", find_series(res, "rhex", 6, terrain)},
                              {"SWheg, 4 modules", find_series(res, "swheg", 4, terrain)}, {"SWheg, 6", find_series(res, "swheg", 6, terrain)}};
  };
  out.push_back(panels_figure("swhegpro_J_modules", "SWhegPro J(t) with four and with six modules in leg mode (MuJoCo)",
                              "Four modules: a front and a rear pair at the same pitch (the tripod phases make a trot); six: the robot.",
                              {{"flat ground", fours("flat")}, {uneven, fours(uneven)}}));
  std::vector<std::pair<std::string, std::vector<Curve>>> stairs;
  for (const auto& s : res.at("stairs")) {
    const std::string t = s.at("rhex").at("terrain").get<std::string>();
    stairs.push_back({s.at("id").get<std::string>() + " " + t,
                      {{"RHex", find_series(res, "rhex", 6, t)}, {"SWheg", find_series(res, "swheg", 6, t)}}});
  }
  out.push_back(panels_figure("swhegpro_J_stairs", "SWhegPro J(t) climbing 300 x 120 and 300 x 80 mm stairs (MuJoCo, symmetric gait)",
                              "While the body centre is over the flight; J includes the slope (D_bar is J minus it).", stairs));
  out.push_back(fig_step_scan(res.at("step")));
  out.push_back(fig_sr(res.at("energy")));
  return out;
}

}  // namespace wheelleg
