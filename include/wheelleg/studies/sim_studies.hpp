#pragma once
/// @file sim_studies.hpp
/// The paper's simulated stair experiments redone in MuJoCo (issue 11; docs/paper-notes.md
/// section 14): the wheelbase comparison ("Wheelbase Identification"), D_bar and DeltaJ_bar of
/// the fully opened wheel on A1 and A2 ("Moving Smoothness"), and the B1 observation
/// ("Parameters of the Wheels"). One set of dynamics assumptions, the robot file's, for all.
#include "wheelleg/studies/study.hpp"

namespace wheelleg {

/// "sim_stairs": parameters {"steps", "duration_s", "speed_rad_s"?,
///   "wheelbase": {"tread_mm", "riser_mm", "compare_mm": [460, 510, 560], "sweep_mm"?: [...],
///                 "paper_best_mm"},
///   "stairs": [{"id", "tread_mm", "riser_mm", "paper_case"?}],
///   "tolerance": {"D_bar_deg", "delta_J_bar_deg", "reason"},
///   "unstable_stair"?: "B1"}.
/// Claims "sim.wheelbase.*", "sim.stair.<id>.D_bar", "sim.stair.<id>.delta_J_bar",
/// "sim.stair.<unstable>.unstable".
StudyOutput run_sim_stairs_study(const io::JsonNode& parameters, const StudyContext& ctx);

}  // namespace wheelleg
