// Verified enclosures (interval.hpp): Taylor2 derivatives against finite differences and the
// Jet derivative, interval enclosures against point evaluations of the paper's chain.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "test_support.hpp"
#include "wheelleg/interval.hpp"
#include "wheelleg/io/robot_io.hpp"
#include "wheelleg/models/pro3_linkage.hpp"
#include "wheelleg/solvers/rod_length.hpp"

using namespace wheelleg;

namespace {
const Pro3Linkage& linkage() { return *wheelleg::test_support::pro3_robot().pro3; }
double span(double x) { return pro3_chain(linkage(), x).span_mm; }
}  // namespace

TEST(Interval, Taylor2DerivativesOfTheChainMatchFiniteDifferencesAndTheJet) {
  for (double x : {0.7, 5.0, 17.3, 31.876, 41.73, 49.128, 50.0}) {
    const Taylor2<double> t = pro3_chain(linkage(), Taylor2<double>::variable(x)).span_mm;
    EXPECT_NEAR(t.v, span(x), 1e-12);
    EXPECT_NEAR(t.d1, pro3_span_derivative(linkage(), x), 1e-10 * std::fabs(t.d1));
    const double h = 1e-4;
    EXPECT_NEAR(t.d1, (span(x + h) - span(x - h)) / (2 * h), 1e-6) << x;
    const double d2 = (span(x + h) - 2 * span(x) + span(x - h)) / (h * h);
    EXPECT_NEAR(t.d2, d2, 1e-4 + 1e-4 * std::fabs(d2)) << x;
    // The second derivative also as a difference of exact first derivatives.
    const double d2j = (pro3_span_derivative(linkage(), x + h) - pro3_span_derivative(linkage(), x - h)) / (2 * h);
    EXPECT_NEAR(t.d2, d2j, 1e-6 + 1e-6 * std::fabs(d2j)) << x;
  }
}

TEST(Interval, SpanByIdentityIsThePapersChain) {
  // T = sqrt(3) L5 in the cancellation-free form: the chain's values and derivatives.
  for (int i = 0; i <= 500; ++i) {
    const double x = 50.0 * i / 500.0;
    const Taylor2<double> c = pro3_chain(linkage(), Taylor2<double>::variable(x)).span_mm;
    const Taylor2<double> t = pro3_span_by_identity(linkage(), Taylor2<double>::variable(x));
    EXPECT_NEAR(t.v, c.v, 1e-9) << x;
    // Near x = 0 the full chain loses digits to cancellation (alpha3 ... alpha6 swing fast);
    // from 1 mm on both agree to 1e-9.
    EXPECT_NEAR(t.d1, c.d1, x >= 1 ? 1e-9 : 1e-6) << x;
    EXPECT_NEAR(t.d2, c.d2, x >= 1 ? 1e-9 : 1e-3) << x;
    const double h = 1e-3;
    if (x >= h && x <= 50 - h) {
      auto T = [&](double y) { return pro3_span_by_identity(linkage(), y); };
      EXPECT_NEAR(t.d2, (T(x + h) - 2 * T(x) + T(x - h)) / (h * h), 1e-5) << x;
    }
  }
}

TEST(Interval, EnclosuresContainEveryPointValueOfTheSpan) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> start(0.0, 49.9), width(1e-5, 0.5), unit(0, 1);
  for (int k = 0; k < 300; ++k) {
    const double a = k < 20 ? 1e-3 * k : start(rng), b = std::min(50.0, a + width(rng));
    const Taylor2<Interval> e = pro3_span_by_identity(linkage(), Taylor2<Interval>::variable(Interval(a, b)));
    ASSERT_TRUE(e.v.finite() && e.d1.finite() && e.d2.finite()) << a << " " << b;
    for (int q = 0; q < 20; ++q) {
      const double x = q == 0 ? a : q == 1 ? b : a + (b - a) * unit(rng);
      const Taylor2<double> t = pro3_span_by_identity(linkage(), Taylor2<double>::variable(x));
      EXPECT_TRUE(e.v.contains(t.v)) << x;
      EXPECT_TRUE(e.d1.contains(t.d1)) << x;
      EXPECT_TRUE(e.d2.contains(t.d2)) << x;
    }
    // Narrow inputs give narrow enclosures (the table's bins rely on it).
    if (b - a < 1e-2) {
      EXPECT_LT(e.d1.width(), 1e-3 * e.d1.lo) << a;
      EXPECT_LT(e.d2.width(), 0.05 * e.d2.mag()) << a;
    }
  }
  // The full chain's enclosures are valid too (here on narrow inputs away from x = 0).
  for (double a : {5.0, 20.0, 41.73}) {
    const Taylor2<Interval> e = pro3_chain(linkage(), Taylor2<Interval>::variable(Interval(a, a + 1e-4))).span_mm;
    const Taylor2<double> t = pro3_chain(linkage(), Taylor2<double>::variable(a + 5e-5)).span_mm;
    EXPECT_TRUE(e.d1.contains(t.d1) && e.d2.contains(t.d2)) << a;
  }
}

TEST(Interval, ElementaryEnclosures) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-7, 7), w(0, 4);
  for (int k = 0; k < 2000; ++k) {
    const double a0 = u(rng), b0 = u(rng);
    const Interval A(a0, a0 + w(rng)), B(b0, b0 + w(rng));
    for (double s : {0.0, 0.3, 1.0}) {
      const double x = A.lo + s * A.width(), y = B.lo + (1 - s) * B.width();
      EXPECT_TRUE((A + B).contains(x + y));
      EXPECT_TRUE((A - B).contains(x - y));
      EXPECT_TRUE((A * B).contains(x * y));
      if (!B.contains(0)) {
        EXPECT_TRUE((A / B).contains(x / y));
      }
      EXPECT_TRUE(sqr(A).contains(x * x));
      EXPECT_TRUE(cos(A).contains(std::cos(x)));
      EXPECT_TRUE(sin(A).contains(std::sin(x)));
      if (x >= 0) {
        EXPECT_TRUE(sqrt(A).contains(std::sqrt(x)));
      }
      if (std::fabs(x / 7) <= 1) {
        EXPECT_TRUE(acos(A * Interval(1.0 / 7)).contains(std::acos(x / 7)));
      }
    }
  }
  // Extrema inside the interval, and the domain edges.
  EXPECT_EQ(cos(Interval(-0.1, 0.1)).hi, 1.0);
  EXPECT_EQ(cos(Interval(3.0, 3.3)).lo, -1.0);
  EXPECT_EQ(sin(Interval(1.5, 1.6)).hi, 1.0);
  EXPECT_FALSE((Interval(1) / Interval(-1, 1)).finite());
  EXPECT_FALSE(acos(Interval(1.5, 2)).finite());
  const Taylor2<Interval> edge = acos(Taylor2<Interval>::variable(Interval(0.9, 1.0)));
  EXPECT_FALSE(edge.d1.finite());  // unbounded slope at the domain's edge: not certified
}
