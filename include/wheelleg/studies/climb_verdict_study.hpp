#pragma once
/// @file climb_verdict_study.hpp
/// Study "pro3_climb": the wheel's radii against the specification table, will SWhegPro3 climb
/// the paper's stairs, and how much of each stair range it climbs, under the friction contact
/// model (docs/paper-notes.md §15, §17), for every spoke reading of the robot file.
#include "wheelleg/studies/study.hpp"

namespace wheelleg {

/// "pro3_climb": parameters
///   {"stairs": [{"id", "tread_mm", "riser_mm"}],
///    "fully_opened": [ids], "t_aim": [ids], "unstable": [ids], "unstable_low": [ids], "shrink": [ids],
///    "shrink_ratio_min": number,          (the paper's ">300 %" as a ratio)
///    "climbable_fraction_min": number,    (A range fully opened)
///    "fraction_claims": [{"range": "A"|"B"|"C", "extension": "fully_opened"|"t_aim",
///                         "at_least"|"at_most": fraction}],
///    "ranges": {"A"|"B"|"C": {"tread_mm": [lo, hi], "riser_mm": [lo, hi], "step_mm"}},
///    "objectives_step_mm": number,        (grid of the clearance/pitch fraction, B and C)
///    "wheel_radius_tolerance_mm": number, (wheel radii against the specification table)
///    "reading_step_mm": number,           (every spoke reading side by side, A/B/C on this grid)
///    "arc_root_sensitivity_deg"?: [deg]}  (the paper stairs across the pivoted arc placement)
/// Claims wheel.spec.rim_radius, wheel.spec.max_radius, climb.fully_opened.<id>,
/// climb.t_aim.<id>, climb.unstable.<id> (unstable and unstable_low), climb.shrink.<id>,
/// climb.fraction.A.fully_opened and climb.fraction.<range>.<extension>. Uses both cores; a
/// stair whose x* is the full stroke reuses its fully opened verdict.
StudyOutput run_pro3_climb_study(const io::JsonNode& parameters, const StudyContext& ctx);

}  // namespace wheelleg
