// Numbers and counts in summaries and messages: plain text, no JSON, no
// scenario.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace dexcube::scenarios {

// x with `decimals` digits after the point, for summaries; a value that
// rounds to zero is printed without a sign ("0.000000", never "-0.000000").
std::string fixed(double x, int decimals);

// The same, rounded the safe way for a proven bound: a certified edge down
// (the edge printed is certified too), an upper bound up. Exact: 0.6438259
// is "0.643825" down and "0.643826" up, 0.5 is "0.500000" both ways.
std::string fixed_down(double x, int decimals);
std::string fixed_up(double x, int decimals);

// "1 value", "5 values": a count and its noun (a regular plural), for
// messages and summaries.
std::string count_of(std::size_t n, std::string_view noun);

}  // namespace dexcube::scenarios
