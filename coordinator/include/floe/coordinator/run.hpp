#pragma once
// `floecoupler run`: loads a case, starts (or connects to) the services, drives the coupled
// time loop with the case's schedule, and leaves a complete output folder.
#include "floe/coordinator/run_options.hpp"

namespace floe::coordinator {

int run_case(const RunOptions& options);

}  // namespace floe::coordinator
