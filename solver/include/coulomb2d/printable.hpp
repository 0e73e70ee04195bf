#pragma once
// Text from an input file, safe to print on a terminal and to put into a message: printable ASCII
// as it is, every other byte as \xNN, cut to max_len characters followed by "...". The one
// implementation for the scene, series and sweep readers' messages.
#include <cstddef>
#include <string>
#include <string_view>

namespace coulomb2d {

std::string printable(std::string_view text, std::size_t max_len = 60);

} // namespace coulomb2d
