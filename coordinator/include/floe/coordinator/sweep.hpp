#pragma once
// `floecoupler sweep`: the minimum breaking wave height of a case (the paper's Fig. 13). The
// case runs once per wave height, rho g H / sigma_f stepped from --from to --to by --step
// (the paper uses steps of 0.0025); the floe counts as broken when its largest accumulated
// plastic strain reaches --strain (the paper's 0.1) farther than the chip margin from its ends
// (floe::ice::kChipMarginSpacings): a corner crushed at an end cuts off a chip, not a piece.
#include <string>
#include <vector>

namespace floe::coordinator {

int sweep_command(const std::vector<std::string>& args);

}  // namespace floe::coordinator
