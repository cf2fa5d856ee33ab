#pragma once
// Mathematical constants, defined once for the libraries and their users (C++17 has no
// std::numbers).

namespace des {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace des
