#include "app/diff.hpp"

#include <cstdio>

namespace opendraw {

int diff_command(int, char**) {
    std::fprintf(stderr, "opendraw diff: being written\n");
    return 1;
}

}  // namespace opendraw
