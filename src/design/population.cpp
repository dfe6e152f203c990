// Stair populations (see design/population.hpp).
#include "wheelleg/design/population.hpp"

#include <cmath>
#include <filesystem>
#include <random>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/studies/study.hpp"
#include "wheelleg/units.hpp"

namespace wheelleg::design {

double Population::total_weight() const {
  double w = 0;
  for (const auto& s : stairs) w += s.weight;
  return w;
}

double unit_draw(std::uint64_t u) { return static_cast<double>(u >> 11) * (1.0 / 9007199254740992.0); }

namespace {

// Stair sizes: every command's bounds (models/stair.hpp), through the problem reader.
using SizeReader = double (*)(const io::JsonNode&);
constexpr SizeReader kTread = &problem_stair_tread;
constexpr SizeReader kRiser = &problem_stair_riser;

struct Interval {
  double lo = 0, hi = 0;
};

Interval size_pair(const io::JsonNode& n, SizeReader size) {
  (void)n.numbers(2);
  const Interval v{size(n.at(0)), size(n.at(1))};
  if (v.lo > v.hi) n.fail_expected("[lo, hi] with lo <= hi");
  return v;
}

Interval positive_pair(const io::JsonNode& n) {
  const auto v = n.numbers(2);
  if (!(v[0] > 0) || v[1] > kMaxLength_mm || v[0] > v[1])
    n.fail_expected("[lo, hi] with 0 < lo <= hi <= " + io::format_number(kMaxLength_mm) + " mm");
  return {v[0], v[1]};
}

struct Rule {
  bool present = false;
  Interval range;
  double max_pitch_rad = 0;  ///< 0: no pitch limit
  bool holds(double tread, double riser) const {
    if (max_pitch_rad > 0 && std::atan2(riser, tread) > max_pitch_rad + 1e-12) return false;
    if (!present) return true;
    const double v = 2 * riser + tread;
    return v >= range.lo - 1e-9 && v <= range.hi + 1e-9;
  }
};

Rule rule_of(const io::JsonNode& parent) {
  Rule r;
  if (parent.has("rule_2r_plus_g_mm")) {
    r.present = true;
    r.range = positive_pair(parent.at("rule_2r_plus_g_mm"));
  }
  if (parent.has("max_pitch_deg")) r.max_pitch_rad = parent.at("max_pitch_deg").number_in(1, 89) * 3.14159265358979323846 / 180.0;
  return r;
}

std::size_t count_checked(const io::JsonNode& n, std::size_t have, std::size_t add) {
  if (have + add > kMaxPopulation)
    n.fail("population larger than the limit of " + std::to_string(kMaxPopulation) + " stairs");
  return have + add;
}

void append_list(const io::JsonNode& spec, Population& pop) {
  spec.only_keys({"kind", "stairs"});
  const auto arr = spec.at("stairs");
  count_checked(arr, pop.stairs.size(), arr.size());
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const auto s = arr.at(i);
    s.only_keys({"id", "tread_mm", "riser_mm", "weight"});
    PopulationStair st;
    st.id = s.has("id") ? s.at("id").string() : "s" + std::to_string(i);
    st.tread_mm = kTread(s.at("tread_mm"));
    st.riser_mm = kRiser(s.at("riser_mm"));
    st.weight = s.has("weight") ? s.at("weight").number_in(1e-12, 1e6) : 1.0;
    pop.stairs.push_back(st);
  }
}

struct Axis {
  double from = 0, step = 0;
  std::size_t count = 0;
};
Axis axis_of(const io::JsonNode& n, SizeReader size) {
  n.only_keys({"from", "to", "step"});
  const double a = size(n.at("from")), b = size(n.at("to")), st = n.at("step").positive();
  if (a > b) n.at("from").fail_expected("a value <= /to");
  const double c = std::floor((b - a) / st + 1e-9) + 1;
  if (c > static_cast<double>(kMaxPopulation)) n.fail("more than " + std::to_string(kMaxPopulation) + " grid values");
  return {a, st, static_cast<std::size_t>(c)};
}

void append_grid(const io::JsonNode& spec, Population& pop) {
  spec.only_keys({"kind", "tread_mm", "riser_mm", "rule_2r_plus_g_mm", "max_pitch_deg"});
  const Axis t = axis_of(spec.at("tread_mm"), kTread), r = axis_of(spec.at("riser_mm"), kRiser);
  if (static_cast<double>(t.count) * static_cast<double>(r.count) > static_cast<double>(kMaxPopulation))
    spec.fail("grid of " + std::to_string(t.count) + " x " + std::to_string(r.count) +
              " stairs exceeds the limit of " + std::to_string(kMaxPopulation));
  const Rule rule = rule_of(spec);
  std::size_t k = 0;
  for (std::size_t i = 0; i < t.count; ++i)
    for (std::size_t j = 0; j < r.count; ++j) {
      const double tread = t.from + t.step * static_cast<double>(i), riser = r.from + r.step * static_cast<double>(j);
      if (!rule.holds(tread, riser)) continue;
      count_checked(spec, pop.stairs.size(), 1);
      pop.stairs.push_back({"g" + std::to_string(k++), tread, riser, 1.0});
    }
}

void append_sampled(const io::JsonNode& spec, Population& pop) {
  spec.only_keys({"kind", "seed", "count", "regions"});
  const auto seed = static_cast<std::uint64_t>(spec.at("seed").integer_in(0, 2000000000));
  const int count = spec.at("count").integer_in(1, static_cast<int>(kMaxPopulation));
  count_checked(spec.at("count"), pop.stairs.size(), static_cast<std::size_t>(count));
  struct Region {
    std::string name;
    double weight;
    Interval tread, riser;
    Rule rule;
  };
  std::vector<Region> regions;
  const auto rs = spec.at("regions");
  if (rs.size() == 0) rs.fail_expected("at least one region");
  double total = 0;
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const auto r = rs.at(i);
    r.only_keys({"name", "weight", "tread_mm", "riser_mm", "rule_2r_plus_g_mm", "max_pitch_deg", "source"});
    if (r.has("source")) r.at("source").string();
    Region g{r.at("name").string(), r.has("weight") ? r.at("weight").number_in(1e-12, 1e6) : 1.0,
             size_pair(r.at("tread_mm"), kTread), size_pair(r.at("riser_mm"), kRiser), rule_of(r)};
    total += g.weight;
    regions.push_back(g);
  }
  std::mt19937_64 rng(seed);
  for (int i = 0; i < count; ++i) {
    const double pick = unit_draw(rng()) * total;
    std::size_t ri = 0;
    for (double acc = regions[0].weight; ri + 1 < regions.size() && pick >= acc; acc += regions[++ri].weight) {
    }
    const Region& g = regions[ri];
    bool ok = false;
    double tread = 0, riser = 0;
    for (int k = 0; k < kMaxRejections && !ok; ++k) {
      tread = g.tread.lo + (g.tread.hi - g.tread.lo) * unit_draw(rng());
      riser = g.riser.lo + (g.riser.hi - g.riser.lo) * unit_draw(rng());
      ok = g.rule.holds(tread, riser);
    }
    if (!ok)
      rs.at(ri).fail("the 2R + G rule leaves no room in this region's box (" + std::to_string(kMaxRejections) +
                     " draws rejected)");
    pop.stairs.push_back({g.name + "#" + std::to_string(i), tread, riser, 1.0});
  }
}

void append_spec(const io::JsonNode& spec, const std::string& base_dir, double scale, Population& pop, int depth);

void append_file(const io::JsonNode& spec, const std::string& base_dir, double scale, Population& pop, int depth) {
  spec.only_keys({"file", "population", "weight"});
  const std::string file = spec.at("file").string();
  const std::string key = spec.at("population").string();
  std::string text, label = file;
  std::error_code ec;
  const std::filesystem::path disk = base_dir.empty() ? std::filesystem::path(file) : std::filesystem::path(base_dir) / file;
  if (std::filesystem::is_regular_file(disk, ec)) {
    text = io::read_text_file(disk.string());
    label = disk.string();
  } else if (auto b = builtin_file(file)) {
    text = std::string(*b);
  } else {
    spec.at("file").fail("neither a readable stair file nor a built-in one (data/stairs/*.json)");
  }
  const nlohmann::json doc = io::parse_json_text(text, label);
  const io::JsonNode root(doc, label);
  root.only_keys({"schema", "name", "description", "sources", "derivation", "populations"});
  root.at("schema").string_of({"wheelleg.stairs/1"});
  const auto pops = root.at("populations");
  if (!pops.has(key)) {
    std::string known;
    for (const auto& k : pops.keys()) known += (known.empty() ? "" : ", ") + k;
    spec.at("population").fail_expected("a population of " + label + " (" + known + ")");
  }
  const auto p = pops.at(key);
  // A named population carries its own description and derivation.
  append_spec(p, base_dir, scale, pop, depth + 1);
}

void append_spec(const io::JsonNode& spec, const std::string& base_dir, double scale, Population& pop, int depth) {
  if (depth > 8) spec.fail("population nesting deeper than 8 levels");
  spec.require_object();
  const std::size_t first = pop.stairs.size();
  if (spec.has("file")) {
    append_file(spec, base_dir, scale, pop, depth);
    return;
  }
  // Named populations in a stair file may carry a description and a derivation; strip them.
  nlohmann::json body = spec.raw();
  body.erase("description");
  body.erase("derivation");
  const io::JsonNode n(body, spec.file(), spec.pointer());
  const std::string kind = n.at("kind").string_of({"list", "grid", "sampled", "union"});
  if (kind == "list") append_list(n, pop);
  else if (kind == "grid") append_grid(n, pop);
  else if (kind == "sampled") append_sampled(n, pop);
  else {
    n.only_keys({"kind", "parts"});
    const auto parts = n.at("parts");
    if (parts.size() == 0) parts.fail_expected("at least one part");
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const auto part = parts.at(i);
      const double w = part.has("weight") ? part.at("weight").number_in(1e-12, 1e6) : 1.0;
      nlohmann::json inner = part.raw();
      inner.erase("weight");
      const io::JsonNode in(inner, part.file(), part.pointer());
      const std::size_t before = pop.stairs.size();
      append_spec(in, base_dir, 1.0, pop, depth + 1);
      for (std::size_t k = before; k < pop.stairs.size(); ++k) {
        pop.stairs[k].weight *= w;
        pop.stairs[k].id = "p" + std::to_string(i) + ":" + pop.stairs[k].id;
      }
    }
  }
  for (std::size_t k = first; k < pop.stairs.size(); ++k) pop.stairs[k].weight *= scale;
}

}  // namespace

Population parse_population(const io::JsonNode& spec, const std::string& base_dir) {
  Population pop;
  spec.require_object();
  pop.label = spec.has("file") ? spec.at("file").string() + "#" + spec.at("population").string()
                               : "inline " + spec.at("kind").string();
  append_spec(spec, base_dir, 1.0, pop, 0);
  if (pop.stairs.empty()) spec.fail("the population has no stairs (a 2R + G rule removed every grid point?)");
  return pop;
}

}  // namespace wheelleg::design
