#pragma once
// Image sequences as video: a directory of PNG/JPEG/… frames (in natural name
// order, so img_2 comes before img_10) or a printf pattern such as
// frames/img_%05d.png (numbered from the first existing index in 0..9, up to the
// first gap).

#include <string>
#include <vector>

namespace windbob::video {

bool is_image_sequence(const std::string& path);
// The frame files in order; InputError when there are none.
std::vector<std::string> list_image_sequence(const std::string& path);

}  // namespace windbob::video
