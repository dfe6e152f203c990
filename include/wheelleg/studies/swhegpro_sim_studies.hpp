#pragma once
/// @file swhegpro_sim_studies.hpp
/// The paper's SWhegPro statements made in Webots or in the field, redone in MuJoCo
/// (issue 20; docs/paper-notes.md section 18): study type "swhegpro_sim" (problem
/// problems/swhegpro_sim.json). One set of dynamics assumptions, the robot file's, for every
/// run. Runs are listed first and each distinct one (mode, gait, modules, terrain, speed,
/// load, duration) is simulated once, two at a time (sim/swhegpro_simulate.hpp runs are
/// single-threaded and independent; results are assembled in a fixed order, so the output
/// does not depend on the scheduling); the step scans are two sequential bisections run
/// beside them.
#include <vector>

#include "wheelleg/studies/figures.hpp"
#include "wheelleg/studies/study.hpp"

namespace wheelleg {

/// "swhegpro_sim": parameters (every list bounded: at most 20 entries)
///   {"duration_s", "speed_m_s",
///    "modules": {"modes", "terrains", "gait", "reason"},
///    "flat": {"modes", "gait", "paper_J_deg", "bound_deg", "reason"},
///    "uneven": {"terrain", "legged_modes", "gait", "reason"},
///    "stairs": {"stairs": [{"id", "tread_mm", "riser_mm"}], "steps", "gait", "reason"},
///    "step": {"modes", "gait", "lo_mm", "hi_mm", "resolution_mm", "paper_mm", "duration_s", "reason"},
///    "loads": {"runs": [{"mode", "load_kg"}], "min_speed_fraction", "max_saturated_fraction", "reason"},
///    "pro3_modules": {"robot", "tread_mm", "riser_mm", "steps", "modules": [4, 6], "reason"},
///    "energy": {"runs": [{"mode", "terrain", "speed_m_s", "paper"}], "gait", "reason"}}.
/// Claims (ids): swhegpro.sim.modules.<mode>.<terrain> (mean J of six modules below four's),
/// swhegpro.sim.flat.<mode> (mean J at most bound_deg), swhegpro.sim.uneven.<mode>_vs_wheel,
/// swhegpro.sim.stair.<id> (SWheg mode's DeltaJ_bar below RHex mode's), swhegpro.sim.step.highest
/// (within resolution_mm of paper_mm), swhegpro.sim.load.<mode> (a normal gait),
/// swhegpro.sim.pro3_six_wheels (DeltaJ_bar six above four), swhegpro.sim.sr.<mode>.<terrain>
/// (mechanical SR at most the table's), swhegpro.sim.sr.wheel_below_<mode>.<terrain>,
/// swhegpro.sim.sr.<mode>.flat_lowest. Terrain names in ids drop the seed ("uneven").
StudyOutput run_swhegpro_sim_study(const io::JsonNode& parameters, const StudyContext& ctx);

/// The study's figures for the report (src/studies/swhegpro_figures.cpp), from its result:
/// J(t) of the three modes on flat and uneven ground, four against six modules, the stairs,
/// the step scan, and SR against the energy table. Throws std::runtime_error when gnuplot fails.
std::vector<Figure> swhegpro_sim_figures(const nlohmann::json& study_result);

}  // namespace wheelleg
