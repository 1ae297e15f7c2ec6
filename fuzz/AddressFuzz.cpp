// libFuzzer target: the web page's address (app::loadQuery). The input is the query.
//   - every refused item's message must be one printable line of at most 1000 bytes (FuzzCheck.h);
//   - the state it loads must write out (app::writeQuery) and load back as the same state, with
//     no item refused;
//   - any exception escapes and is a crash; libFuzzer's -timeout catches time out of proportion.
// Built by LIGHTLAB_FUZZ=ON (cmake --preset fuzz); run by scripts/fuzz.sh.
#include "FuzzCheck.h"
#include "app/Address.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

using namespace lightlab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view query(reinterpret_cast<const char*>(data), size);
    const app::LoadedQuery loaded = app::loadQuery(query);
    for (const auto& [name, message] : loaded.errors) fuzz::checkMessage("the address's message", message);
    const std::string written = app::writeQuery(loaded.state);
    const app::LoadedQuery back = app::loadQuery(written);
    if (!back.errors.empty()) fuzz::fail("a written address that is refused", written + ": " + back.errors.front().second);
    if (!(back.state == loaded.state)) fuzz::fail("a written address that loads another state", written);
    return 0;
}
