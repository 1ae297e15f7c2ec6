#pragma once
// The rows of an embedded table (core/EmbeddedData.h): comma-separated fields without quoting, one
// row a line ("\n" or "\r\n"), the header line and empty lines left out.
#include <string_view>
#include <vector>

namespace lightlab::core {

inline std::vector<std::vector<std::string_view>> csvRows(std::string_view text) {
    std::vector<std::vector<std::string_view>> rows;
    bool header = true;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line.empty()) continue;
        if (header) {
            header = false;
            continue;
        }
        std::vector<std::string_view> fields;
        std::size_t start = 0;
        for (std::size_t comma; (comma = line.find(',', start)) != std::string_view::npos; start = comma + 1)
            fields.push_back(line.substr(start, comma - start));
        fields.push_back(line.substr(start));
        rows.push_back(std::move(fields));
    }
    return rows;
}

}  // namespace lightlab::core
