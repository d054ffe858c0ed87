#pragma once
// Helpers that let one templated formula serve doubles and Ceres Jets alike.

#include <type_traits>

namespace windbob::model {

// The plain value of a scalar: itself for arithmetic types, the real part of a
// Ceres Jet (recursively, for nested Jets). Only for branching on magnitude,
// never for arithmetic that must carry derivatives.
template <typename T>
double value_of(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(x);
  } else {
    return value_of(x.a);
  }
}

}  // namespace windbob::model
