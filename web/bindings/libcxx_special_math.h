#pragma once
// Emscripten's libc++ lacks the C++17 special functions; the model's
// large-swing period (pipeline/model/derived.cc) calls std::comp_ellint_1.
// Supplied from Boost.Math for the browser build only.

#ifdef __EMSCRIPTEN__
#include <boost/math/special_functions/ellint_1.hpp>

namespace std {
inline double comp_ellint_1(double k) { return boost::math::ellint_1(k); }
}  // namespace std
#endif
