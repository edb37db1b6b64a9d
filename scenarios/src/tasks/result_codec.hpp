// A largest-cube result as a flat array of doubles, for sending a sweep
// point's result from one MPI process to another. Every double is copied
// bit for bit (counts below 2^53 are exact as doubles), so the result
// rebuilt on rank 0 is the one the worker found, to the last digit. The
// evidence (certificates) is not carried: a sweep writes none.
#pragma once

#include <vector>

#include "dexcube/largest_cube.hpp"

namespace dexcube::scenarios {

std::vector<double> encode_result(const LargestCubeResult& r);

// Throws std::runtime_error for data that encode_result() did not make
// (a wrong length, an out-of-range enumerator or a presence flag not 0 or 1).
LargestCubeResult decode_result(const std::vector<double>& data);

}  // namespace dexcube::scenarios
