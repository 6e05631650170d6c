// The output times of a run: t = 0, every `edit` interval, the `edit times`, and tstop.
#pragma once

#include <vector>

#include "driver_stub/hydro/input/deck.hpp"

namespace ver::hydro {

std::vector<double> output_times(const Deck& deck);

}  // namespace ver::hydro
