#pragma once
// Padding to a width in bytes, as printf's "%12s" and "%-12s" pad. fmt's
// "{:>12}" counts code points instead, so a cell holding "±" (two bytes) or "—"
// (three) would gain spaces: the text tables keep the bytes printf gave them.

#include <cstddef>
#include <string>
#include <string_view>

namespace windbob {

// `s` right-aligned in `width` bytes (printf "%*s"); longer text is kept whole.
inline std::string align_right_bytes(std::string_view s, std::size_t width) {
  std::string out(s.size() < width ? width - s.size() : 0, ' ');
  out += s;
  return out;
}

// `s` left-aligned in `width` bytes (printf "%-*s"); longer text is kept whole.
inline std::string align_left_bytes(std::string_view s, std::size_t width) {
  std::string out(s);
  if (out.size() < width) out.append(width - out.size(), ' ');
  return out;
}

}  // namespace windbob
