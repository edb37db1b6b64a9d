// exact_check.hpp includes only what it uses: the machine description
// (ExactCylinder), not the linear PKM model, whose PkmSpec it only names.
// This file includes nothing else from dexcube, so PkmSpec must still be
// incomplete here.
#include "dexcube/models/exact_check.hpp"

#include <catch2/catch.hpp>

namespace {

// Whether T is a complete type at this point of this file (TU-local, so no
// other file's answer can differ from it).
template <class T>
constexpr bool is_complete = requires { sizeof(T); };

}  // namespace

TEST_CASE("exact_check.hpp does not pull in the linear PKM model", "[exact][includes]") {
  CHECK_FALSE(is_complete<dexcube::PkmSpec>);
  CHECK(is_complete<dexcube::ExactCylinder>);
}
