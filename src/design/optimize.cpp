// Design optimisation, Pareto fronts and the shard/merge split (see design/optimize.hpp).
#include "wheelleg/design/optimize.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include <nlopt.hpp>

#include "wheelleg/design/report.hpp"
#include "wheelleg/errors.hpp"
#include "wheelleg/io/builtin_data.hpp"
#include "wheelleg/io/json_out.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/io/sha256.hpp"
#include "wheelleg/solvers/wheelbase.hpp"

namespace wheelleg::design {

// ------------------------------------------------------------------ loading

nlohmann::json robot_document(const Robot& robot) {
  const std::string prefix = "builtin:";
  if (robot.source.rfind(prefix, 0) == 0) {
    const std::string path = "data/robots/" + robot.source.substr(prefix.size()) + ".json";
    return io::parse_json_text(builtin_file_or_throw(path), path);
  }
  return io::parse_json_text(io::read_text_file(robot.source), robot.source);
}

LoadedProblem load_design_problem_doc(const nlohmann::json& doc, const std::string& file, const std::string& base_dir) {
  const io::JsonNode root(doc, file);
  root.only_keys({"schema", "study", "description", "robot", "parameters", "compare_with_paper"});
  root.at("schema").string_of({"wheelleg.problem/1"});
  root.at("study").string_of({"design"});
  if (root.has("description")) root.at("description").string();
  // Every key is checked, even one `optimize` does not use (the paper comparison is `run`'s).
  if (root.has("compare_with_paper")) (void)root.at("compare_with_paper").boolean();
  LoadedProblem lp;
  lp.document = doc;
  lp.file = file;
  lp.base_dir = base_dir;
  std::string r;
  const Robot robot = io::load_robot_named_at(root.at("robot"), base_dir, &r);
  lp.robot_doc = robot_document(robot);
  lp.robot_label = io::is_builtin_robot(r) ? r + ".json" : r;
  lp.problem = parse_design_problem(root.at("parameters"), lp.robot_doc, lp.robot_label, base_dir);
  return lp;
}

LoadedProblem load_design_problem(const std::string& path_or_name) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path_or_name, ec)) {
    const auto text = io::read_text_file(path_or_name);
    const auto dir = std::filesystem::absolute(std::filesystem::path(path_or_name)).parent_path().string();
    return load_design_problem_doc(io::parse_json_text(text, path_or_name), path_or_name, dir);
  }
  const std::string builtin = "problems/" + path_or_name + ".json";
  if (auto text = builtin_file(builtin)) return load_design_problem_doc(io::parse_json_text(*text, builtin), builtin, "");
  throw InputError("PROBLEM: \"" + path_or_name + "\" is neither a readable file nor a built-in problem name");
}

// ------------------------------------------------------------------ tasks

std::vector<Task> make_tasks(const DesignProblem& pb, int pareto_points) {
  std::vector<Task> tasks;
  for (auto s : pb.solver.seeds) tasks.push_back({-1, s, std::nullopt});
  for (int p = 0; p < pareto_points; ++p) {
    const double eps = pb.pareto.from + (pb.pareto.to - pb.pareto.from) * p / (pareto_points - 1);
    for (auto s : pb.solver.seeds) tasks.push_back({p, s, eps});
  }
  return tasks;
}

Shard parse_shard(const std::string& flag, const std::string& text) {
  const auto slash = text.find('/');
  auto fail = [&]() -> Shard {
    throw InputError(flag + ": expected K/N with 1 <= K <= N <= " + std::to_string(kMaxShards) + ", got \"" + text + "\"");
  };
  if (slash == std::string::npos) return fail();
  const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
  auto digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 6 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
  };
  if (!digits(a) || !digits(b)) return fail();
  Shard s{std::stoi(a), std::stoi(b)};
  if (s.index < 1 || s.count < 1 || s.index > s.count || s.count > kMaxShards) return fail();
  return s;
}

std::string partial_name(const Shard& s) {
  return "partial-" + std::to_string(s.index) + "-of-" + std::to_string(s.count) + ".json";
}

namespace {

struct Scored {
  double f = kInvalidScore;           ///< minimised objective
  std::vector<double> g;              ///< constraint values, <= 0 feasible
  double violation = kInvalidScore;   ///< sum of max(0, g)
  bool feasible() const { return violation <= kFeasibleTol; }
};

struct TaskRun {
  const DesignProblem* pb = nullptr;
  const Task* task = nullptr;
  std::vector<Metric> needed;
  int threads = 1;
  int evaluations = 0;
  const std::function<void(std::size_t)>* progress = nullptr;
  std::vector<double> best_u;
  Scored best;
  bool have = false;
  std::vector<double> history;  ///< best feasible objective (metric units) after each evaluation; NaN before one

  std::vector<Constraint> constraints() const {
    std::vector<Constraint> c = pb->constraints;
    if (task->epsilon) c.push_back({pb->pareto.second.metric, !pb->pareto.second.maximize, *task->epsilon});
    return c;
  }
  std::vector<double> to_x(const std::vector<double>& u) const {
    std::vector<double> x(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
      const auto& v = pb->variables[i];
      x[i] = v.lower + std::clamp(u[i], 0.0, 1.0) * (v.upper - v.lower);
    }
    return x;
  }
  Scored score(const std::vector<double>& u) {
    ++evaluations;
    const DesignMetrics m = evaluate_candidate(*pb, to_x(u), needed, threads);
    Scored s;
    const auto cs = constraints();
    s.g.assign(cs.size(), kInvalidScore);
    const auto fv = m.valid ? m.value(pb->objective.metric) : std::nullopt;
    if (fv) {
      s.f = pb->objective.maximize ? -*fv : *fv;
      s.violation = 0;
      for (std::size_t j = 0; j < cs.size(); ++j) {
        const auto v = m.value(cs[j].metric);
        s.g[j] = !v ? kInvalidScore : (cs[j].at_most ? *v - cs[j].limit : cs[j].limit - *v);
        s.violation += std::max(0.0, s.g[j]);
      }
    }
    const bool better = !have || (s.feasible() && !best.feasible()) ||
                        (s.feasible() == best.feasible() &&
                         (s.feasible() ? s.f < best.f : s.violation < best.violation));
    if (better) best = s, best_u = u, have = true;
    const double h = best.feasible() ? (pb->objective.maximize ? -best.f : best.f) : std::numeric_limits<double>::quiet_NaN();
    history.push_back(h);
    if (progress && *progress) (*progress)(static_cast<std::size_t>(evaluations));
    return s;
  }
  // Cached last evaluation for the constraint callbacks of ISRES/COBYLA, which NLopt calls
  // at the same point right after the objective.
  std::vector<double> last_u;
  Scored last;
  const Scored& at(const std::vector<double>& u) {
    if (last_u.empty() || u != last_u) last = score(u), last_u = u;
    return last;
  }
  bool penalised = false;
};

struct ConstraintRef {
  TaskRun* run;
  std::size_t j;
};

double objective_cb(const std::vector<double>& u, std::vector<double>&, void* data) {
  auto* r = static_cast<TaskRun*>(data);
  const Scored& s = r->at(u);
  return r->penalised ? s.f + kPenaltyWeight * s.violation : s.f;
}
double constraint_cb(const std::vector<double>& u, std::vector<double>&, void* data) {
  auto* c = static_cast<ConstraintRef*>(data);
  return c->run->at(u).g[c->j];
}

nlopt::algorithm algorithm_of(const std::string& name) {
  if (name == "GN_ISRES") return nlopt::GN_ISRES;
  if (name == "GN_DIRECT_L") return nlopt::GN_DIRECT_L;
  if (name == "LN_COBYLA") return nlopt::LN_COBYLA;
  return nlopt::LN_BOBYQA;
}

struct PhaseResult {
  std::string status = "not_run";
  int evaluations = 0;
};

PhaseResult run_phase(TaskRun& run, const std::string& algorithm, int maxeval, std::vector<double> u0,
                      double xtol_rel, bool global) {
  PhaseResult pr;
  if (maxeval <= 0 || algorithm == "none") return pr;
  const std::size_t n = u0.size();
  const nlopt::algorithm a = algorithm_of(algorithm);
  nlopt::opt opt(a, static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  const bool native = a == nlopt::GN_ISRES || a == nlopt::LN_COBYLA;
  run.penalised = !native;
  run.last_u.clear();
  opt.set_min_objective(objective_cb, &run);
  std::vector<ConstraintRef> refs;
  const auto cs = run.constraints();
  refs.reserve(cs.size());
  if (native)
    for (std::size_t j = 0; j < cs.size(); ++j) {
      refs.push_back({&run, j});
      opt.add_inequality_constraint(constraint_cb, &refs.back(), kFeasibleTol);
    }
  opt.set_maxeval(maxeval);
  if (global) {
    if (a == nlopt::GN_ISRES) {
      nlopt::srand(run.task->seed);
      if (run.pb->solver.population_size > 0) opt.set_population(static_cast<unsigned>(run.pb->solver.population_size));
    }
  } else {
    opt.set_xtol_rel(xtol_rel);
    opt.set_initial_step(std::vector<double>(n, 0.05));
  }
  const int before = run.evaluations;
  double f = 0;
  try {
    pr.status = nlopt_result_name(static_cast<int>(opt.optimize(u0, f)));
  } catch (const nlopt::roundoff_limited&) {
    pr.status = "ROUNDOFF_LIMITED";
  } catch (const nlopt::forced_stop&) {
    pr.status = "FORCED_STOP";
  } catch (const std::invalid_argument& e) {
    pr.status = std::string("INVALID_ARGS: ") + e.what();
  } catch (const std::runtime_error& e) {
    pr.status = std::string("FAILURE: ") + e.what();
  }
  pr.evaluations = run.evaluations - before;
  return pr;
}

std::vector<double> paper_u(const DesignProblem& pb) {
  std::vector<double> u;
  for (const auto& v : pb.variables) u.push_back(std::clamp((v.paper_value - v.lower) / (v.upper - v.lower), 0.0, 1.0));
  return u;
}

nlohmann::json task_json(const Task& t) {
  return {{"point", t.point}, {"seed", t.seed}, {"epsilon", t.epsilon ? nlohmann::json(*t.epsilon) : nlohmann::json(nullptr)}};
}

}  // namespace

std::size_t task_evaluation_budget(const DesignProblem& pb) {
  const SolverSettings& s = pb.solver;
  auto phase = [](const std::string& algorithm, int maxeval) {
    return algorithm == "none" ? std::size_t{0} : static_cast<std::size_t>(std::max(0, maxeval));
  };
  return phase(s.global_algorithm, s.global_evaluations) + phase(s.local_algorithm, s.local_evaluations) + 1;
}

nlohmann::json run_task(const DesignProblem& pb, const Task& t, int threads,
                        const std::function<void(std::size_t)>& progress) {
  TaskRun run;
  run.pb = &pb;
  run.task = &t;
  run.needed = pb.reported_metrics();
  run.threads = threads;
  run.progress = &progress;
  const SolverSettings& s = pb.solver;
  const PhaseResult g = run_phase(run, s.global_algorithm, s.global_evaluations, paper_u(pb), s.xtol_rel, true);
  const std::vector<double> from = run.have ? run.best_u : paper_u(pb);
  const PhaseResult l = run_phase(run, s.local_algorithm, s.local_evaluations, from, s.xtol_rel, false);
  if (!run.have) run.score(paper_u(pb));
  const bool ran_local = l.status != "not_run";
  nlohmann::json j = task_json(t);
  j["x"] = run.to_x(run.best_u);
  j["feasible"] = run.best.feasible();
  j["violation"] = run.best.violation;
  j["objective_score"] = run.best.f;
  j["evaluations"] = run.evaluations;
  j["global"] = {{"algorithm", s.global_algorithm}, {"status", g.status}, {"evaluations", g.evaluations}};
  j["local"] = {{"algorithm", s.local_algorithm}, {"status", l.status}, {"evaluations", l.evaluations}};
  j["converged"] = ran_local && nlopt_status_converged(l.status);
  nlohmann::json h = nlohmann::json::array();
  for (double v : run.history) h.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr));
  j["history"] = h;
  return j;
}

// ------------------------------------------------------------------ runs, shards, merge

namespace {

int pareto_points_of(const DesignProblem& pb, const RunOptions& o) {
  if (o.pareto_points > 0) {
    if (!pb.pareto.present) throw InputError("--pareto: the problem has no \"pareto\" section (second metric and epsilon range)");
    return o.pareto_points;
  }
  return pb.pareto.present ? pb.pareto.points : 0;
}

std::string problem_hash(const LoadedProblem& lp) {
  return io::sha256_hex(io::dump_json(lp.document) + io::dump_json(lp.robot_doc));
}

nlohmann::json outcome_json(const StairOutcome& s) {
  return {{"rod_status", s.rod_status}, {"extension_mm", s.extension_mm}, {"verdict", s.verdict},
          {"least_clearance_mm", s.least_clearance_mm}, {"pitch_available", s.pitch_available},
          {"centre_rmse_mm", s.centre_rmse_mm}, {"pitch_rmse_deg", s.pitch_rmse_deg}, {"delta_J_deg", s.delta_J_deg}};
}
StairOutcome outcome_of(const nlohmann::json& j) {
  StairOutcome s;
  s.rod_status = j.at("rod_status").get<std::string>();
  s.extension_mm = j.at("extension_mm").get<double>();
  s.verdict = j.at("verdict").get<std::string>();
  s.least_clearance_mm = j.at("least_clearance_mm").get<double>();
  s.pitch_available = j.at("pitch_available").get<bool>();
  s.centre_rmse_mm = j.at("centre_rmse_mm").get<double>();
  s.pitch_rmse_deg = j.at("pitch_rmse_deg").get<double>();
  s.delta_J_deg = j.at("delta_J_deg").get<double>();
  return s;
}

// Indices of shard `sh` among `tasks` items (tasks or stairs; interleaved: item t goes to shard t mod N).
std::vector<std::size_t> shard_indices(std::size_t tasks, const Shard& sh) {
  std::vector<std::size_t> mine;
  for (std::size_t t = static_cast<std::size_t>(sh.index - 1); t < tasks; t += static_cast<std::size_t>(sh.count))
    mine.push_back(t);
  return mine;
}

// Progress units of a shard: its stairs (evaluate), or each task's evaluation budget plus one
// unit for the end (writing the partial, or finalising the full run).
std::size_t progress_units(const LoadedProblem& lp, const RunOptions& o, const Shard& sh, int points) {
  const DesignProblem& pb = lp.problem;
  if (o.evaluate_only) return pb.population ? shard_indices(pb.population->stairs.size(), sh).size() : 0;
  return shard_indices(make_tasks(pb, points).size(), sh).size() * task_evaluation_budget(pb) + 1;
}

// The results a shard computes: task results (optimize) or stair outcomes (evaluate), each
// tagged with its index in the full list.
nlohmann::json shard_results(const LoadedProblem& lp, const RunOptions& o, const Shard& sh, int points) {
  nlohmann::json out = nlohmann::json::array();
  const DesignProblem& pb = lp.problem;
  if (o.evaluate_only) {
    if (!pb.population) throw InputError("--evaluate: the problem has no \"population\"");
    const std::size_t n = pb.population->stairs.size();
    // Interleaved split: stair i goes to shard i mod N.
    const std::vector<std::size_t> mine = shard_indices(n, sh);
    Population sub;
    sub.label = pb.population->label;
    for (auto i : mine) sub.stairs.push_back(pb.population->stairs[i]);
    DesignProblem part = pb;
    part.population = sub;
    const auto res = evaluate_stairs(part, pb.paper_robot, 0, sub.stairs.size(), o.threads, o.progress);
    for (std::size_t k = 0; k < mine.size(); ++k) {
      auto j = outcome_json(res[k]);
      j["index"] = mine[k];
      out.push_back(j);
    }
    return out;
  }
  const auto tasks = make_tasks(pb, points);
  const std::vector<std::size_t> mine = shard_indices(tasks.size(), sh);
  const std::size_t budget = task_evaluation_budget(pb);
  ProgressCounter bar(o.progress, progress_units(lp, o, sh, points));
  for (std::size_t k = 0; k < mine.size(); ++k) {
    const Task& task = tasks[mine[k]];
    const std::string label = task.point < 0 ? "optimum, seed " + std::to_string(task.seed)
                                             : "Pareto point " + std::to_string(task.point + 1) + " of " +
                                                   std::to_string(points) + ", seed " + std::to_string(task.seed);
    const std::size_t base = k * budget;
    bar.reach(base, label);
    auto j = run_task(pb, task, o.threads, [&](std::size_t e) { bar.reach(base + std::min(e, budget), label); });
    j["index"] = mine[k];
    out.push_back(j);
  }
  bar.reach(mine.size() * budget, "finalising");
  return out;
}

nlohmann::json partial_doc(const LoadedProblem& lp, const RunOptions& o, const Shard& sh, int points) {
  return {{"schema", "wheelleg.design-partial/1"},
          {"mode", o.evaluate_only ? "evaluate" : "optimize"},
          {"problem_file", lp.file},
          {"problem_base_dir", lp.base_dir},
          {"problem_sha256", problem_hash(lp)},
          {"problem", lp.document},
          {"pareto_points", points},
          {"shard", sh.index},
          {"shards", sh.count},
          {"results", shard_results(lp, o, sh, points)}};
}

// ---- finalize: from the complete list of results to the output files.

std::string num(double v) { return io::format_number(v, 10); }
std::string opt_num(const std::optional<double>& v) { return v ? num(*v) : ""; }

std::string per_stair_csv(const Population& pop, const std::vector<std::pair<std::string, const DesignMetrics*>>& designs) {
  std::ostringstream s;
  s << "design,stair,tread_mm,riser_mm,weight,rod_status,extension_mm,verdict,least_clearance_mm,centre_rmse_mm,"
       "pitch_rmse_deg,delta_J_deg\n";
  for (const auto& [name, m] : designs)
    for (std::size_t i = 0; i < m->stairs.size(); ++i) {
      const auto& st = pop.stairs[i];
      const auto& o = m->stairs[i];
      s << name << "," << st.id << "," << num(st.tread_mm) << "," << num(st.riser_mm) << "," << num(st.weight) << ","
        << o.rod_status << "," << num(o.extension_mm) << "," << o.verdict << "," << num(o.least_clearance_mm) << ","
        << (o.pitch_available ? num(o.centre_rmse_mm) : "") << "," << (o.pitch_available ? num(o.pitch_rmse_deg) : "")
        << "," << (o.pitch_available ? num(o.delta_J_deg) : "") << "\n";
    }
  return s.str();
}

nlohmann::json variables_json(const DesignProblem& pb, const std::vector<double>* x) {
  nlohmann::json a = nlohmann::json::array();
  for (std::size_t i = 0; i < pb.variables.size(); ++i) {
    const auto& v = pb.variables[i];
    nlohmann::json j = {{"pointer", v.pointer}, {"unit", v.unit}, {"lower", v.lower}, {"upper", v.upper},
                        {"paper_value", v.paper_value}};
    if (x) {
      j["optimum"] = (*x)[i];
      const double tol = 1e-6 * (v.upper - v.lower);
      j["at_bound"] = (*x)[i] <= v.lower + tol ? "lower" : ((*x)[i] >= v.upper - tol ? "upper" : "");
    }
    a.push_back(j);
  }
  return a;
}

nlohmann::json problem_summary(const LoadedProblem& lp) {
  const DesignProblem& pb = lp.problem;
  nlohmann::json cs = nlohmann::json::array();
  for (const auto& c : pb.constraints)
    cs.push_back({{"metric", to_string(c.metric)}, {"sense", c.at_most ? "<=" : ">="}, {"limit", c.limit}});
  nlohmann::json j = {{"problem_file", lp.file},
                      {"robot", lp.robot_label},
                      {"objective", {{"metric", to_string(pb.objective.metric)}, {"sense", pb.objective.maximize ? "maximize" : "minimize"}}},
                      {"constraints", cs},
                      {"rod_objective", to_string(pb.rod_objective)},
                      {"contact_model", to_string(pb.contact)}};
  if (pb.population)
    j["population"] = {{"label", pb.population->label}, {"stairs", pb.population->stairs.size()},
                       {"total_weight", pb.population->total_weight()}};
  return j;
}

RunOutput finalize_evaluate(const LoadedProblem& lp, const std::vector<nlohmann::json>& results) {
  const DesignProblem& pb = lp.problem;
  DesignMetrics m;
  m.values.assign(kMetricCount, std::nullopt);
  m.stairs.resize(pb.population->stairs.size());
  for (const auto& r : results) m.stairs[r.at("index").get<std::size_t>()] = outcome_of(r);
  aggregate_population(*pb.population, m.stairs, m);
  // The design-level metrics need no stairs and are cheap: computed here.
  std::vector<Metric> design_level;
  for (Metric k : pb.reported_metrics())
    if (!metric_needs_population(k)) design_level.push_back(k);
  const DesignMetrics d = evaluate_metrics(pb, pb.paper_robot, design_level, 1);
  for (Metric k : design_level) m.values[static_cast<std::size_t>(k)] = d.value(k);
  RunOutput out;
  out.result = {{"mode", "evaluate"}, {"problem", problem_summary(lp)}, {"design", "paper (the problem's robot file)"},
                {"metrics", metrics_json(m, pb.reported_metrics())}};
  out.files["evaluation.json"] = io::dump_json(out.result);
  out.files["per_stair.csv"] = per_stair_csv(*pb.population, {{"paper", &m}});
  return out;
}

bool better_task(const nlohmann::json& a, const nlohmann::json& b) {
  const bool fa = a.at("feasible").get<bool>(), fb = b.at("feasible").get<bool>();
  if (fa != fb) return fa;
  const double sa = fa ? a.at("objective_score").get<double>() : a.at("violation").get<double>();
  const double sb = fb ? b.at("objective_score").get<double>() : b.at("violation").get<double>();
  return sa < sb;  // ties keep the earlier task (results are scanned in task order)
}

RunOutput finalize_optimize(const LoadedProblem& lp, const std::vector<nlohmann::json>& results, int points, int threads) {
  const DesignProblem& pb = lp.problem;
  const auto metrics = pb.reported_metrics();
  // Best start per point (-1 = the optimum).
  std::map<int, const nlohmann::json*> best;
  int evaluations = 0;
  nlohmann::json starts = nlohmann::json::array();
  for (const auto& r : results) {
    const int p = r.at("point").get<int>();
    evaluations += r.at("evaluations").get<int>();
    if (!best.count(p) || better_task(r, *best[p])) best[p] = &r;
    if (p == -1) {
      nlohmann::json s = r;
      s.erase("index");
      s.erase("history");
      starts.push_back(s);
    }
  }
  const nlohmann::json& win = *best.at(-1);
  const auto x = win.at("x").get<std::vector<double>>();
  const DesignMetrics opt = evaluate_candidate(pb, x, metrics, threads);
  const DesignMetrics paper = evaluate_metrics(pb, pb.paper_robot, metrics, threads);
  RunOutput out;
  nlohmann::json& j = out.result;
  j["mode"] = "optimize";
  j["problem"] = problem_summary(lp);
  const SolverSettings& s = pb.solver;
  std::string method = s.global_algorithm + " (" + std::to_string(s.global_evaluations) + " evaluations";
  method += s.global_algorithm == "GN_ISRES" ? ", constraints native, NLopt RNG seeded per start)" : ", penalty weight 1000 on the constraint violation)";
  if (s.local_algorithm != "none")
    method += " then " + s.local_algorithm + " (" + std::to_string(s.local_evaluations) + " evaluations, xtol_rel " +
              io::format_number(s.xtol_rel) + (s.local_algorithm == "LN_COBYLA" ? ", constraints native)" : ", penalised)");
  method += " on the unit-scaled variables; invalid or undefined candidates score 1e9";
  j["solver"] = {{"method", method},
                 {"seeds", s.seeds},
                 {"evaluations", evaluations},
                 {"status", win.at("local").at("status").get<std::string>() != "not_run" ? win.at("local").at("status") : win.at("global").at("status")},
                 {"global_status", win.at("global").at("status")},
                 {"converged", win.at("converged")},
                 {"best_seed", win.at("seed")},
                 {"starts", starts}};
  j["feasible"] = win.at("feasible");
  j["variables"] = variables_json(pb, &x);
  j["optimum"] = {{"valid", opt.valid}, {"metrics", metrics_json(opt, metrics)}};
  if (!opt.valid) j["optimum"]["error"] = opt.error;
  j["paper_design"] = {{"valid", paper.valid}, {"metrics", metrics_json(paper, metrics)}};
  if (!paper.valid) j["paper_design"]["error"] = paper.error;
  j["history"] = win.at("history");
  if (pb.population)
    out.files["per_stair.csv"] = per_stair_csv(*pb.population, {{"paper", &paper}, {"optimum", &opt}});
  if (points > 0) {
    nlohmann::json front = nlohmann::json::array();
    const std::string m1 = to_string(pb.objective.metric), m2 = to_string(pb.pareto.second.metric);
    std::ostringstream csv;
    csv << "point,epsilon," << m1 << "," << m2 << ",feasible,status";
    for (const auto& v : pb.variables) csv << "," << v.pointer;
    csv << "\n";
    for (int p = 0; p < points; ++p) {
      const nlohmann::json& r = *best.at(p);
      const auto xp = r.at("x").get<std::vector<double>>();
      const DesignMetrics mp = evaluate_candidate(pb, xp, metrics, threads);
      const std::string st = r.at("local").at("status").get<std::string>() != "not_run" ? r.at("local").at("status").get<std::string>()
                                                                                         : r.at("global").at("status").get<std::string>();
      front.push_back({{"point", p}, {"epsilon", r.at("epsilon")}, {"x", xp}, {"feasible", r.at("feasible")},
                       {"status", st}, {"converged", r.at("converged")}, {"metrics", metrics_json(mp, metrics)}});
      csv << p << "," << num(r.at("epsilon").get<double>()) << "," << opt_num(mp.value(pb.objective.metric)) << ","
          << opt_num(mp.value(pb.pareto.second.metric)) << "," << (r.at("feasible").get<bool>() ? 1 : 0) << "," << st;
      for (double v : xp) csv << "," << num(v);
      csv << "\n";
    }
    j["pareto"] = {{"metric", m2}, {"method", "epsilon constraint on " + m2 + (pb.pareto.second.maximize ? " >= " : " <= ") + "epsilon"},
                   {"points", front}};
    out.files["pareto.csv"] = csv.str();
    std::ostringstream mk;
    mk << "label," << m1 << "," << m2 << "\n";
    mk << "paper," << opt_num(paper.value(pb.objective.metric)) << "," << opt_num(paper.value(pb.pareto.second.metric)) << "\n";
    mk << "optimum," << opt_num(opt.value(pb.objective.metric)) << "," << opt_num(opt.value(pb.pareto.second.metric)) << "\n";
    out.files["pareto_marks.csv"] = mk.str();
    out.files["pareto.svg"] = pareto_svg(m2, m1, out.files["pareto.csv"], out.files["pareto_marks.csv"]);
  }
  out.files["design.json"] = io::dump_json(j);
  return out;
}

RunOutput finalize(const LoadedProblem& lp, const std::string& mode, std::vector<nlohmann::json> results, int points,
                   int threads) {
  std::sort(results.begin(), results.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a.at("index").get<std::size_t>() < b.at("index").get<std::size_t>();
  });
  if (mode == "evaluate") return finalize_evaluate(lp, results);
  return finalize_optimize(lp, results, points, threads);
}

}  // namespace

nlohmann::json run_shard(const LoadedProblem& lp, const RunOptions& o) {
  const int points = pareto_points_of(lp.problem, o);
  const Shard sh = o.shard.value_or(Shard{});
  nlohmann::json doc = partial_doc(lp, o, sh, points);
  const std::size_t units = progress_units(lp, o, sh, points);
  report_progress(o.progress, units, units);
  return doc;
}

RunOutput run_all(const LoadedProblem& lp, const RunOptions& o) {
  const int points = pareto_points_of(lp.problem, o);
  const nlohmann::json doc = partial_doc(lp, o, Shard{1, 1}, points);
  RunOutput out = finalize(lp, doc.at("mode").get<std::string>(), doc.at("results").get<std::vector<nlohmann::json>>(),
                           points, o.threads);
  const std::size_t units = progress_units(lp, o, Shard{1, 1}, points);
  report_progress(o.progress, units, units);
  return out;
}

RunOutput merge_partials(const std::vector<std::pair<std::string, nlohmann::json>>& partials, int threads) {
  if (partials.empty()) throw InputError("merge: no partial results given");
  const auto& [file0, first] = partials.front();
  auto str = [](const nlohmann::json& d, const char* k) { return d.at(k).get<std::string>(); };
  for (const auto& [file, d] : partials) {
    const io::JsonNode n(d, file);
    n.at("schema").string_of({"wheelleg.design-partial/1"});
    n.at("mode").string_of({"optimize", "evaluate"});
    n.at("shard").integer_in(1, kMaxShards);
    n.at("shards").integer_in(1, kMaxShards);
    n.at("pareto_points").integer_in(0, kMaxParetoPoints);
    n.at("results").require_array();
    // Every key the merge reads, typed before any is compared or used.
    for (const char* k : {"problem_sha256", "problem_file", "problem_base_dir"}) (void)n.at(k).string();
    n.at("problem").require_object();
    for (const char* k : {"problem_sha256", "mode"})
      if (str(d, k) != str(first, k)) n.at(k).fail("differs from " + file0 + " (partials of different runs)");
    if (d.at("shards") != first.at("shards") || d.at("pareto_points") != first.at("pareto_points"))
      n.at("shards").fail("differs from " + file0 + " (partials of different runs)");
  }
  const int count = first.at("shards").get<int>();
  std::vector<std::string> seen(static_cast<std::size_t>(count));
  for (const auto& [file, d] : partials) {
    const auto k = static_cast<std::size_t>(d.at("shard").get<int>() - 1);
    if (!seen[k].empty()) throw InputError(file + ": /shard: shard " + std::to_string(k + 1) + " also given by " + seen[k]);
    seen[k] = file;
  }
  for (std::size_t k = 0; k < seen.size(); ++k)
    if (seen[k].empty())
      throw InputError("merge: shard " + std::to_string(k + 1) + " of " + std::to_string(count) + " is missing");
  const LoadedProblem lp =
      load_design_problem_doc(first.at("problem"), str(first, "problem_file"), str(first, "problem_base_dir"));
  if (problem_hash(lp) != str(first, "problem_sha256"))
    throw InputError(file0 + ": /problem_sha256: the problem or its robot file changed since the shards ran");
  std::vector<nlohmann::json> results;
  for (const auto& [file, d] : partials)
    for (const auto& r : d.at("results")) results.push_back(r);
  return finalize(lp, str(first, "mode"), results, first.at("pareto_points").get<int>(), threads);
}

}  // namespace wheelleg::design
