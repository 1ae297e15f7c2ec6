// `lightlab probe`: one pixel, term by term.
#include "app/Commands.h"
#include "app/Explain.h"
#include "app/Headless.h"

#include <iostream>

namespace lightlab::app {

int runProbe(const CommandLine& c) {
    const core::Image image = renderHeadless(c.state);
    const auto px = image.at(c.probeX, c.probeY);
    writeProbe(std::cout, c.state, core::makeObjectMesh(core::meshParams(c.state)), c.probeX, c.probeY,
               glm::vec3(px[0], px[1], px[2]));
    std::cout << std::flush;
    return 0;
}

}  // namespace lightlab::app
