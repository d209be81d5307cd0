// EnergyTank valves (eq. 28-30), their smooth transitions, the rate (eq. 27), bounds, validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "passid/wbc/energy_tank.hpp"

namespace passid::wbc {
namespace {

TankParameters paperParameters() {
  TankParameters p;  // the paper's: E_max 5 J, E_min 0.1 J, P_low -1 W
  p.e_max = 5.0;
  p.e_min = 0.1;
  p.p_low = -1.0;
  p.e_init = 3.0;
  p.energy_band = 0.1;
  p.power_band = 0.1;
  return p;
}

EnergyTank tankAt(double energy, const TankParameters& p = paperParameters()) {
  EnergyTank tank(p);
  tank.setEnergy(energy);
  return tank;
}

TEST(EnergyTank, StartsAtInitialEnergyAndResets) {
  EnergyTank tank(paperParameters());
  EXPECT_DOUBLE_EQ(tank.energy(), 3.0);
  tank.integrate(2.0, 0.5);
  EXPECT_DOUBLE_EQ(tank.energy(), 4.0);
  tank.reset();
  EXPECT_DOUBLE_EQ(tank.energy(), 3.0);
}

TEST(EnergyTank, AlphaIsOneWhenFullWithInflow) {
  for (double e : {5.0, 5.2, 7.0}) {
    const EnergyTank tank = tankAt(e);
    for (double b_sigma : {0.1, 0.5, 3.0}) {
      // Net inflow beta gamma B_sigma - B_phi at or above the power band.
      const TankCoefficients c = tank.coefficients(b_sigma, 0.0);
      EXPECT_DOUBLE_EQ(c.alpha, 1.0) << "E " << e << " B_sigma " << b_sigma;
      EXPECT_DOUBLE_EQ(EnergyTank::rate(c, b_sigma, 0.0), 0.0);
    }
    // Inflow from the uncontrollable side (B_phi < 0) also closes the valve.
    EXPECT_DOUBLE_EQ(tank.coefficients(0.0, -1.0).alpha, 1.0);
  }
}

TEST(EnergyTank, AlphaIsZeroWhenNotFullOrDraining) {
  for (double e : {0.0, 0.1, 3.0, 4.85, 4.9}) {
    const EnergyTank tank = tankAt(e);
    for (double b_sigma : {-3.0, -0.5, 0.0, 0.5, 3.0})
      EXPECT_DOUBLE_EQ(tank.coefficients(b_sigma, 0.0).alpha, 0.0) << "E " << e;
  }
  // Full but the net flow empties it: the valve stays open.
  const EnergyTank full = tankAt(5.0);
  for (double b_sigma : {-3.0, -0.5, 0.0})
    EXPECT_DOUBLE_EQ(full.coefficients(b_sigma, 0.0).alpha, 0.0) << "B_sigma " << b_sigma;
  EXPECT_DOUBLE_EQ(full.coefficients(0.5, 0.6).alpha, 0.0);
}

TEST(EnergyTank, BetaIsZeroWhenEmptyWithOutflow) {
  for (double e : {0.1, 0.05, 0.0, -0.3}) {
    const EnergyTank tank = tankAt(e);
    for (double b_sigma : {-0.1, -0.5, -3.0})
      EXPECT_DOUBLE_EQ(tank.coefficients(b_sigma, 0.0).beta, 0.0)
          << "E " << e << " B_sigma " << b_sigma;
    // Outflow through B_phi (gravity, Coriolis, contacts) with no task power.
    EXPECT_DOUBLE_EQ(tank.coefficients(0.0, 0.5).beta, 0.0);
  }
}

TEST(EnergyTank, BetaIsOneWhenNotEmptyOrFilling) {
  for (double e : {0.2, 0.25, 3.0, 5.0, 6.0}) {
    const EnergyTank tank = tankAt(e);
    for (double b_sigma : {-3.0, -0.5, 0.0, 0.5, 3.0})
      EXPECT_DOUBLE_EQ(tank.coefficients(b_sigma, 0.3).beta, 1.0) << "E " << e;
  }
  // Empty but filling (net flow >= 0).
  const EnergyTank empty = tankAt(0.1);
  for (double b_sigma : {0.0, 0.5, 3.0})
    EXPECT_DOUBLE_EQ(empty.coefficients(b_sigma, 0.0).beta, 1.0) << "B_sigma " << b_sigma;
  EXPECT_DOUBLE_EQ(empty.coefficients(0.0, -0.5).beta, 1.0);
}

TEST(EnergyTank, GammaLimitsTheDrawnPowerToPLow) {
  const EnergyTank tank = tankAt(3.0);
  for (double b_sigma : {-1.5, -2.0, -10.0, -1e3}) {
    const TankCoefficients c = tank.coefficients(b_sigma, 0.0);
    EXPECT_DOUBLE_EQ(c.gamma, -1.0 / b_sigma) << "B_sigma " << b_sigma;
    EXPECT_NEAR(c.gamma * b_sigma, -1.0, 1e-12);
    EXPECT_GE(c.gamma, 0.0);
    EXPECT_LE(c.gamma, 1.0);
  }
  for (double b_sigma : {-1.0, -0.999, -0.5, 0.0, 0.5, 10.0})
    EXPECT_DOUBLE_EQ(tank.coefficients(b_sigma, 0.0).gamma, 1.0) << "B_sigma " << b_sigma;
  // gamma does not depend on the stored energy.
  EXPECT_DOUBLE_EQ(tankAt(0.1).coefficients(-4.0, 0.0).gamma, 0.25);
  EXPECT_DOUBLE_EQ(tankAt(5.0).coefficients(-4.0, 0.0).gamma, 0.25);

  TankParameters p = paperParameters();
  p.p_low = 0.0;  // no power may be drawn at all
  EXPECT_DOUBLE_EQ(tankAt(3.0, p).coefficients(-2.0, 0.0).gamma, 0.0);
  EXPECT_DOUBLE_EQ(tankAt(3.0, p).coefficients(2.0, 0.0).gamma, 1.0);
  p.p_low = 0.5;  // outside eq. 28's condition P_low <= 0 (not a valid setting): gamma = 1
  EXPECT_DOUBLE_EQ(tankAt(3.0, p).coefficients(-2.0, 0.0).gamma, 1.0);
}

TEST(EnergyTank, TheReferenceLimitAddsWhatTheReferencesDrawToPLow) {
  // constant (eq. 28): the threshold is P_low whatever the references draw
  const EnergyTank constant = tankAt(3.0);
  for (double b_ref : {-20.0, -1.0, 0.0, 5.0})
    EXPECT_DOUBLE_EQ(constant.powerThreshold(b_ref), -1.0) << "B_ref " << b_ref;
  // reference (ref. [12]): P_low below what the references draw; a reference that returns
  // energy (B_ref > 0) does not raise the threshold above P_low
  TankParameters p = paperParameters();
  p.power_limit = PowerLimit::Reference;
  const EnergyTank reference = tankAt(3.0, p);
  EXPECT_DOUBLE_EQ(reference.powerThreshold(-9.0), -10.0);
  EXPECT_DOUBLE_EQ(reference.powerThreshold(0.0), -1.0);
  EXPECT_DOUBLE_EQ(reference.powerThreshold(4.0), -1.0);
  EXPECT_DOUBLE_EQ(reference.powerThreshold(std::nan("")), -1.0);  // no reference power: P_low
  // gamma against it: a draw the references account for passes, the excess is cut to P_low
  const double threshold = reference.powerThreshold(-9.0);
  EXPECT_DOUBLE_EQ(reference.coefficients(-9.5, 0.0, threshold).gamma, 1.0);
  EXPECT_DOUBLE_EQ(reference.coefficients(-20.0, 0.0, threshold).gamma, 0.5);
  EXPECT_DOUBLE_EQ(constant.coefficients(-9.5, 0.0).gamma, 1.0 / 9.5);
}

TEST(EnergyTank, GammaIsContinuousAndMonotoneAcrossPLow) {
  const EnergyTank tank = tankAt(3.0);
  double prev = tank.coefficients(-3.0, 0.0).gamma;
  for (double b = -3.0 + 1e-4; b <= 1.0; b += 1e-4) {
    const double g = tank.coefficients(b, 0.0).gamma;
    EXPECT_LE(std::abs(g - prev), 1.2e-4) << "B_sigma " << b;
    EXPECT_GE(g, prev - 1e-15) << "B_sigma " << b;  // non-decreasing in B_sigma
    prev = g;
  }
}

// Samples (E, B_sigma) on a fine grid across the energy and power bands and checks that no
// coefficient jumps between neighbouring samples, and that each is monotone in E.
void checkSmoothOverBand(double e_lo, double e_hi, double b_phi) {
  const double de = 2e-4, db = 2e-4, b_lo = -0.6, b_hi = 0.6;
  const int ne = static_cast<int>(std::round((e_hi - e_lo) / de));
  const int nb = static_cast<int>(std::round((b_hi - b_lo) / db));
  // Max slope of the quintic smoothstep is 15/8 per band: 15/8 * 2e-4 / 0.1 = 3.75e-3 per
  // step; a product of two such factors at most doubles it.
  const double bound = 8e-3;
  std::vector<TankCoefficients> row(nb + 1), prev_row(nb + 1);
  double worst = 0.0;
  int non_monotone = 0;
  bool saw_alpha = false, saw_beta = false;
  for (int i = 0; i <= ne; ++i) {
    const EnergyTank tank = tankAt(e_lo + i * de);
    for (int j = 0; j <= nb; ++j) {
      const double b = b_lo + j * db;
      row[j] = tank.coefficients(b, b_phi);
      saw_alpha |= row[j].alpha > 0.01 && row[j].alpha < 0.99;
      saw_beta |= row[j].beta > 0.01 && row[j].beta < 0.99;
      auto jump = [](const TankCoefficients& a, const TankCoefficients& c) {
        return std::max(
            {std::abs(a.alpha - c.alpha), std::abs(a.beta - c.beta), std::abs(a.gamma - c.gamma)});
      };
      if (j > 0) worst = std::max(worst, jump(row[j], row[j - 1]));
      if (i > 0) {
        worst = std::max(worst, jump(row[j], prev_row[j]));
        // More energy: alpha can only close more, beta only open more.
        if (row[j].alpha < prev_row[j].alpha - 1e-15 || row[j].beta < prev_row[j].beta - 1e-15)
          ++non_monotone;
      }
      EXPECT_GE(row[j].alpha, 0.0);
      EXPECT_LE(row[j].alpha, 1.0);
      EXPECT_GE(row[j].beta, 0.0);
      EXPECT_LE(row[j].beta, 1.0);
    }
    std::swap(row, prev_row);
  }
  EXPECT_LE(worst, bound) << "E in [" << e_lo << ", " << e_hi << "], B_phi " << b_phi;
  EXPECT_EQ(non_monotone, 0);
  EXPECT_TRUE(saw_alpha || saw_beta) << "the grid never crossed a transition";
}

TEST(EnergyTank, ValvesAreSmoothAcrossTheEmptyBand) {
  checkSmoothOverBand(0.05, 0.25, 0.0);
  checkSmoothOverBand(0.05, 0.25, 0.05);
}

TEST(EnergyTank, ValvesAreSmoothAcrossTheFullBand) {
  checkSmoothOverBand(4.85, 5.05, 0.0);
  checkSmoothOverBand(4.85, 5.05, -0.05);
}

TEST(EnergyTank, ValvesAreMonotoneInTheNetFlow) {
  // alpha grows with the inflow (full tank); beta grows as the outflow shrinks (empty tank).
  const EnergyTank full = tankAt(4.97), empty = tankAt(0.13);
  double a_prev = -1.0, b_prev = -1.0;
  for (double b = -0.3; b <= 0.3; b += 1e-3) {
    const double a = full.coefficients(b, 0.0).alpha, be = empty.coefficients(b, 0.0).beta;
    EXPECT_GE(a, a_prev - 1e-15) << b;
    EXPECT_GE(be, b_prev - 1e-15) << b;
    a_prev = a;
    b_prev = be;
  }
  EXPECT_GT(a_prev, 0.5);  // partially full: alpha well above 0 at strong inflow
  EXPECT_LT(empty.coefficients(-0.3, 0.0).beta, 0.5);
}

TEST(EnergyTank, RateIsEquation27) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0), flow(-5.0, 5.0);
  for (int k = 0; k < 1000; ++k) {
    const TankCoefficients c{unit(rng), unit(rng), unit(rng)};
    const double bs = flow(rng), bp = flow(rng);
    EXPECT_NEAR(EnergyTank::rate(c, bs, bp), (1.0 - c.alpha) * (c.beta * c.gamma * bs - bp), 1e-14);
  }
  // With the tank's own coefficients: mid-tank, no regulation, rate = B_sigma - B_phi.
  const EnergyTank mid = tankAt(2.5);
  EXPECT_DOUBLE_EQ(EnergyTank::rate(mid.coefficients(0.7, 0.2), 0.7, 0.2), 0.5);
  // Regulated draw: the tasks take exactly P_low.
  EXPECT_NEAR(EnergyTank::rate(mid.coefficients(-4.0, 0.0), -4.0, 0.0), -1.0, 1e-15);
  // Empty tank, tasks cut: only the uncontrollable flow remains.
  EXPECT_DOUBLE_EQ(EnergyTank::rate(tankAt(0.1).coefficients(-0.5, 0.2), -0.5, 0.2), -0.2);
}

// Integrates a long random sequence of flows at dt = 1e-3 through admissibleRate: either raw
// rates (which hit both bounds) or the rates of eq. 27 with the tank's own valves.
void runRandomFlows(bool through_valves) {
  const TankParameters p = paperParameters();
  EnergyTank tank(p);
  const double dt = 1e-3;
  std::mt19937 rng(through_valves ? 42 : 43);
  std::uniform_real_distribution<double> noise(-30.0, 30.0), bias(-20.0, 20.0);
  int at_min = 0, at_max = 0, limited = 0;
  for (int phase = 0; phase < 100; ++phase) {
    const double drift = bias(rng);  // a biased flow so the tank reaches its bounds
    for (int k = 0; k < 1000; ++k) {
      const double bs = drift + noise(rng), bp = -0.5 * drift + noise(rng);
      const double r =
          through_valves ? EnergyTank::rate(tank.coefficients(bs, bp), bs, bp) : bs - bp;
      const double ra = tank.admissibleRate(r, dt);
      if (ra != r) ++limited;
      tank.integrate(ra, dt);
      const double e = tank.energy();
      ASSERT_GE(e, p.e_min - 1e-12) << "phase " << phase << " step " << k;
      ASSERT_LE(e, p.e_max + 1e-12) << "phase " << phase << " step " << k;
      at_min += e < p.e_min + 1e-9;
      at_max += e > p.e_max - 1e-9;
    }
  }
  EXPECT_GT(at_min, 0);
  EXPECT_GT(limited, 0);
  // Through the valves, alpha closes the inflow smoothly before E_max (E only approaches it).
  if (!through_valves) {
    EXPECT_GT(at_max, 0);
  }
}

TEST(EnergyTank, AdmissibleRateKeepsTheEnergyInBounds) {
  runRandomFlows(false);
}

TEST(EnergyTank, AdmissibleRateKeepsTheEnergyInBoundsThroughTheValves) {
  runRandomFlows(true);
}

TEST(EnergyTank, AdmissibleRateInsideAndOutsideTheBounds) {
  const double dt = 1e-3;
  // Inside: unchanged while the step stays within the bounds.
  const EnergyTank mid = tankAt(2.5);
  for (double r : {-100.0, -1.0, 0.0, 1.0, 100.0}) EXPECT_DOUBLE_EQ(mid.admissibleRate(r, dt), r);
  // Limited exactly to the bound.
  const EnergyTank near_max = tankAt(4.999);
  EXPECT_NEAR(near_max.admissibleRate(10.0, dt), 1.0, 1e-9);
  const EnergyTank near_min = tankAt(0.101);
  EXPECT_NEAR(near_min.admissibleRate(-10.0, dt), -1.0, 1e-9);
  // Started outside: it may come back but not leave further.
  const EnergyTank above = tankAt(6.0), below = tankAt(0.05);
  EXPECT_DOUBLE_EQ(above.admissibleRate(3.0, dt), 0.0);
  EXPECT_DOUBLE_EQ(above.admissibleRate(-3.0, dt), -3.0);
  EXPECT_DOUBLE_EQ(below.admissibleRate(-3.0, dt), 0.0);
  EXPECT_DOUBLE_EQ(below.admissibleRate(3.0, dt), 3.0);
}

TEST(TankParameters, DefaultsAreThePapersAndValid) {
  const TankParameters p;
  EXPECT_EQ(p.validate(), "");
  EXPECT_DOUBLE_EQ(p.e_max, 5.0);
  EXPECT_DOUBLE_EQ(p.e_min, 0.1);
  EXPECT_DOUBLE_EQ(p.p_low, -1.0);
  TankParameters edge = paperParameters();
  edge.p_low = 0.0;
  edge.e_init = edge.e_min;
  EXPECT_EQ(edge.validate(), "");
  edge.e_init = edge.e_max;
  EXPECT_EQ(edge.validate(), "");
}

TEST(TankParameters, ValidateRejectsBadValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* field;  // expected in the message
    double TankParameters::*member;
    double value;
  };
  const Case cases[] = {
      {"e_max", &TankParameters::e_max, nan},
      {"e_max", &TankParameters::e_max, inf},
      {"e_min", &TankParameters::e_min, nan},
      {"e_min", &TankParameters::e_min, -inf},
      {"p_low", &TankParameters::p_low, nan},
      {"e_init", &TankParameters::e_init, inf},
      {"energy_band", &TankParameters::energy_band, nan},
      {"power_band", &TankParameters::power_band, inf},
      {"e_min", &TankParameters::e_min, 0.0},
      {"e_min", &TankParameters::e_min, -0.5},
      {"e_max", &TankParameters::e_max, 0.1},     // == e_min
      {"e_max", &TankParameters::e_max, 0.05},    // < e_min
      {"p_low", &TankParameters::p_low, 0.5},     // must be <= 0
      {"e_init", &TankParameters::e_init, 0.05},  // below e_min
      {"e_init", &TankParameters::e_init, 5.5},   // above e_max
      {"energy_band", &TankParameters::energy_band, 0.0},
      {"power_band", &TankParameters::power_band, -1.0},
  };
  for (const Case& c : cases) {
    TankParameters p = paperParameters();
    p.*c.member = c.value;
    const std::string why = p.validate();
    EXPECT_NE(why, "") << c.field << " = " << c.value;
    EXPECT_NE(why.find(c.field), std::string::npos) << why;
  }
}

}  // namespace
}  // namespace passid::wbc
