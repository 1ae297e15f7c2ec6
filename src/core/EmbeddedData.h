#pragma once
// Data files embedded at build time (cmake/Embed.cmake): the species' egg shapes
// (data/stoddard2017/egg-shape-by-species.csv), looked up by file name.
#include <string_view>
#include <vector>

namespace lightlab::core {

const char* embeddedData(std::string_view name);
std::vector<std::string_view> embeddedDataNames();

}  // namespace lightlab::core
