// Enclosures of pi, sin, cos and tan(theta / 2) for the angle limits of a
// scenario ([limits] theta, passive; docs/scenarios.md).
//
// The limits are literals, so only thin or nearly thin arguments of moderate
// size occur: these functions take |x| <= 4 and evaluate the Taylor series
// term by term in interval arithmetic, adding Lagrange's remainder bound
// (|sin^(n)|, |cos^(n)| <= 1, so the tail after x^n/n! is at most
// |x|^(n+1)/(n+1)!). Every step is an outward-rounded interval operation,
// so each result contains the exact value for every x in the argument;
// none touches the rounding mode. Not meant for wide boxes (the terms'
// enclosures are not tight there) or for the verifier's inner loop.
#pragma once

#include "dexcube/interval.hpp"

namespace dexcube {

// [pi rounded down, pi rounded up]: M_PI is the double just below pi.
Interval pi_enclosure();

// Throw std::domain_error when the argument is empty or not within [-4, 4].
Interval sin_enclosure(const Interval& x);
Interval cos_enclosure(const Interval& x);

// tan(theta / 2) = sin(theta / 2) / cos(theta / 2), increasing on
// (-pi, pi). Throws std::domain_error unless theta lies certainly within
// (-pi, pi) (then cos(theta / 2) > 0 on it).
Interval tan_half_enclosure(const Interval& theta);

// 2 atan(t) for every t in the argument, the inverse of tan(theta / 2):
// each end is a double guess moved outward until tan_half_enclosure
// proves it on its side of t (tan(theta / 2) is increasing on (-pi, pi)),
// so no end rests on the libm's atan. An infinite end gives -pi or pi
// (rounded outward). Throws std::domain_error for an empty argument.
Interval theta_from_tan_half(const Interval& t);

// theta * pi / 180.
Interval radians_from_degrees(const Interval& degrees);

}  // namespace dexcube
