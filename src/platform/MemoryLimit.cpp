#include "platform/MemoryLimit.h"

#include "core/Translate.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

namespace lightlab::platform {

void checkAddressSpaceForGl() {
    rlimit limit{};
    if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return;
    // Each of llvmpipe's rendering threads (one per core by default) maps its own stack and bins,
    // and under a limit the driver crashes rather than fail when one of them cannot: one thread
    // draws the same pixels within the limit. (Only when ulimit -v is set; else untouched.)
    if (limit.rlim_cur < (std::uint64_t(16) << 30)) setenv("LP_NUM_THREADS", "1", 1);
    if (limit.rlim_cur >= MIN_GL_ADDRESS_SPACE) return;
    throw std::runtime_error(core::fill(core::tr("out of memory: the address-space limit (ulimit -v) is %s MiB, and OpenGL "
                                                 "through Mesa needs at least %s MiB; raise it (ulimit -v %s or more) and run again"),
                                        {std::to_string(limit.rlim_cur >> 20), std::to_string(MIN_GL_ADDRESS_SPACE >> 20),
                                         std::to_string(MIN_GL_ADDRESS_SPACE >> 10)}));
}

std::uint64_t memoryAvailable() {
    std::uint64_t available = UINT64_MAX;
    if (std::FILE* meminfo = std::fopen("/proc/meminfo", "r")) {
        char line[256];
        unsigned long long kib = 0;
        while (std::fgets(line, sizeof line, meminfo))
            if (std::sscanf(line, "MemAvailable: %llu kB", &kib) == 1) available = std::uint64_t(kib) << 10;
        std::fclose(meminfo);
    }
    rlimit limit{};
    if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
        std::uint64_t mapped = 0;  // the first field of statm: the pages mapped
        if (std::FILE* statm = std::fopen("/proc/self/statm", "r")) {
            unsigned long long pages = 0;
            if (std::fscanf(statm, "%llu", &pages) == 1) mapped = std::uint64_t(pages) * std::uint64_t(sysconf(_SC_PAGESIZE));
            std::fclose(statm);
        }
        available = std::min<std::uint64_t>(available, limit.rlim_cur > mapped ? limit.rlim_cur - mapped : 0);
    }
    return available;
}

}  // namespace lightlab::platform
