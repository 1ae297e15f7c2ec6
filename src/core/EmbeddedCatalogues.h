#pragma once
// The message catalogues embedded at build time (cmake/Embed.cmake): po/LANG.po, looked up by
// file name ("pl.po").
#include <string_view>
#include <vector>

namespace lightlab::core {

const char* embeddedCatalogue(std::string_view name);
std::vector<std::string_view> embeddedCatalogueNames();

}  // namespace lightlab::core
