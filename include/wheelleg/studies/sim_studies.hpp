#pragma once
/// @file sim_studies.hpp
/// The paper's simulated stair experiments redone in MuJoCo (issue 11; docs/paper-notes.md
/// section 14): the wheelbase comparison and sweep ("Wheelbase Identification"), D_bar and
/// DeltaJ_bar of the fully opened wheel against the paper's simulated values ("Moving
/// Smoothness", "Verification of Transformation Controlling Method"), the B1 observation
/// ("Parameters of the Wheels"), the shrink on C1/C2 at each `rod-length` objective's
/// extension, and the simulated hub paths against the kinematic climb (models/stair_climb.hpp,
/// friction model). One set of dynamics assumptions, the robot file's, for all; every run at
/// the same step count, duration and speed.
///
/// Runs are listed first and each distinct one (stair, extension, wheelbase) is simulated
/// once, two at a time (the simulations are independent and single-threaded; results are
/// assembled in a fixed order, so the output does not depend on the scheduling).
#include "wheelleg/studies/study.hpp"

namespace wheelleg {

/// "sim_stairs": parameters {"steps", "duration_s", "speed_rad_s"?,
///   "wheelbase": {"tread_mm", "riser_mm", "compare_mm": [460, 510, 560], "sweep_mm"?: [...]
///                 (at most 100 wheelbases in all), "paper_best_mm"},
///   "stairs": [{"id", "tread_mm", "riser_mm", "paper_case"?}] (at most 50),
///   "tolerance": {"D_bar_deg", "delta_J_bar_deg", "reason"},
///   "unstable_stair"?: "B1",
///   "stability"?: {"stable_fully_opened": [ids], "unstable_fully_opened": [ids],
///                  "stable_t_aim": [ids of shrink/stairs with the t-aim objective],
///                  "delta_J_bar_max_deg"} (stable: climbs the flight with DeltaJ_bar <= the bound),
///   "shrink"?: {"stairs": ["C1", "C2"], "objectives": ["t-aim", "clearance", "pitch"],
///               "ratio_min"} (at most 20 pairs),
///   "kinematics"?: {"grid": {"tread_mm": [...], "riser_mm": [...]}} (at most 36 stairs)}.
/// Claims "sim.wheelbase.<W>", "sim.wheelbase.most_stable", "sim.stair.<id>.D_bar",
/// "sim.stair.<id>.delta_J_bar", "sim.stair.<unstable>.unstable" (against the stairs the
/// paper climbs fully opened), "sim.shrink.<id>.<objective>" (DeltaJ_bar fully opened over
/// DeltaJ_bar at the objective's extension >= ratio_min; objective with '_' for '-'),
/// "sim.stable.<id>.fully_opened", "sim.unstable.<id>.fully_opened", "sim.stable.<id>.t_aim",
/// "sim.kinematics.verdicts" (the kinematic and the dynamic climb agree on whether each of
/// "stairs" is climbed). Result "kinematics_vs_dynamics": per stair of "stairs" and the grid,
/// both verdicts and, where both climb and the kinematic climb settles, the Hausdorff distance
/// between each simulated hub path and the kinematic steady path (sim/hub_path.hpp). Result
/// "wheelbase" also gives "min_wheelbase_mm" (two fully opened maximum radii of the MJCF spoke
/// chain) and "unreachable_mm", the wheelbases of the lists below it, which are not simulated.
StudyOutput run_sim_stairs_study(const io::JsonNode& parameters, const StudyContext& ctx);

}  // namespace wheelleg
