// Space-filling designs in the unit cube and the measures that say how well they fill it.
//
// A Latin hypercube (McKay, Beckman & Conover 1979) puts exactly one point in each of the n equal
// strata of every coordinate; of `candidates` random ones drawn from a fixed seed the one whose
// smallest distance between two points is largest is kept (the maximin criterion, Johnson, Moore
// & Ylvisaker 1990; Morris & Mitchell 1995), so that no two runs of a campaign sit close together
// in the design keys while every key is still spread evenly. The draw uses std::mt19937_64 and
// its raw 64-bit output only (the standard specifies it bit for bit), so a seed gives the same
// design on every platform.
#pragma once

#include <cstdint>
#include <vector>

namespace overtake::design {

using Points = std::vector<std::vector<double>>;  ///< n points, each d coordinates in [0, 1)

/// The maximin Latin hypercube of `n` points in `d` dimensions from `seed`, the best of
/// `candidates` random hypercubes (each point at a random place inside its cell's strata).
Points maximin_latin_hypercube(int n, int d, std::uint64_t seed, int candidates);
/// n independent uniform points (the yardstick the tests and the design report compare against).
Points uniform_random(int n, int d, std::uint64_t seed);

/// Smallest Euclidean distance between two points.
double min_distance(const Points& p);
/// Hickernell's centred L2 discrepancy (Hickernell 1998, Math. Comp. 67): 0 for a perfectly even
/// spread; the square root of the closed form.
double centred_l2_discrepancy(const Points& p);

}  // namespace overtake::design
