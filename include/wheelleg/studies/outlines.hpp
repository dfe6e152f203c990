#pragma once
/// @file outlines.hpp
/// The library entry point of `wheelleg export outline`: a robot's exact wheel outline at one
/// configuration, and its rendering in a CAD format.
#include <optional>
#include <string>

#include "wheelleg/models/outline.hpp"
#include "wheelleg/robot.hpp"

namespace wheelleg {

/// A SWhegPro3 robot's wheel at push-rod extension `extension_mm` (default fully opened), or a
/// SWhegPro robot's module with both push rods at `rod_mm` (default the closed length).
/// InputError naming the flag: --extension outside the stroke or given for a SWhegPro robot,
/// --rod that cannot be assembled or given for a SWhegPro3 robot, --robot with neither section.
Outline robot_outline(const Robot& robot, std::optional<double> extension_mm, std::optional<double> rod_mm);

/// The outline as "svg", "dxf" or "csv" (io/outline_writer.hpp); InputError naming --format
/// for another name.
std::string render_outline(const Outline& outline, const std::string& format);

}  // namespace wheelleg
