// Box verification, the paper's module M(B) (§4.1).
#pragma once

#include <cstddef>

#include "dexcube/box.hpp"
#include "dexcube/criterion.hpp"
#include "dexcube/mechanism.hpp"

namespace dexcube {

// Three-valued answer; deliberately not convertible to bool.
enum class Verdict {
  Inside,   // every point of the box is dextrous
  Outside,  // no point of the box is dextrous
  Unknown,  // neither could be proven
};

const char* to_string(Verdict v);

// Proves a box Inside or Outside the dextrous workspace.
//
// Inside: the box lies strictly inside every cylinder, det P_lo and det P_hi
// are certainly nonzero on it (so the inertia of both pencils is constant on
// the connected box), and at the box centre both are positive definite
// (Jacobi: leading minors certainly positive).
// Outside: the box is outside one cylinder, or some diagonal entry of P_hi
// is certainly negative, or det P_lo or det P_hi is certainly negative (an
// odd number of negative eigenvalues), or the inertia is constant and the
// centre has a negative eigenvalue.
// Determinants are enclosed by the natural extension intersected with the
// mean-value form f(c) + grad f(X) (X - c), gradients by forward-mode AD.
Verdict verify(const Mechanism& mech, const Box& box, const Criteria& criteria);

struct CertifyOptions {
  std::size_t max_boxes = 200000;  // verifications before giving up
  double min_width = 1e-9;         // pieces narrower than this are not split
};

struct CertifyResult {
  Verdict verdict = Verdict::Unknown;  // Inside: every piece proven Inside
  std::size_t boxes = 0;               // verifications spent
};

// Proves a whole box Inside by bisecting it until every piece is Inside;
// returns Outside as soon as a piece is proven Outside, Unknown when the
// budget is spent. Depth-first, so memory stays proportional to the depth.
CertifyResult certify_inside(const Mechanism& mech, const Box& box, const Criteria& criteria,
                             const CertifyOptions& options = {});

}  // namespace dexcube
