// Design optimisation (issue 13): populations, design variables, evaluation, determinism across
// thread counts, and the shard/merge equality.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "wheelleg/design/optimize.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/pro3_wheel.hpp"
#include "wheelleg/solvers/climb_plan.hpp"
#include "wheelleg/studies/pro_rim_studies.hpp"

namespace {
using namespace wheelleg;
using design::Metric;

design::Population population(const nlohmann::json& spec) {
  return design::parse_population(io::JsonNode(spec, "pop.json"), "");
}

nlohmann::json problem_doc(const std::string& robot, const nlohmann::json& parameters) {
  return {{"schema", "wheelleg.problem/1"}, {"study", "design"}, {"robot", robot}, {"parameters", parameters}};
}

design::LoadedProblem load(const std::string& robot, const nlohmann::json& parameters) {
  return design::load_design_problem_doc(problem_doc(robot, parameters), "p.json", "");
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

nlohmann::json small_pro3(int stairs_tread_step = 30) {
  return {{"variables", {{{"pointer", "/specifications/hip_to_hip_mm"}, {"lower", 430}, {"upper", 600}, {"unit", "mm"}},
                         {{"pointer", "/wheel_linkage/stroke_max_mm"}, {"lower", 40}, {"upper", 60}, {"unit", "mm"}}}},
          {"population", {{"kind", "grid"}, {"tread_mm", {{"from", 240}, {"to", 300}, {"step", stairs_tread_step}}},
                          {"riser_mm", {{"from", 120}, {"to", 165}, {"step", 45}}}}},
          {"objective", {{"metric", "mean_rmse_mm"}, {"sense", "minimize"}}},
          {"constraints", {{{"metric", "climbable_fraction"}, {"sense", ">="}, {"limit", 0.5}}}}};
}

nlohmann::json rim_params() {
  const auto& rim = io::parse_json_text(R"({
    "min_clearance_mm": 1, "max_radius_mm": 130, "reach_band_mm": 2, "actuator_min_mm": 100, "actuator_max_mm": 130,
    "transmission_min_deg": 40, "transmission_max_deg": 140, "min_lever_arm_mm": 40})", "t");
  return {{"variables", {{{"pointer", "/rim_transform/centre_rod_mm"}, {"lower", 30}, {"upper", 80}, {"unit", "mm"}},
                         {{"pointer", "/rim_transform/open_rod_mm"}, {"lower", 105}, {"upper", 130}, {"unit", "mm"}}}},
          {"objective", {{"metric", "rim_arc_mm"}, {"sense", "maximize"}}},
          {"constraints", {{{"metric", "leg_max_radius_mm"}, {"sense", "<="}, {"limit", 130}}}},
          {"pareto", {{"metric", "leg_max_radius_mm"}, {"sense", "minimize"}, {"from", 120}, {"to", 130}}},
          {"rim", {{"limits", rim}, {"path_steps", 4}}},
          {"solver", {{"global", "GN_ISRES"}, {"global_evaluations", 30}, {"local", "LN_COBYLA"},
                      {"local_evaluations", 20}, {"seeds", {3, 4}}}}};
}

// ------------------------------------------------------------------ populations

TEST(DesignPopulation, ListGridAndRules) {
  auto p = population({{"kind", "list"}, {"stairs", {{{"id", "a"}, {"tread_mm", 300}, {"riser_mm", 150}, {"weight", 2}}}}});
  ASSERT_EQ(p.stairs.size(), 1u);
  EXPECT_DOUBLE_EQ(p.total_weight(), 2);
  auto g = population({{"kind", "grid"}, {"tread_mm", {{"from", 240}, {"to", 300}, {"step", 20}}},
                       {"riser_mm", {{"from", 135}, {"to", 165}, {"step", 15}}}});
  EXPECT_EQ(g.stairs.size(), 12u);
  // 2R + G in [600, 620]: only the points that satisfy it stay.
  auto r = population({{"kind", "grid"}, {"tread_mm", {{"from", 240}, {"to", 300}, {"step", 20}}},
                       {"riser_mm", {{"from", 135}, {"to", 165}, {"step", 15}}}, {"rule_2r_plus_g_mm", {600, 620}}});
  ASSERT_FALSE(r.stairs.empty());
  EXPECT_LT(r.stairs.size(), 12u);
  for (const auto& s : r.stairs) {
    EXPECT_GE(2 * s.riser_mm + s.tread_mm, 600 - 1e-9);
    EXPECT_LE(2 * s.riser_mm + s.tread_mm, 620 + 1e-9);
  }
}

TEST(DesignPopulation, SampledIsReproducibleAndObeysEachCode) {
  const nlohmann::json spec = {{"file", "data/stairs/building_codes.json"}, {"population", "all_codes_1000"}};
  const auto a = population(spec), b = population(spec);
  ASSERT_EQ(a.stairs.size(), 1000u);
  for (std::size_t i = 0; i < a.stairs.size(); ++i) {
    EXPECT_EQ(a.stairs[i].tread_mm, b.stairs[i].tread_mm);
    EXPECT_EQ(a.stairs[i].riser_mm, b.stairs[i].riser_mm);
  }
  // Each stair lies in its region's box and obeys its rules (checked from the file's own figures).
  const auto doc = io::parse_json_text(builtin_file_or_throw("data/stairs/building_codes.json"), "codes");
  int regions_seen = 0;
  for (const auto& reg : doc.at("populations").at("all_codes_1000").at("regions")) {
    const std::string name = reg.at("name");
    int n = 0;
    for (const auto& s : a.stairs) {
      if (s.id.rfind(name + "#", 0) != 0) continue;
      ++n;
      EXPECT_GE(s.tread_mm, reg.at("tread_mm")[0].get<double>());
      EXPECT_LE(s.tread_mm, reg.at("tread_mm")[1].get<double>());
      EXPECT_GE(s.riser_mm, reg.at("riser_mm")[0].get<double>());
      EXPECT_LE(s.riser_mm, reg.at("riser_mm")[1].get<double>());
      if (reg.contains("rule_2r_plus_g_mm")) {
        EXPECT_GE(2 * s.riser_mm + s.tread_mm, reg.at("rule_2r_plus_g_mm")[0].get<double>() - 1e-9);
        EXPECT_LE(2 * s.riser_mm + s.tread_mm, reg.at("rule_2r_plus_g_mm")[1].get<double>() + 1e-9);
      }
      if (reg.contains("max_pitch_deg")) {
        EXPECT_LE(std::atan2(s.riser_mm, s.tread_mm) * 180 / 3.14159265358979323846, reg.at("max_pitch_deg").get<double>() + 1e-9);
      }
    }
    // Six equally weighted regions: about 1000 / 6 each (binomial, 5 sigma about 60).
    EXPECT_NEAR(n, 1000.0 / 6, 60) << name;
    ++regions_seen;
  }
  EXPECT_EQ(regions_seen, 6);
}

TEST(DesignPopulation, UnionScalesWeightsAndErrorsNamePointers) {
  auto u = population({{"kind", "union"},
                       {"parts", {{{"file", "data/stairs/paper_stairs.json"}, {"population", "five"}, {"weight", 3}},
                                  {{"kind", "list"}, {"stairs", {{{"tread_mm", 280}, {"riser_mm", 170}}}}}}}});
  ASSERT_EQ(u.stairs.size(), 6u);
  EXPECT_DOUBLE_EQ(u.total_weight(), 16);
  EXPECT_NE(error_of([] { population({{"kind", "list"}, {"stairs", {{{"tread_mm", -1}, {"riser_mm", 150}}}}}); })
                .find("pop.json: /stairs/0/tread_mm"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              population({{"kind", "grid"}, {"tread_mm", {{"from", 10}, {"to", 2000}, {"step", 0.01}}},
                          {"riser_mm", {{"from", 10}, {"to", 1000}, {"step", 1}}}});
            }).find("exceeds the limit"),
            std::string::npos);
  EXPECT_NE(error_of([] { population({{"file", "data/stairs/paper_stairs.json"}, {"population", "six"}}); })
                .find("/population"),
            std::string::npos);
}

// ------------------------------------------------------------------ variables and candidates

TEST(DesignProblem, VariablesArePointersWithUnitsAndValidation) {
  auto p = small_pro3();
  p["variables"][0]["pointer"] = "/specifications/no_such_key_mm";
  EXPECT_NE(error_of([&] { load("swhegpro3", p); }).find("p.json: /parameters/variables/0/pointer"), std::string::npos);
  p = small_pro3();
  p["variables"][1]["unit"] = "deg";
  EXPECT_NE(error_of([&] { load("swhegpro3", p); }).find("/parameters/variables/1/unit"), std::string::npos);
  // A labelled assumption: its "value" is patched.
  const auto lp = load("swhegpro3", small_pro3());
  EXPECT_EQ(lp.problem.variables[1].paper_value, 50);
  const Robot r = design::apply_candidate(lp.problem, {500, 50.5});
  EXPECT_EQ(r.specs.hip_to_hip_mm, 500);
  EXPECT_EQ(r.pro3->stroke_max_mm, 50.5);
  // Past 50.51 mm the pivoted spokes would open beyond their stop theta0: no such wheel.
  EXPECT_NE(error_of([&] { design::apply_candidate(lp.problem, {500, 55}); }).find("opening stop theta0"), std::string::npos);
  // The robot file's own validation runs on every candidate and names the pointer.
  auto q = small_pro3();
  q["variables"][1]["lower"] = -10;
  const auto lq = load("swhegpro3", q);
  EXPECT_NE(error_of([&] { design::apply_candidate(lq.problem, {500, -5}); }).find("candidate: /wheel_linkage/stroke_max_mm"),
            std::string::npos);
  const auto m = design::evaluate_candidate(lq.problem, {500, -5}, lq.problem.reported_metrics(), 1);
  EXPECT_FALSE(m.valid);
  EXPECT_NE(m.error.find("/wheel_linkage/stroke_max_mm"), std::string::npos);
}

TEST(DesignProblem, PopulationMetricsAgreeWithThePerStairDecision) {
  const auto lp = load("swhegpro3", small_pro3());
  const auto& pb = lp.problem;
  const auto m = design::evaluate_metrics(pb, pb.paper_robot, pb.reported_metrics(), 2);
  ASSERT_TRUE(m.valid) << m.error;
  ASSERT_EQ(m.stairs.size(), pb.population->stairs.size());
  double ok = 0, rmse = 0, least = 1e300;
  for (std::size_t i = 0; i < m.stairs.size(); ++i) {
    const auto& s = pb.population->stairs[i];
    // The per-stair decision is choose_extension's, at the robot's wheelbase.
    const auto ch = choose_extension(pb.paper_robot, s.tread_mm, s.riser_mm, RodObjective::TAim);
    EXPECT_EQ(m.stairs[i].verdict, ch.climb.status);
    EXPECT_DOUBLE_EQ(m.stairs[i].extension_mm, ch.extension_mm);
    if (ch.climb.status == "ok") {
      ok += 1;
      rmse += ch.pitch.centre_rmse_mm;
      least = std::min(least, ch.climb.least_clearance_mm);
    }
  }
  ASSERT_GT(ok, 0);
  EXPECT_NEAR(*m.value(Metric::ClimbableFraction), ok / static_cast<double>(m.stairs.size()), 1e-12);
  EXPECT_NEAR(*m.value(Metric::MeanRmse), rmse / ok, 1e-9);
  EXPECT_NEAR(*m.value(Metric::LeastClearance), least, 1e-12);
  const Pro3Wheel open = make_pro3_wheel(*pb.paper_robot.pro3, pb.paper_robot.pro3->stroke_max_mm);
  EXPECT_NEAR(*m.value(Metric::WheelInterference), 510 - 2 * open.max_radius_mm, 1e-9);
}

TEST(DesignProblem, RimMetricsMatchTheRimStudyAtThePaperDesign) {
  const auto lp = load("swhegpro", rim_params());
  const auto& pb = lp.problem;
  const auto m = design::evaluate_metrics(pb, pb.paper_robot, pb.reported_metrics(), 1);
  ASSERT_TRUE(m.valid) << m.error;
  // The rim_compliance study's paper design at the robot file's full stroke, evaluated there.
  const RimSetup s = load_rim_setup("");
  const RimEvaluation e = evaluate_rim_design(s.problem, s.paper_full_stroke);
  EXPECT_NEAR(*m.value(Metric::RimArc), e.objective_mm, 1e-9);
  EXPECT_NEAR(*m.value(Metric::LegMaxRadius), e.leg_max_radius_mm, 1e-9);
}

// ------------------------------------------------------------------ determinism, shards

TEST(DesignEvaluation, IdenticalAtAnyThreadCount) {
  auto p = small_pro3(20);
  const auto lp = load("swhegpro3", p);
  const auto& pb = lp.problem;
  auto dump = [&](int threads) {
    const auto m = design::evaluate_metrics(pb, pb.paper_robot, pb.reported_metrics(), threads);
    std::string s = io::dump_json(design::metrics_json(m, pb.reported_metrics()));
    for (const auto& o : m.stairs)
      s += o.verdict + io::format_number(o.centre_rmse_mm, 17) + io::format_number(o.least_clearance_mm, 17) +
           io::format_number(o.extension_mm, 17);
    return s;
  };
  const std::string serial = dump(1);
  EXPECT_EQ(serial, dump(2));
  EXPECT_EQ(serial, dump(3));
  EXPECT_EQ(serial, dump(16));
}

TEST(DesignOptimize, RunAllIsIdenticalAtAnyThreadCountAndHonest) {
  auto p = small_pro3();
  p["solver"] = {{"global_evaluations", 6}, {"local_evaluations", 4}, {"population_size", 3}, {"seeds", {7}}};
  const auto lp = load("swhegpro3", p);
  design::RunOptions o;
  o.threads = 1;
  const auto a = design::run_all(lp, o);
  o.threads = 2;
  const auto b = design::run_all(lp, o);
  EXPECT_EQ(a.files, b.files);
  const auto& s = a.result.at("solver");
  EXPECT_EQ(s.at("evaluations").get<int>(), 10);
  // 4 local evaluations cannot converge: the status must say so.
  EXPECT_EQ(s.at("status"), "MAXEVAL_REACHED");
  EXPECT_FALSE(s.at("converged").get<bool>());
}

TEST(DesignOptimize, MergedShardsGiveTheUnshardedBytes) {
  const auto lp = load("swhegpro", rim_params());
  design::RunOptions o;
  o.threads = 1;
  o.pareto_points = 3;  // 2 seeds x (1 + 3 points) = 8 tasks
  const auto serial = design::run_all(lp, o);
  ASSERT_TRUE(serial.files.count("pareto.svg"));
  ASSERT_TRUE(serial.files.count("design.json"));
  std::vector<std::pair<std::string, nlohmann::json>> parts;
  for (int k = 3; k >= 1; --k) {  // any order
    o.shard = design::Shard{k, 3};
    // Through text, as the files travel between machines.
    parts.emplace_back("s" + std::to_string(k), io::parse_json_text(io::dump_json(design::run_shard(lp, o)), "s"));
  }
  const auto merged = design::merge_partials(parts, 2);
  EXPECT_EQ(merged.files, serial.files);
  // A missing shard and a shard from another run are refused.
  auto missing = parts;
  missing.pop_back();
  EXPECT_NE(error_of([&] { design::merge_partials(missing, 1); }).find("is missing"), std::string::npos);
  auto other = parts;
  other[0].second["problem_sha256"] = "0";
  EXPECT_NE(error_of([&] { design::merge_partials(other, 1); }).find("different runs"), std::string::npos);
}

TEST(DesignOptimize, ShardedPopulationEvaluationMerges) {
  const auto lp = load("swhegpro3", small_pro3(20));
  design::RunOptions o;
  o.evaluate_only = true;
  o.threads = 2;
  const auto serial = design::run_all(lp, o);
  std::vector<std::pair<std::string, nlohmann::json>> parts;
  for (int k = 1; k <= 4; ++k) {
    o.shard = design::Shard{k, 4};
    o.threads = 1;
    parts.emplace_back("e" + std::to_string(k), io::parse_json_text(io::dump_json(design::run_shard(lp, o)), "e"));
  }
  EXPECT_EQ(design::merge_partials(parts, 1).files, serial.files);
}

TEST(DesignOptimize, RimOptimumIsFeasibleAndNoWorseThanThePaper) {
  auto p = rim_params();
  p.erase("pareto");
  const auto lp = load("swhegpro", p);
  design::RunOptions o;
  const auto r = design::run_all(lp, o).result;
  ASSERT_TRUE(r.at("feasible").get<bool>());
  EXPECT_LE(r.at("optimum").at("metrics").at("leg_max_radius_mm").get<double>(), 130 + 1e-6);
  const auto& paper = r.at("paper_design").at("metrics");
  if (paper.at("leg_max_radius_mm").get<double>() <= 130) {
    EXPECT_GE(r.at("optimum").at("metrics").at("rim_arc_mm").get<double>(), paper.at("rim_arc_mm").get<double>() - 1e-9);
  }
}

TEST(DesignOptimize, ShardParsing) {
  EXPECT_EQ(design::parse_shard("--shard", "2/4").index, 2);
  for (const char* bad : {"0/4", "5/4", "a/b", "3", "1/0", "-1/2", "1/1000000"})
    EXPECT_NE(error_of([&] { design::parse_shard("--shard", bad); }).find("--shard"), std::string::npos) << bad;
}

}  // namespace
