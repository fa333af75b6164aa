// The standard N-trailer's RK4 kernel (rk4_kernel.hpp) on kLaneWidth runs at once: one controller
// period of kLaneWidth independent plants with their own held inputs, in the lanes of Lane4.
// State layout: lane-interleaved, q[j * kLaneWidth + l] = entry j of q = [β_1 … β_N, θ_N, x_N, y_N]
// of lane l. Available when the library was built for x86-64 with AVX2 and the CPU has AVX2.
#pragma once

#include <span>

#include "ntrailer/plant.hpp"

namespace ntrailer::lanes {

/// True when rk4() runs (built with the AVX2 lane kernels and the CPU has AVX2).
bool available();

/// `substeps` RK4 steps of length dt for every lane: q has (N + 3) · kLaneWidth entries, omega0 and
/// v0 kLaneWidth (lane l's held u_0). Throws std::logic_error when !available().
void rk4(const StandardNTrailer& plant, std::span<double> q, std::span<const double> omega0,
         std::span<const double> v0, double dt, int substeps);

}  // namespace ntrailer::lanes
