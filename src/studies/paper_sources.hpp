#pragma once
// Where in the paper each claim comes from: one home for the section and table names that
// several studies cite (the "source" of a claim, shown in the report).
namespace wheelleg::paper_source {

inline constexpr const char* kStairTable = "Table 'Selected Stair Cases'";
inline constexpr const char* kPowerTable = "Table 'Velocity and Energy Efficiency Comparison'";
inline constexpr const char* kSpecTable = "Table 'ROBOT SPECIFICATIONS'";
inline constexpr const char* kWheelbase = "section 'Wheelbase Identification'";
inline constexpr const char* kTransformation = "section 'Transformation Control'";
inline constexpr const char* kWheelParameters = "section 'Parameters of the Wheels'";
inline constexpr const char* kWheelControl = "section 'Wheel Module Control', Eq. (T_Aim) and T(x) = T_Aim";
inline constexpr const char* kVerification = "section 'Verification of Transformation Controlling Method'";
inline constexpr const char* kSmoothness = "section 'Moving Smoothness' (SWhegPro3 Performance)";
inline constexpr const char* kSmoothnessStairTest =
    "section 'Moving Smoothness' (SWhegPro3 Performance), Fig. 'Pro3 Stair Test'(c)";

}  // namespace wheelleg::paper_source
