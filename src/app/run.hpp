#pragma once

#include "app/cli.hpp"

namespace opendraw {

// Exit codes (contracts.md): 0 success, 2 bad input, 3 numerical failure, 1 anything else.
int run_command(const CliArgs& args);
int validate_command(const CliArgs& args);

}  // namespace opendraw
