// The eigenvalues of a real symmetric 3x3 matrix in closed form, for the
// double-precision point evaluation (point_margins, kappa's margin): no
// iteration and no allocation, in place of Eigen's iterative
// SelfAdjointEigenSolver (timings in docs/performance.md).
//
// Shifted by q = tr(M) / 3 (M first scaled by a power of two if its entries
// are far from 1), B = M - q I has trace 0, p^2 = tr(B^2) / 6, and
// C = B / p has the eigenvalues 2 cos(phi + 2 pi k / 3), k = 0, 1, 2, the
// roots of e^3 - 3 e - 2 r with r = det(C) / 2 = cos(3 phi), phi in
// [0, pi/3] (the trigonometric solution of the depressed characteristic
// cubic; O. K. Smith, Comm. ACM 4(4), 1961). Taking all three from that
// formula is what Eigen's computeDirect does, and it is not accurate near
// a double eigenvalue: there r -> +-1, where acos has an infinite slope,
// so an error u in r moves the two close eigenvalues by up to about
// p sqrt(u), 1e-8 of the spectrum's spread instead of 1e-16 (J. Kopp, Int.
// J. Mod. Phys. C 19, 2008, discusses the same loss).
//
// So only the isolated eigenvalue comes from the cubic: the largest,
// 2 cos(phi), when r >= 0 (phi in [0, pi/6]), the smallest,
// 2 cos(phi + 2 pi/3), when r < 0. Its slope in r is
//   2 sin(phi) / (3 sin(3 phi)) = 2 / (3 (3 - 4 sin^2 phi)),
// at most 1/3 on [0, pi/6] (sin^2 phi <= 1/4), and the same bound holds for
// the smallest, phi + 2 pi/3 in [5 pi/6, pi] in place of phi: the isolated
// eigenvalue is as accurate as r itself, whatever the other two. It is
// found as the root in [sqrt 3, 2] of e^3 - 3 e - 2|r|, signed as r, by
// two Newton steps from a polynomial fit (no acos, no cos). It is also at
// least sqrt 3 from both others (2 sqrt(3) sin(pi/3 - phi) >= sqrt 3), so
// its eigenvector v is well conditioned, and the other two are the
// eigenvalues of C on the plane orthogonal to v: a symmetric 2x2, whose
// eigenvalues are well conditioned (Weyl), and which an error theta in v
// changes only by O(theta^2) (Rayleigh-Ritz: the plane is then theta from
// an invariant subspace). Every step is thus normwise stable, as the
// iterative solver is: tests/solver/eigenvalues_test.cpp bounds
// |lambda_computed - lambda| by 8 u max |lambda| against MPFR, on random
// matrices and near double and triple eigenvalues, and checks that the
// iterative solver does no better there and computeDirect far worse.
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "dexcube/eigenvalues.hpp"

namespace dexcube {
namespace {

// The root in [sqrt 3, 2] of e^3 - 3 e - 2 r for r in [0, 1], i.e.
// 2 cos(acos(r) / 3). The quartic is a Chebyshev fit within 2e-5 of it;
// Newton's error then goes e_k+1 <= (e / (e^2 - 1)) e_k^2 <= 0.87 e_k^2
// (f' = 3 e^2 - 3 >= 6 and f'' = 6 e on the interval): 3e-10, then below
// rounding, which leaves the root within a few ulps (|f| is evaluated to
// about 16 u, and f' >= 6).
[[gnu::always_inline]] inline double isolated_root(double r) {
  double e = 1.73206896 + r * (0.33275167 + r * (-0.09171183 + r * (0.0350062 + r * -0.00812866)));
  for (int k = 0; k < 2; ++k) {
    const double e2 = e * e;
    e -= ((e2 - 3.0) * e - 2.0 * r) / (3.0 * (e2 - 1.0));
  }
  return e;
}

// Quiet comparisons (no FP exception on a NaN, so the compiler may
// evaluate both sides of a select, and vectorise a loop of them).
[[gnu::always_inline]] inline double max_of(double a, double b) { return std::isless(a, b) ? b : a; }
[[gnu::always_inline]] inline double min_of(double a, double b) { return std::isless(b, a) ? b : a; }

// The method without a branch, so that a loop over many matrices is
// vectorised (eigenvalues(span)). False where it does not apply and the
// values are to be ignored: s = max |m_ij| outside [2^-200, 2^200] (a
// square could overflow or matter below underflow), p below 2^-300 s
// (the three are q to far better than rounding), or a NaN.
[[gnu::always_inline]] inline bool eigenvalues_kernel(double a00, double a01, double a02, double a11, double a12,
                                                      double a22, double& lo, double& mid, double& hi) {
  const double s = max_of(max_of(max_of(std::abs(a00), std::abs(a01)), max_of(std::abs(a02), std::abs(a11))),
                          max_of(std::abs(a12), std::abs(a22)));
  const double q = (a00 + a11 + a22) / 3.0;
  const double b00 = a00 - q, b11 = a11 - q, b22 = a22 - q;
  const double p2 = (b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * (a01 * a01 + a02 * a02 + a12 * a12)) / 6.0;
  const double p = std::sqrt(p2);
  const double inv_p = 1.0 / p;
  // C = B / p: trace 0, tr(C^2) = 6, entries at most sqrt 6.
  const double c00 = b00 * inv_p, c11 = b11 * inv_p, c22 = b22 * inv_p;
  const double c01 = a01 * inv_p, c02 = a02 * inv_p, c12 = a12 * inv_p;
  const double det_c = c00 * (c11 * c22 - c12 * c12) - c01 * (c01 * c22 - c12 * c02) + c02 * (c01 * c12 - c11 * c02);
  const double r = min_of(max_of(0.5 * det_c, -1.0), 1.0);
  // the largest for r >= 0, the smallest (minus the largest of -C) for r < 0
  const double e = std::copysign(isolated_root(std::abs(r)), r);

  // v spans the kernel of D = C - e I, of rank 2 (e is simple): the
  // longest of the cross products of two of its rows, each at least of
  // order one as D's two other eigenvalues are at least sqrt 3 from 0.
  const double d0 = c00 - e, d1 = c11 - e, d2 = c22 - e;
  const double x0 = c01 * c12 - c02 * d1, x1 = c02 * c01 - d0 * c12, x2 = d0 * d1 - c01 * c01;  // row 0 x row 1
  const double y0 = c01 * d2 - c02 * c12, y1 = c02 * c02 - d0 * d2, y2 = d0 * c12 - c01 * c02;  // row 0 x row 2
  const double z0 = d1 * d2 - c12 * c12, z1 = c12 * c02 - c01 * d2, z2 = c01 * c12 - d1 * c02;  // row 1 x row 2
  const double nx = x0 * x0 + x1 * x1 + x2 * x2;
  const double ny = y0 * y0 + y1 * y1 + y2 * y2;
  const double nz = z0 * z0 + z1 * z1 + z2 * z2;
  double v0 = x0, v1 = x1, v2 = x2, nv = nx;
  const bool take_y = std::isgreater(ny, nv);
  v0 = take_y ? y0 : v0, v1 = take_y ? y1 : v1, v2 = take_y ? y2 : v2, nv = take_y ? ny : nv;
  const bool take_z = std::isgreater(nz, nv);
  v0 = take_z ? z0 : v0, v1 = take_z ? z1 : v1, v2 = take_z ? z2 : v2, nv = take_z ? nz : nv;
  const double inv_nv = 1.0 / std::sqrt(nv);
  v0 *= inv_nv, v1 *= inv_nv, v2 *= inv_nv;
  // (u, w) an orthonormal basis of the plane orthogonal to the unit v,
  // without a square root (Duff et al., "Building an orthonormal basis,
  // revisited", JCGT 6(1), 2017).
  const double sign = std::copysign(1.0, v2);
  const double a = -1.0 / (sign + v2);
  const double b = v0 * v1 * a;
  const double u0 = 1.0 + sign * v0 * v0 * a, u1 = sign * b, u2 = -sign * v0;
  const double w0 = b, w1 = sign + v1 * v1 * a, w2 = -v1;
  // K = [u w]^T C [u w], C on that plane; its eigenvalues are the other two.
  const double cu0 = c00 * u0 + c01 * u1 + c02 * u2, cu1 = c01 * u0 + c11 * u1 + c12 * u2,
               cu2 = c02 * u0 + c12 * u1 + c22 * u2;
  const double cw0 = c00 * w0 + c01 * w1 + c02 * w2, cw1 = c01 * w0 + c11 * w1 + c12 * w2,
               cw2 = c02 * w0 + c12 * w1 + c22 * w2;
  const double k00 = u0 * cu0 + u1 * cu1 + u2 * cu2;
  const double k01 = w0 * cu0 + w1 * cu1 + w2 * cu2;
  const double k11 = w0 * cw0 + w1 * cw1 + w2 * cw2;
  const double mean = 0.5 * (k00 + k11), half = 0.5 * (k00 - k11);
  const double radius = std::sqrt(half * half + k01 * k01);
  const double l0 = mean - radius, l1 = mean + radius;
  // Ascending whatever the rounding: e is the largest for r >= 0 and the
  // smallest for r < 0, and q + p x is monotone in x.
  lo = q + p * min_of(l0, e);
  mid = q + p * (std::isgreaterequal(r, 0.0) ? min_of(l1, e) : max_of(l0, e));
  hi = q + p * max_of(l1, e);
  // nv is of order one for a finite matrix; not > 0 only with a NaN
  return std::isgreaterequal(s, 0x1p-200) & std::islessequal(s, 0x1p200) &
         std::isgreaterequal(p2, 0x1p-600 * s * s) & std::isgreater(nv, 0.0);
}

// Where the kernel does not apply.
std::array<double, 3> eigenvalues_otherwise(const Sym3<double>& m) {
  const double s = std::max({std::abs(m.a00), std::abs(m.a01), std::abs(m.a02), std::abs(m.a11),
                             std::abs(m.a12), std::abs(m.a22)});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (std::isnan(m.a00 + m.a01 + m.a02 + m.a11 + m.a12 + m.a22) || !(s <= std::numeric_limits<double>::max())) {
    return {nan, nan, nan};
  }
  if (s == 0.0) return {0.0, 0.0, 0.0};
  if (s >= 0x1p-200 && s <= 0x1p200) {
    // p below 2^-300 s: every eigenvalue within 2p of q
    const double q = (m.a00 + m.a11 + m.a22) / 3.0;
    return {q, q, q};
  }
  // Far from 1 (never for the transmission matrices): scaled by a power of
  // two, exactly but for entries that become subnormal (which is below
  // u max |lambda|).
  const int k = std::ilogb(s);
  const auto scaled = [k](double x) { return std::ldexp(x, -k); };
  std::array<double, 3> l = eigenvalues(
      Sym3<double>{scaled(m.a00), scaled(m.a01), scaled(m.a02), scaled(m.a11), scaled(m.a12), scaled(m.a22)});
  for (double& x : l) x = std::ldexp(x, k);
  return l;
}

}  // namespace

std::array<double, 3> eigenvalues(const Sym3<double>& m) {
  std::array<double, 3> l;
  if (eigenvalues_kernel(m.a00, m.a01, m.a02, m.a11, m.a12, m.a22, l[0], l[1], l[2])) return l;
  return eigenvalues_otherwise(m);
}

void eigenvalues(const Sym3Columns& m, std::size_t n, const Ascending3Columns& out) {
  // Through arrays of this function's own, a block at a time: the compiler
  // vectorises the kernel's loop over them, and not over the caller's
  // (which it cannot prove apart). The results are eigenvalues(m[i])'s to
  // the bit: the same IEEE operations, in the same order, in each lane.
  constexpr std::size_t kBlock = 64;
  double a00[kBlock], a01[kBlock], a02[kBlock], a11[kBlock], a12[kBlock], a22[kBlock];
  double lo[kBlock], mid[kBlock], hi[kBlock];
  bool ok[kBlock];
  for (std::size_t first = 0; first < n; first += kBlock) {
    const std::size_t count = std::min(kBlock, n - first);
    for (std::size_t i = 0; i < count; ++i) {
      a00[i] = m.a00[first + i], a01[i] = m.a01[first + i], a02[i] = m.a02[first + i];
      a11[i] = m.a11[first + i], a12[i] = m.a12[first + i], a22[i] = m.a22[first + i];
    }
    for (std::size_t i = 0; i < count; ++i) {
      ok[i] = eigenvalues_kernel(a00[i], a01[i], a02[i], a11[i], a12[i], a22[i], lo[i], mid[i], hi[i]);
    }
    for (std::size_t i = 0; i < count; ++i) {
      if (!ok[i]) {
        const std::array<double, 3> l = eigenvalues_otherwise(Sym3<double>{a00[i], a01[i], a02[i], a11[i], a12[i], a22[i]});
        lo[i] = l[0], mid[i] = l[1], hi[i] = l[2];
      }
      out.lo[first + i] = lo[i], out.mid[first + i] = mid[i], out.hi[first + i] = hi[i];
    }
  }
}

void eigenvalues(std::span<const Sym3<double>> m, std::span<std::array<double, 3>> out) {
  const std::size_t n = std::min(m.size(), out.size());
  constexpr std::size_t kBlock = 64;
  double a00[kBlock], a01[kBlock], a02[kBlock], a11[kBlock], a12[kBlock], a22[kBlock];
  double lo[kBlock], mid[kBlock], hi[kBlock];
  for (std::size_t first = 0; first < n; first += kBlock) {
    const std::size_t count = std::min(kBlock, n - first);
    for (std::size_t i = 0; i < count; ++i) {
      const Sym3<double>& x = m[first + i];
      a00[i] = x.a00, a01[i] = x.a01, a02[i] = x.a02, a11[i] = x.a11, a12[i] = x.a12, a22[i] = x.a22;
    }
    eigenvalues(Sym3Columns{a00, a01, a02, a11, a12, a22}, count, Ascending3Columns{lo, mid, hi});
    for (std::size_t i = 0; i < count; ++i) out[first + i] = {lo[i], mid[i], hi[i]};
  }
}

}  // namespace dexcube
