// .tir reader: the published file parses; bad files give messages naming file, key and value.
#include <gtest/gtest.h>

#include <string>

#include "overtake/base/error.hpp"
#include "overtake/vehicle/tire/magic_formula.hpp"
#include "overtake/vehicle/tire/tir_file.hpp"

using overtake::base::InputError;
using namespace overtake::vehicle::tire;

namespace {
const std::string kTir = std::string(OVERTAKE_SOURCE_DIR) + "/data/tires/sedan_pac2002.tir";

std::string message_of(const std::string& text) {
  try {
    (void)read_coefficients(TirFile::parse(text, "bad.tir"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kMinimal = R"([MODEL]
TYRESIDE = 'LEFT'
[DIMENSION]
UNLOADED_RADIUS = 0.3
[VERTICAL]
VERTICAL_STIFFNESS = 200000
FNOMIN = 4000
[LONGITUDINAL_COEFFICIENTS]
PCX1 = 1.6
PDX1 = 1.0
PDX2 = 0
PEX1 = 0
PEX2 = 0
PEX3 = 0
PEX4 = 0
PKX1 = 20
PKX2 = 0
PKX3 = 0
PHX1 = 0
PHX2 = 0
PVX1 = 0
PVX2 = 0
[LATERAL_COEFFICIENTS]
PCY1 = 1.3
PDY1 = 1.0
PDY2 = 0
PEY1 = 0
PEY2 = 0
PKY1 = -20
PKY2 = 2
PHY1 = 0
PHY2 = 0
PVY1 = 0
PVY2 = 0
)";
}  // namespace

TEST(TirFile, ReadsThePublishedSedanSet) {
  const TirFile f = TirFile::load(kTir);
  EXPECT_EQ(f.text("MODEL", "TYRESIDE"), "LEFT");
  EXPECT_EQ(f.text("model", "property_file_format"), "PAC2002");  // keys are case-insensitive
  EXPECT_DOUBLE_EQ(f.number("DIMENSION", "UNLOADED_RADIUS"), 0.344);
  EXPECT_DOUBLE_EQ(f.number("LATERAL_COEFFICIENTS", "PKY1"), -21.92);
  EXPECT_DOUBLE_EQ(f.number("LONGITUDINAL_COEFFICIENTS", "PEX4"), -3.7604e-005);
  const MagicFormulaCoefficients c = read_coefficients(f);
  EXPECT_EQ(c.written_for, TireSide::left);
  EXPECT_DOUBLE_EQ(c.FNOMIN, 4850.0);
  EXPECT_DOUBLE_EQ(c.LFZO, 0.81);
  EXPECT_FALSE(c.has_combined_slip);  // the published set has no R* coefficients
  // The asymmetry terms are used as published, not zeroed.
  EXPECT_DOUBLE_EQ(c.PVY1, 0.037318);
  EXPECT_DOUBLE_EQ(c.PHY1, 0.0026747);
}

TEST(TirFile, MinimalSetParses) { EXPECT_EQ(message_of(kMinimal), "no error"); }

TEST(TirFile, MissingKeyNamesSectionAndKey) {
  std::string text = kMinimal;
  text.erase(text.find("PKY1 = -20\n"), std::string("PKY1 = -20\n").size());
  const std::string m = message_of(text);
  EXPECT_NE(m.find("bad.tir"), std::string::npos) << m;
  EXPECT_NE(m.find("[LATERAL_COEFFICIENTS] PKY1"), std::string::npos) << m;
  EXPECT_NE(m.find("missing required key"), std::string::npos) << m;
}

TEST(TirFile, NonNumericValueIsRejected) {
  std::string text = kMinimal;
  text.replace(text.find("PCY1 = 1.3"), 10, "PCY1 = 1.3x");
  const std::string m = message_of(text);
  EXPECT_NE(m.find("[LATERAL_COEFFICIENTS] PCY1"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a finite number, got '1.3x'"), std::string::npos) << m;
}

TEST(TirFile, NonPositiveNominalLoadIsRejected) {
  std::string text = kMinimal;
  text.replace(text.find("FNOMIN = 4000"), 13, "FNOMIN = -4000");
  const std::string m = message_of(text);
  EXPECT_NE(m.find("[VERTICAL] FNOMIN"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a number > 0"), std::string::npos) << m;
}

TEST(TirFile, DuplicateKeyMalformedLinesAndBadSide) {
  EXPECT_NE(message_of(kMinimal + "PVY2 = 0\n").find("duplicate key"), std::string::npos);
  EXPECT_NE(message_of("[MODEL\nX = 1\n").find("malformed section header"), std::string::npos);
  EXPECT_NE(message_of("[MODEL]\nTYRESIDE = 'LEFT\n").find("unterminated quoted string"), std::string::npos);
  EXPECT_NE(message_of("PCX1 = 1\n").find("expected a [SECTION] header"), std::string::npos);
  EXPECT_NE(message_of("[MODEL]\njust words\n").find("expected 'KEY = value'"), std::string::npos);
  std::string text = kMinimal;
  text.replace(text.find("'LEFT'"), 6, "'MIDDLE'");
  EXPECT_NE(message_of(text).find("expected 'LEFT' or 'RIGHT', got 'MIDDLE'"), std::string::npos);
}

TEST(TirFile, MissingFileNamesIt) {
  try {
    (void)TirFile::load("/nonexistent/x.tir");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.tir"), std::string::npos);
  }
}
