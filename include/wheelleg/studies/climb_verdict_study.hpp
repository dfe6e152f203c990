#pragma once
/// @file climb_verdict_study.hpp
/// Study "pro3_climb": will SWhegPro3 climb the paper's stairs, and how much of each stair
/// range it climbs, under the friction contact model (docs/paper-notes.md §15).
#include "wheelleg/studies/study.hpp"

namespace wheelleg {

/// "pro3_climb": parameters
///   {"stairs": [{"id", "tread_mm", "riser_mm"}],
///    "fully_opened": [ids], "t_aim": [ids], "unstable": [ids], "shrink": [ids],
///    "shrink_ratio_min": number,          (the paper's ">300 %" as a ratio)
///    "climbable_fraction_min": number,    (A range fully opened)
///    "ranges": {"A"|"B"|"C": {"tread_mm": [lo, hi], "riser_mm": [lo, hi], "step_mm"}},
///    "reading_step_mm": number}           (A range under every spoke reading)
/// Claims climb.fully_opened.<id>, climb.t_aim.<id>, climb.unstable.<id>,
/// climb.shrink.<id>, climb.fraction.A.fully_opened. Uses both cores.
StudyOutput run_pro3_climb_study(const io::JsonNode& parameters, const StudyContext& ctx);

}  // namespace wheelleg
