// The length of the whole vehicle: L_1 + … + L_N, summed in joint order (the scale of the
// off-tracking's tolerance and of a run's completion radius).
#pragma once

#include "ntrailer/plant.hpp"

namespace ntrailer {

inline double total_length(const Plant& plant) {
  double length = 0.0;
  for (double L : plant.lengths()) length += L;
  return length;
}

}  // namespace ntrailer
