#include "platform/MemoryLimit.h"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <sys/resource.h>

namespace lightlab::platform {

void checkAddressSpaceForGl() {
    rlimit limit{};
    if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return;
    // Each of llvmpipe's rendering threads (one per core by default) maps its own stack and bins,
    // and under a limit the driver crashes rather than fail when one of them cannot: one thread
    // draws the same pixels within the limit. (Only when ulimit -v is set; else untouched.)
    if (limit.rlim_cur < (std::uint64_t(16) << 30)) setenv("LP_NUM_THREADS", "1", 1);
    if (limit.rlim_cur >= MIN_GL_ADDRESS_SPACE) return;
    throw std::runtime_error("out of memory: the address-space limit (ulimit -v) is " +
                             std::to_string(limit.rlim_cur >> 20) + " MiB, and OpenGL through Mesa needs at least " +
                             std::to_string(MIN_GL_ADDRESS_SPACE >> 20) +
                             " MiB; raise it (ulimit -v " + std::to_string(MIN_GL_ADDRESS_SPACE >> 10) +
                             " or more) and run again");
}

}  // namespace lightlab::platform
