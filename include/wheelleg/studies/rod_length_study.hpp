#pragma once
/// @file rod_length_study.hpp
/// Study "rod_length": the SWhegPro3 optimal push-rod extension for the paper's stairs
/// (table "Selected Stair Cases"), and the paper's qualitative statements about it
/// (section "Verification of Transformation Controlling Method").
#include <nlohmann/json.hpp>

#include "wheelleg/solvers/climb_plan.hpp"
#include "wheelleg/solvers/rod_length.hpp"
#include "wheelleg/studies/study.hpp"

namespace wheelleg {

/// The result as the CLI prints it: tread_mm, riser_mm, target_T_mm, extension_mm,
/// rod_length_mm, achieved_T_mm, residual_mm, status, d_extension_d_tread,
/// d_extension_d_riser, valid_extension_mm [lo, hi], solver {algorithm, iterations,
/// converged, termination}.
nlohmann::json rod_length_to_json(const RodLengthResult& r);

/// A climb verdict as JSON: {status, reason?, riser_contacts, slip_mm, least_clearance_mm,
/// max_friction_ratio, max_torque_nm}.
nlohmann::json climb_verdict_json(const ClimbVerdict& v);
/// Pitch metrics as JSON: {available, wheelbase_mm, pitch_rmse_deg, delta_J_deg, D_bar_deg,
/// centre_rmse_mm}.
nlohmann::json pitch_metrics_json(const PitchMetrics& p);
/// One objective's choice as JSON: {objective, status, extension_mm, objective_value, solver,
/// climb, pitch}.
nlohmann::json extension_choice_json(const ExtensionChoice& c);

/// "rod_length": parameters {"stairs": [{"id", "tread_mm", "riser_mm"}],
///                           "type_range_step_mm": number > 0 (optional, default 1)}.
/// Robot: the problem's, or swhegpro3. Claims rodlength.status.<id>, rodlength.extension.<id>,
/// rodlength.little_adjustment.paper_stairs, rodlength.little_adjustment.type_ranges.
StudyOutput run_rod_length_study(const io::JsonNode& parameters, const StudyContext& ctx);

}  // namespace wheelleg
