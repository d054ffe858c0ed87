#pragma once
// The code version stored with every stage run (git describe at configure time),
// so that a rebuilt windbob redoes work whose results older code produced.

#include <string>

namespace windbob {
const std::string& code_version();
}
