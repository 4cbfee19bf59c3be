// MF-Tyre 6.1 and 6.2 property files: read as well as PAC2002, equal to it with their extra
// terms at neutral values, the pressure terms and carcass-stiffness relaxation as the equations
// give them, and any other Magic Formula version refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "overtake/base/error.hpp"
#include "overtake/vehicle/tire/magic_formula.hpp"
#include "overtake/vehicle/tire/tir_file.hpp"

using namespace overtake;
using namespace overtake::vehicle::tire;

namespace {

std::string pac2002_text() {
  std::ifstream in(std::string(OVERTAKE_SOURCE_DIR) + "/data/tires/sedan_pac2002.tir");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// The shipped PAC2002 set as an MF 6.x file (FITTYP `fittyp`) with every term MF 6.x adds at
/// its neutral value, and `extra` appended (more keys, in any section).
std::string as_mf6(int fittyp, const std::string& extra = "") {
  std::string t = replaced(pac2002_text(), "PROPERTY_FILE_FORMAT     ='PAC2002'",
                           "PROPERTY_FILE_FORMAT     ='MF_6" + std::to_string(fittyp - 60) + "'\nFITTYP = " +
                               std::to_string(fittyp));
  t += R"(
[OPERATING_CONDITIONS]
INFLPRES = 220000
NOMPRES = 220000
[STRUCTURAL]
LONGITUDINAL_STIFFNESS = 358066
LATERAL_STIFFNESS = 102673
[LATERAL_COEFFICIENTS]
PKY4 = 2
PKY5 = 0
PKY6 = 0
PKY7 = 0
PEY5 = 0
PPY1 = 0.3
PPY2 = 0.2
PPY3 = -0.1
PPY4 = 0.05
PPY5 = 0.4
[LONGITUDINAL_COEFFICIENTS]
PPX1 = -0.4
PPX2 = 0.1
PPX3 = -0.2
PPX4 = 0.1
[ALIGNING_COEFFICIENTS]
QBZ6 = 0
QDZ10 = 0
QDZ11 = 0
PPZ1 = 0.5
PPZ2 = -0.3
)";
  return t + extra;
}

MagicFormulaCoefficients read(const std::string& text) { return read_coefficients(TirFile::parse(text, "test.tir")); }

std::string message_of(const std::string& text) {
  try {
    read(text);
  } catch (const base::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(MagicFormula6, NeutralExtraTermsGiveThePac2002Forces) {
  const MagicFormulaCoefficients pac = read(pac2002_text());
  ASSERT_EQ(pac.version, MagicFormulaVersion::pac2002);
  for (int fittyp : {61, 62}) {
    // Pressure terms are non-zero but INFLPRES = NOMPRES: dpi = 0 makes them neutral too.
    const MagicFormulaCoefficients mf6 = read(as_mf6(fittyp));
    EXPECT_EQ(mf6.version, fittyp == 61 ? MagicFormulaVersion::mf61 : MagicFormulaVersion::mf62);
    for (TireSide side : {TireSide::left, TireSide::right}) {
      const MagicFormula a(pac, side, 0.7), b(mf6, side, 0.7);
      // Zero camber: the camber terms are where the two formulations differ by design (MF 6.x
      // shifts the lateral curve through its camber stiffness and has no PHY3, QBZ4).
      for (double Fz : {1500.0, 4000.0, 6500.0})
        for (double kappa : {-0.2, -0.02, 0.0, 0.01, 0.15})
          for (double alpha : {-0.2, -0.03, 0.0, 0.005, 0.1}) {
            const TireForces fa = a.forces(kappa, alpha, 0.0, Fz), fb = b.forces(kappa, alpha, 0.0, Fz);
            const double scale = std::abs(fa.Fx) + std::abs(fa.Fy) + 1.0;
            EXPECT_NEAR(fb.Fx, fa.Fx, 1e-12 * scale) << fittyp << " " << Fz << " " << kappa << " " << alpha;
            EXPECT_NEAR(fb.Fy, fa.Fy, 1e-12 * scale) << fittyp << " " << Fz << " " << kappa << " " << alpha;
            EXPECT_NEAR(fb.Mz, fa.Mz, 1e-12 * (std::abs(fa.Mz) + 1.0)) << fittyp << " " << Fz << " " << kappa << " " << alpha;
          }
      EXPECT_DOUBLE_EQ(b.effective_rolling_radius(4000.0), a.effective_rolling_radius(4000.0));
    }
  }
}

TEST(MagicFormula6, PressureAndCarcassStiffnessActAsTheEquationsSay) {
  // 10 % above the nominal pressure: Ky x (1 + PPY1 dpi) at the load where Fz / (PKY2 Fz0 (1 + PPY2
  // dpi)) is what it was at Fz / 1.02 (the load factor), mu_y x (1 + PPY3 dpi + PPY4 dpi^2).
  const MagicFormulaCoefficients nominal = read(as_mf6(61));
  const MagicFormulaCoefficients high =
      read(replaced(as_mf6(61), "INFLPRES = 220000", "INFLPRES = 242000"));
  const double dpi = 0.1;
  const MagicFormula a(nominal, TireSide::left, 1.0), b(high, TireSide::left, 1.0);
  const double Fz = 4000.0;
  EXPECT_NEAR(b.cornering_stiffness(0.0, Fz * (1.0 + 0.2 * dpi)) / a.cornering_stiffness(0.0, Fz), 1.0 + 0.3 * dpi, 1e-12);
  EXPECT_NEAR(b.lateral_peak(0.0, Fz) / a.lateral_peak(0.0, Fz), 1.0 - 0.1 * dpi + 0.05 * dpi * dpi, 1e-12);
  EXPECT_NEAR(b.slip_stiffness(Fz) / a.slip_stiffness(Fz), 1.0 - 0.4 * dpi + 0.1 * dpi * dpi, 1e-12);
  // Relaxation from the carcass: sigma_alpha = Ky / C_Fy, sigma_kappa = Kx / C_Fx (no PCF terms).
  const double Fz0 = nominal.FNOMIN * nominal.LFZO;
  EXPECT_NEAR(a.lateral_relaxation_length(Fz0), std::abs(a.cornering_stiffness(0.0, Fz0)) / 102673.0, 1e-12);
  EXPECT_NEAR(a.longitudinal_relaxation_length(Fz0), a.slip_stiffness(Fz0) / 358066.0, 1e-12);
  // Both physical: a few tenths of a metre, as PTY1 / PTX1 give the PAC2002 set.
  const MagicFormula pac(read(pac2002_text()), TireSide::left, 1.0);
  EXPECT_NEAR(a.lateral_relaxation_length(Fz0), pac.lateral_relaxation_length(Fz0), 0.5 * pac.lateral_relaxation_length(Fz0));
}

TEST(MagicFormula6, CamberShiftsTheLateralCurveThroughTheCamberStiffness) {
  // MF 6.x: Fy = F(alpha + SHy0 + (Kyg0 g* - SVyg) / Ky) + SVy0 + SVyg with Kyg0 = Fz (PKY6 +
  // PKY7 dfz) (1 + PPY5 dpi) and SVyg = Fz (PVY3 + PVY4 dfz) g*, so at zero slip
  //   dFy/dg* = F' (Kyg0' - SVyg') / Ky + SVyg',   F' = dFy/dalpha there.
  // (The set's PEY4, curvature with camber, is set to zero: it adds a first-order camber term of
  // its own through E, 1e-4 of the slope here.)
  const std::string pey4 = "PEY4                     = -760.14";
  const MagicFormulaCoefficients c =
      read(replaced(replaced(as_mf6(61), "PKY6 = 0\n", "PKY6 = -0.9\n"), pey4, "PEY4 = 0"));
  const MagicFormula mf(c, TireSide::left, 1.0);
  const double Fz = c.FNOMIN * c.LFZO, g = 1e-6, h = 1e-6;  // dfz = 0; terms of second order in g are 1e-6 of it
  const double slope = (mf.pure_Fy(0.0, g, Fz) - mf.pure_Fy(0.0, -g, Fz)) / (2.0 * std::sin(g));
  const double F_alpha = (mf.pure_Fy(h, 0.0, Fz) - mf.pure_Fy(-h, 0.0, Fz)) / (2.0 * h);
  const double Kyg = Fz * -0.9, SVyg = Fz * c.PVY3 * c.LMUY;
  const double expected = F_alpha * (Kyg - SVyg) / mf.cornering_stiffness(0.0, Fz) + SVyg;
  EXPECT_NEAR(slope, expected, 1e-5 * std::abs(expected));
  EXPECT_NEAR(slope, Kyg, 0.01 * std::abs(Kyg));  // and close to Kyg0 itself
}

TEST(MagicFormula6, OtherVersionsAndContradictionsAreRefusedByName) {
  const std::string fittyp52 = replaced(pac2002_text(), "PROPERTY_FILE_FORMAT     ='PAC2002'", "FITTYP = 52");
  const std::string m = message_of(fittyp52);
  EXPECT_NE(m.find("[MODEL] FITTYP"), std::string::npos) << m;
  EXPECT_NE(m.find("expected 6 (PAC2002), 61 (MF-Tyre 6.1) or 62 (MF-Tyre 6.2), got 52"), std::string::npos) << m;
  const std::string both = replaced(pac2002_text(), "PROPERTY_FILE_FORMAT     ='PAC2002'",
                                    "PROPERTY_FILE_FORMAT     ='PAC2002'\nFITTYP = 61");
  EXPECT_NE(message_of(both).find("contradicts PROPERTY_FILE_FORMAT 'PAC2002'"), std::string::npos) << message_of(both);
  const std::string format = replaced(pac2002_text(), "'PAC2002'", "'MF_52'");
  EXPECT_NE(message_of(format).find("[MODEL] PROPERTY_FILE_FORMAT"), std::string::npos) << message_of(format);
  // An MF 6.x file without its carcass stiffness: the relaxation lengths cannot be formed.
  const std::string no_carcass = replaced(as_mf6(62), "LATERAL_STIFFNESS = 102673\n", "");
  EXPECT_NE(message_of(no_carcass).find("[STRUCTURAL] LATERAL_STIFFNESS"), std::string::npos) << message_of(no_carcass);
  // Pressure: one of the two alone is refused.
  const std::string half = replaced(as_mf6(61), "NOMPRES = 220000\n", "");
  EXPECT_NE(message_of(half).find("[OPERATING_CONDITIONS] NOMPRES"), std::string::npos) << message_of(half);
}
