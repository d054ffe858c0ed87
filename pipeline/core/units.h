#pragma once
// Angle unit conversions: degrees are for people (messages, tables, figures),
// radians for everything computed.

#include <numbers>

namespace windbob {

inline constexpr double kDegPerRad = 180 / std::numbers::pi;
inline constexpr double kRadPerDeg = std::numbers::pi / 180;

}  // namespace windbob
