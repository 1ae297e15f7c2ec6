#pragma once
// Mesa's drivers crash, rather than fail, while creating a context under a small address-space
// limit (ulimit -v): check the limit first and say what to do.
#include <cstdint>

namespace lightlab::platform {

// The least address space (RLIMIT_AS) lightlab asks for before it creates an OpenGL context;
// llvmpipe with one thread maps about 300 MiB for itself before drawing anything.
constexpr std::uint64_t MIN_GL_ADDRESS_SPACE = std::uint64_t(512) << 20;

// Under an address-space limit, makes llvmpipe draw with one thread (LP_NUM_THREADS=1: each
// thread's stack and bins take address space, and the driver crashes where one cannot get it);
// throws std::runtime_error naming the limit and what to do when it is below MIN_GL_ADDRESS_SPACE.
void checkAddressSpaceForGl();

// The memory this process may still take, in bytes: the least of the memory the system has
// available (MemAvailable) and what the address-space limit leaves (ulimit -v, less what is
// mapped already); UINT64_MAX where neither can be read.
std::uint64_t memoryAvailable();

}  // namespace lightlab::platform
