// Magic Formula PAC2002 / MF-Tyre 5.2: the equations are numbered as in Pacejka (2012), ch. 4.
//
//   pure slip    F = D sin(C atan(B x - E (B x - atan(B x)))) + S_V,   x = slip + S_H   (4.E1-E2)
//   longitudinal Kx = Fz (PKX1 + PKX2 dfz) exp(PKX3 dfz)                                (4.E15)
//   lateral      Ky = PKY1 Fz0' sin(2 atan(Fz / (PKY2 Fz0'))) (1 - PKY3 |gamma|)        (4.E25)
//   combined     Fx = G_xa Fx0, Fy = G_yk Fy0 + S_Vyk (cosine weighting functions)      (4.E50-E67)
//   aligning     Mz = -t Fy0 + Mzr (pneumatic trail and residual torque)                (4.E31-E49)
// with dfz = (Fz - Fz0') / Fz0' and Fz0' = FNOMIN * LFZO.
#include "overtake/vehicle/tire/magic_formula.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "overtake/base/error.hpp"
#include "overtake/base/elementary.hpp"
#include "overtake/vehicle/tire/tir_file.hpp"

namespace overtake::vehicle::tire {
namespace {

double sgn(double x) { return x < 0.0 ? -1.0 : 1.0; }

/// sin(2 atan(x)) = 2 x / (1 + x^2): the load-dependence factor of Ky and sigma_alpha, exact and
/// free of transcendental calls (the hot loop evaluates it 32 times per millisecond).
double sin_2atan(double x) { return 2.0 * x / (1.0 + x * x); }

// The curve helpers and the two pure-slip curves are forced inline (GCC kept them out of line):
// 9.4 M + 4.2 M fewer instructions over the benchmark's 10 000 exchanges, from the call
// overhead and the curve factors returned through memory. written_side_forces stays a call
// (inlining it into both sides of forces() cost 1.8 M more).

/// The Magic Formula curve without its vertical shift. numerics::atan and numerics::sin/cos:
/// double precision, inlined (the library calls were a sixth of the model's instructions).
[[gnu::always_inline]] inline double mf(double B, double C, double D, double E, double x) {
  const double Bx = B * x;
  return D * numerics::sin(C * numerics::atan(Bx - E * (Bx - numerics::atan(Bx))));
}

/// Cosine weighting function G = cos(C atan(B x - E(B x - atan(B x)))) (Pacejka 2012, 4.E54).
[[gnu::always_inline]] inline double weight(double B, double C, double E, double x) {
  const double Bx = B * x;
  return numerics::cos(C * numerics::atan(Bx - E * (Bx - numerics::atan(Bx))));
}

}  // namespace

MagicFormulaCoefficients read_coefficients(const TirFile& f) {
  MagicFormulaCoefficients c;
  c.source = f.name();
  const std::string side = f.has("MODEL", "TYRESIDE") ? f.text("MODEL", "TYRESIDE") : std::string("LEFT");
  if (side == "LEFT" || side == "left" || side == "SYMMETRIC")
    c.written_for = TireSide::left;
  else if (side == "RIGHT" || side == "right")
    c.written_for = TireSide::right;
  else
    f.fail("MODEL", "TYRESIDE", "expected 'LEFT' or 'RIGHT', got '" + side + "'");
  // The Magic Formula version: FITTYP (6 PAC2002, 61 MF 6.1, 62 MF 6.2) and the file format
  // name, which must agree when both are given; neither: PAC2002.
  std::optional<MagicFormulaVersion> by_format, by_fittyp;
  if (f.has("MODEL", "PROPERTY_FILE_FORMAT")) {
    const std::string format = f.text("MODEL", "PROPERTY_FILE_FORMAT");
    if (format == "PAC2002" || format == "MF_05" || format == "PAC2002_52")
      by_format = MagicFormulaVersion::pac2002;
    else if (format == "MF_61" || format == "MF61" || format == "MF_6.1")
      by_format = MagicFormulaVersion::mf61;
    else if (format == "MF_62" || format == "MF62" || format == "MF_6.2")
      by_format = MagicFormulaVersion::mf62;
    else if (format != "ASCII")  // MF 6.x files often name the file's encoding here
      f.fail("MODEL", "PROPERTY_FILE_FORMAT",
             "expected 'PAC2002' (MF-Tyre 5.2), 'MF_61' or 'MF_62' (MF-Tyre 6.1, 6.2), got '" + format + "'");
  }
  if (f.has("MODEL", "FITTYP")) {
    const double fittyp = f.number("MODEL", "FITTYP");
    if (fittyp == 6.0)
      by_fittyp = MagicFormulaVersion::pac2002;
    else if (fittyp == 61.0)
      by_fittyp = MagicFormulaVersion::mf61;
    else if (fittyp == 62.0)
      by_fittyp = MagicFormulaVersion::mf62;
    else {
      char text[32];
      std::snprintf(text, sizeof text, "%g", fittyp);
      f.fail("MODEL", "FITTYP",
             std::string("expected 6 (PAC2002), 61 (MF-Tyre 6.1) or 62 (MF-Tyre 6.2), got ") + text +
                 ": this Magic Formula version is not read");
    }
  }
  if (by_format && by_fittyp && *by_format != *by_fittyp)
    f.fail("MODEL", "FITTYP", "contradicts PROPERTY_FILE_FORMAT '" + f.text("MODEL", "PROPERTY_FILE_FORMAT") + "'");
  c.version = by_fittyp ? *by_fittyp : by_format.value_or(MagicFormulaVersion::pac2002);
  const bool mf6 = c.version != MagicFormulaVersion::pac2002;
  // Every coefficient of a real tire is well below 1e9 in magnitude: a larger one is a typo, and
  // would show up only as an equilibrium or a step that cannot be found.
  auto number_text = [](double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return std::string(text);
  };
  auto plausible = [&](const char* section, const char* key, double value) {
    if (!(std::fabs(value) < 1e9)) f.fail(section, key, "expected a finite number below 1e9 in magnitude, got " + number_text(value));
  };
  auto req = [&](const char* section, const char* key, double& out) {
    out = f.number(section, key);
    plausible(section, key, out);
  };
  auto opt = [&](const char* section, const char* key, double& out) {
    out = f.number_or(section, key, out);
    plausible(section, key, out);
  };
  // Peak friction coefficients: road tires about 1, racing slicks below 2.
  auto friction = [&](const char* section, const char* key, double& out) {
    req(section, key, out);
    if (!(out > 0.0 && out <= 5.0)) f.fail(section, key, "expected a peak friction coefficient in (0, 5], got " + number_text(out));
  };
  auto positive = [&](const char* section, const char* key, double& out) {
    req(section, key, out);
    if (!(out > 0.0)) f.fail(section, key, "expected a number > 0, got " + std::to_string(out));
  };
  opt("MODEL", "VXLOW", c.VXLOW);
  if (!(c.VXLOW > 0.0)) f.fail("MODEL", "VXLOW", "expected a speed > 0 m/s");
  positive("DIMENSION", "UNLOADED_RADIUS", c.UNLOADED_RADIUS);
  positive("VERTICAL", "VERTICAL_STIFFNESS", c.VERTICAL_STIFFNESS);
  opt("VERTICAL", "VERTICAL_DAMPING", c.VERTICAL_DAMPING);
  opt("VERTICAL", "BREFF", c.BREFF);
  opt("VERTICAL", "DREFF", c.DREFF);
  opt("VERTICAL", "FREFF", c.FREFF);
  positive("VERTICAL", "FNOMIN", c.FNOMIN);
  if (mf6) {
    // Pressure: both given, or neither (the fit's own pressure, dpi = 0).
    const char* O = "OPERATING_CONDITIONS";
    if (f.has(O, "INFLPRES") || f.has(O, "NOMPRES")) {
      positive(O, "INFLPRES", c.INFLPRES);
      positive(O, "NOMPRES", c.NOMPRES);
    }
    opt("VERTICAL", "PFZ1", c.PFZ1);
    const char* T = "STRUCTURAL";
    positive(T, "LATERAL_STIFFNESS", c.LATERAL_STIFFNESS);
    positive(T, "LONGITUDINAL_STIFFNESS", c.LONGITUDINAL_STIFFNESS);
    for (auto [key, ref] : {std::pair<const char*, double*>{"PCFY1", &c.PCFY1}, {"PCFY2", &c.PCFY2},
                            {"PCFY3", &c.PCFY3}, {"PCFX1", &c.PCFX1}, {"PCFX2", &c.PCFX2}, {"PCFX3", &c.PCFX3}})
      opt(T, key, *ref);
  }

  const char* S = "SCALING_COEFFICIENTS";
  for (auto [key, ref] : {std::pair<const char*, double*>{"LFZO", &c.LFZO}, {"LCX", &c.LCX}, {"LMUX", &c.LMUX},
                          {"LEX", &c.LEX}, {"LKX", &c.LKX}, {"LHX", &c.LHX}, {"LVX", &c.LVX}, {"LGAX", &c.LGAX},
                          {"LCY", &c.LCY}, {"LMUY", &c.LMUY}, {"LEY", &c.LEY}, {"LKY", &c.LKY}, {"LHY", &c.LHY},
                          {"LVY", &c.LVY}, {"LGAY", &c.LGAY}, {"LTR", &c.LTR}, {"LRES", &c.LRES}, {"LGAZ", &c.LGAZ},
                          {"LXAL", &c.LXAL}, {"LYKA", &c.LYKA}, {"LVYKA", &c.LVYKA}, {"LSGKP", &c.LSGKP},
                          {"LSGAL", &c.LSGAL}, {"LKYC", &c.LKYC}, {"LKZC", &c.LKZC}})
    opt(S, key, *ref);
  if (!(c.LFZO > 0.0)) f.fail(S, "LFZO", "expected a scale factor > 0");

  const char* X = "LONGITUDINAL_COEFFICIENTS";
  positive(X, "PCX1", c.PCX1);
  friction(X, "PDX1", c.PDX1);
  for (auto [key, ref] : {std::pair<const char*, double*>{"PDX2", &c.PDX2}, {"PEX1", &c.PEX1}, {"PEX2", &c.PEX2},
                          {"PEX3", &c.PEX3}, {"PEX4", &c.PEX4}, {"PKX2", &c.PKX2}, {"PKX3", &c.PKX3},
                          {"PHX1", &c.PHX1}, {"PHX2", &c.PHX2}, {"PVX1", &c.PVX1}, {"PVX2", &c.PVX2}})
    req(X, key, *ref);
  positive(X, "PKX1", c.PKX1);
  for (auto [key, ref] : {std::pair<const char*, double*>{"PDX3", &c.PDX3}, {"PTX1", &c.PTX1}, {"PTX2", &c.PTX2},
                          {"PTX3", &c.PTX3}, {"RBX1", &c.RBX1}, {"RBX2", &c.RBX2}, {"RCX1", &c.RCX1},
                          {"REX1", &c.REX1}, {"REX2", &c.REX2}, {"RHX1", &c.RHX1}})
    opt(X, key, *ref);
  if (mf6)
    for (auto [key, ref] : {std::pair<const char*, double*>{"PPX1", &c.PPX1}, {"PPX2", &c.PPX2}, {"PPX3", &c.PPX3},
                            {"PPX4", &c.PPX4}})
      opt(X, key, *ref);

  const char* Y = "LATERAL_COEFFICIENTS";
  positive(Y, "PCY1", c.PCY1);
  friction(Y, "PDY1", c.PDY1);
  req(Y, "PKY1", c.PKY1);
  if (c.PKY1 == 0.0) f.fail(Y, "PKY1", "expected a non-zero cornering stiffness factor");
  positive(Y, "PKY2", c.PKY2);
  for (auto [key, ref] : {std::pair<const char*, double*>{"PDY2", &c.PDY2}, {"PEY1", &c.PEY1}, {"PEY2", &c.PEY2},
                          {"PHY1", &c.PHY1}, {"PHY2", &c.PHY2}, {"PVY1", &c.PVY1}, {"PVY2", &c.PVY2}})
    req(Y, key, *ref);
  for (auto [key, ref] : {std::pair<const char*, double*>{"PDY3", &c.PDY3}, {"PEY3", &c.PEY3}, {"PEY4", &c.PEY4},
                          {"PKY3", &c.PKY3}, {"PHY3", &c.PHY3}, {"PVY3", &c.PVY3}, {"PVY4", &c.PVY4},
                          {"PTY1", &c.PTY1}, {"PTY2", &c.PTY2}, {"RBY1", &c.RBY1}, {"RBY2", &c.RBY2},
                          {"RBY3", &c.RBY3}, {"RCY1", &c.RCY1}, {"REY1", &c.REY1}, {"REY2", &c.REY2},
                          {"RHY1", &c.RHY1}, {"RHY2", &c.RHY2}, {"RVY1", &c.RVY1}, {"RVY2", &c.RVY2},
                          {"RVY3", &c.RVY3}, {"RVY4", &c.RVY4}, {"RVY5", &c.RVY5}, {"RVY6", &c.RVY6}})
    opt(Y, key, *ref);
  if (f.has(Y, "PTY2") && !(c.PTY2 > 0.0)) f.fail(Y, "PTY2", "expected a number > 0");
  if (mf6) {
    for (auto [key, ref] : {std::pair<const char*, double*>{"PPY1", &c.PPY1}, {"PPY2", &c.PPY2}, {"PPY3", &c.PPY3},
                            {"PPY4", &c.PPY4}, {"PPY5", &c.PPY5}, {"PKY4", &c.PKY4}, {"PKY5", &c.PKY5},
                            {"PKY6", &c.PKY6}, {"PKY7", &c.PKY7}, {"PEY5", &c.PEY5}})
      opt(Y, key, *ref);
    if (!(c.PKY4 > 0.0)) f.fail(Y, "PKY4", "expected a curvature factor > 0 (2 is the PAC2002 value)");
    c.PHY3 = 0.0;  // MF 6.x shifts the curve for camber through PKY6 / PKY7 instead
  }

  const char* Z = "ALIGNING_COEFFICIENTS";
  for (auto [key, ref] : {std::pair<const char*, double*>{"QBZ1", &c.QBZ1}, {"QBZ2", &c.QBZ2}, {"QBZ3", &c.QBZ3},
                          {"QBZ4", &c.QBZ4}, {"QBZ5", &c.QBZ5}, {"QBZ9", &c.QBZ9}, {"QBZ10", &c.QBZ10},
                          {"QCZ1", &c.QCZ1}, {"QDZ1", &c.QDZ1}, {"QDZ2", &c.QDZ2}, {"QDZ3", &c.QDZ3},
                          {"QDZ4", &c.QDZ4}, {"QDZ6", &c.QDZ6}, {"QDZ7", &c.QDZ7}, {"QDZ8", &c.QDZ8},
                          {"QDZ9", &c.QDZ9}, {"QEZ1", &c.QEZ1}, {"QEZ2", &c.QEZ2}, {"QEZ3", &c.QEZ3},
                          {"QEZ4", &c.QEZ4}, {"QEZ5", &c.QEZ5}, {"QHZ1", &c.QHZ1}, {"QHZ2", &c.QHZ2},
                          {"QHZ3", &c.QHZ3}, {"QHZ4", &c.QHZ4}})
    opt(Z, key, *ref);
  if (mf6) {
    for (auto [key, ref] : {std::pair<const char*, double*>{"QBZ6", &c.QBZ6}, {"QDZ10", &c.QDZ10},
                            {"QDZ11", &c.QDZ11}, {"PPZ1", &c.PPZ1}, {"PPZ2", &c.PPZ2}})
      opt(Z, key, *ref);
    c.QBZ4 = 0.0;  // not an MF 6.x term (QBZ6 g^2 takes its place)
  }
  c.has_combined_slip = c.RBX1 != 0.0 && c.RBY1 != 0.0;
  return c;
}

MagicFormulaCoefficients load_coefficients(const std::filesystem::path& tir_path) {
  return read_coefficients(TirFile::load(tir_path));
}

MagicFormula::MagicFormula(MagicFormulaCoefficients c, TireSide mounted_on, double road_friction, double measured_friction)
    : c_(std::move(c)), side_(mounted_on), road_friction_(road_friction) {
  OVERTAKE_CHECK(road_friction > 0.0 && measured_friction > 0.0, "tire friction coefficients must be positive");
  mu_scale_ = road_friction / measured_friction;
  Fz0_ = c_.FNOMIN * c_.LFZO;
  mf6_ = c_.version != MagicFormulaVersion::pac2002;
  // MF 6.x pressure: every pressure term is a factor on a constant (exactly 1 for PAC2002 sets,
  // whose pressure terms are zero).
  const double dpi = c_.NOMPRES > 0.0 ? (c_.INFLPRES - c_.NOMPRES) / c_.NOMPRES : 0.0;
  const double p_Kx = 1.0 + c_.PPX1 * dpi + c_.PPX2 * dpi * dpi, p_mux = 1.0 + c_.PPX3 * dpi + c_.PPX4 * dpi * dpi;
  const double p_Ky = 1.0 + c_.PPY1 * dpi, p_Ky_load = 1.0 + c_.PPY2 * dpi;
  const double p_muy = 1.0 + c_.PPY3 * dpi + c_.PPY4 * dpi * dpi;
  if (mf6_) c_.VERTICAL_STIFFNESS *= 1.0 + c_.PFZ1 * dpi;
  // Products of constants, folded once (the forces are evaluated 12 000 times per simulated
  // second per car); each is named after the term it multiplies.
  Folded& k = k_;
  k.inv_Fz0 = 1.0 / Fz0_;
  k.SHy0 = c_.PHY1 * c_.LHY, k.SHy1 = c_.PHY2 * c_.LHY;
  k.Cy = c_.PCY1 * c_.LCY;
  k.muy0 = c_.PDY1 * c_.LMUY * mu_scale_ * p_muy, k.muy1 = c_.PDY2 * c_.LMUY * mu_scale_ * p_muy;
  k.Ey0 = c_.PEY1 * c_.LEY, k.Ey1 = c_.PEY2 * c_.LEY;
  k.Ky0 = c_.PKY1 * Fz0_ * c_.LKY * p_Ky, k.inv_PKY2_Fz0 = 1.0 / (c_.PKY2 * Fz0_ * p_Ky_load);
  k.SVy0 = c_.PVY1 * c_.LVY * c_.LMUY * mu_scale_, k.SVy1 = c_.PVY2 * c_.LVY * c_.LMUY * mu_scale_;
  k.SVy3 = c_.PVY3 * c_.LMUY * mu_scale_ * c_.LKYC, k.SVy4 = c_.PVY4 * c_.LMUY * mu_scale_ * c_.LKYC;
  const double p_Kyg = (1.0 + c_.PPY5 * dpi) * c_.LKYC;
  k.Kyg0 = c_.PKY6 * p_Kyg, k.Kyg1 = c_.PKY7 * p_Kyg;
  k.SHx0 = c_.PHX1 * c_.LHX, k.SHx1 = c_.PHX2 * c_.LHX;
  k.Cx = c_.PCX1 * c_.LCX;
  k.mux0 = c_.PDX1 * c_.LMUX * mu_scale_ * p_mux, k.mux1 = c_.PDX2 * c_.LMUX * mu_scale_ * p_mux;
  k.Ex0 = c_.PEX1 * c_.LEX, k.Ex1 = c_.PEX2 * c_.LEX, k.Ex2 = c_.PEX3 * c_.LEX;
  k.Kx0 = c_.PKX1 * c_.LKX * p_Kx, k.Kx1 = c_.PKX2 * c_.LKX * p_Kx;
  k.SVx0 = c_.PVX1 * c_.LVX * c_.LMUX * mu_scale_, k.SVx1 = c_.PVX2 * c_.LVX * c_.LMUX * mu_scale_;
  k.Bt_scale = c_.LKY / c_.LMUY;
  const double p_trail = 1.0 - c_.PPZ1 * dpi, p_residual = 1.0 + c_.PPZ2 * dpi;
  k.Dt0 = c_.QDZ1 * (c_.UNLOADED_RADIUS / Fz0_) * c_.LTR * p_trail;
  k.Dt1 = c_.QDZ2 * (c_.UNLOADED_RADIUS / Fz0_) * c_.LTR * p_trail;
  k.Br0 = c_.QBZ9 * c_.LKY / c_.LMUY;
  const double Dr_scale = c_.UNLOADED_RADIUS * c_.LMUY * mu_scale_;
  k.Dr_scale = Dr_scale;
  k.Dr0 = c_.QDZ6 * c_.LRES * Dr_scale, k.Dr1 = c_.QDZ7 * c_.LRES * Dr_scale;
  k.Dr2 = c_.QDZ8 * Dr_scale * p_residual, k.Dr3 = c_.QDZ9 * Dr_scale * p_residual;
  k.sigma_alpha = c_.PTY1 * c_.UNLOADED_RADIUS * c_.LFZO * c_.LSGAL, k.inv_PTY2_Fz0 = 1.0 / (c_.PTY2 * Fz0_);
  k.sigma_kappa0 = c_.PTX1 * (c_.UNLOADED_RADIUS / Fz0_) * c_.LSGKP;
  k.sigma_kappa1 = c_.PTX2 * (c_.UNLOADED_RADIUS / Fz0_) * c_.LSGKP;
  k.Re_load = c_.FNOMIN / c_.VERTICAL_STIFFNESS, k.inv_FNOMIN = 1.0 / c_.FNOMIN;
  if (mf6_) {
    k.inv_Cfy = 1.0 / (c_.LATERAL_STIFFNESS * (1.0 + c_.PCFY3 * dpi));
    k.inv_Cfx = 1.0 / (c_.LONGITUDINAL_STIFFNESS * (1.0 + c_.PCFX3 * dpi));
  }
}

// The pure-slip curves take the load as dfz = (Fz - Fz0') / Fz0' and the scaled camber; the
// folded products k_ are those of the equations in the file header (e.g. muy0 = PDY1 LMUY mu).

double MagicFormula::slip_stiffness(double Fz) const {
  const double dfz = (Fz - Fz0_) * k_.inv_Fz0;
  return Fz * (k_.Kx0 + k_.Kx1 * dfz) * std::exp(c_.PKX3 * dfz);
}

double MagicFormula::cornering_stiffness(double gamma, double Fz) const {
  return lateral_stiffness(mf6_ ? numerics::sin(gamma) : gamma * c_.LGAY, Fz);
}

[[gnu::always_inline]] inline double MagicFormula::lateral_stiffness(double gy, double Fz) const {
  // Ky = PKY1 Fz0' sin(PKY4 atan(Fz / ((PKY2 + PKY5 g^2) Fz0'))) (1 - PKY3 |g|); PAC2002's PKY4 is 2.
  if (c_.PKY4 == 2.0 && c_.PKY5 == 0.0)
    return k_.Ky0 * sin_2atan(Fz * k_.inv_PKY2_Fz0) * (1.0 - c_.PKY3 * std::abs(gy));
  const double x = Fz * k_.inv_PKY2_Fz0 * c_.PKY2 / (c_.PKY2 + c_.PKY5 * gy * gy);
  return k_.Ky0 * numerics::sin(c_.PKY4 * numerics::atan(x)) * (1.0 - c_.PKY3 * std::abs(gy));
}

double MagicFormula::lateral_peak(double gamma, double Fz) const {
  const double dfz = (Fz - Fz0_) * k_.inv_Fz0;
  const double gy = gamma * c_.LGAY;
  return (k_.muy0 + k_.muy1 * dfz) * (1.0 - c_.PDY3 * gy * gy) * Fz;
}

[[gnu::always_inline]] inline MagicFormula::PureSlip MagicFormula::pure_lateral(double alpha, double gy, double Fz, double dfz) const {
  PureSlip p;
  p.K = lateral_stiffness(gy, Fz);
  const double SVg = Fz * (k_.SVy3 + k_.SVy4 * dfz) * gy;
  p.SH = k_.SHy0 + k_.SHy1 * dfz;
  if (mf6_) {
    // MF 6.x: camber shifts the curve by (Kyg0 g - SVyg) / Ky (Pacejka 2012, 4.E27-E30).
    if (p.K != 0.0) p.SH += (Fz * (k_.Kyg0 + k_.Kyg1 * dfz) * gy - SVg) / p.K;
  } else {
    p.SH += c_.PHY3 * gy;
  }
  const double ay = alpha + p.SH;
  p.C = k_.Cy;
  p.mu = (k_.muy0 + k_.muy1 * dfz) * (1.0 - c_.PDY3 * gy * gy);
  p.D = p.mu * Fz;
  const double Ey =
      std::min(1.0, (k_.Ey0 + k_.Ey1 * dfz) * (1.0 + c_.PEY5 * gy * gy - (c_.PEY3 + c_.PEY4 * gy) * sgn(ay)));
  p.B = p.D != 0.0 ? p.K / (p.C * p.D) : 0.0;
  p.SV = Fz * (k_.SVy0 + k_.SVy1 * dfz) + SVg;
  p.F = mf(p.B, p.C, p.D, Ey, ay) + p.SV;
  return p;
}

[[gnu::always_inline]] inline MagicFormula::PureSlip MagicFormula::pure_longitudinal(double kappa, double gx, double Fz, double dfz) const {
  PureSlip p;
  p.SH = k_.SHx0 + k_.SHx1 * dfz;
  const double kx = kappa + p.SH;
  p.C = k_.Cx;
  p.mu = (k_.mux0 + k_.mux1 * dfz) * (1.0 - c_.PDX3 * gx * gx);
  p.D = p.mu * Fz;
  const double Ex = std::min(1.0, (k_.Ex0 + k_.Ex1 * dfz + k_.Ex2 * dfz * dfz) * (1.0 - c_.PEX4 * sgn(kx)));
  p.K = Fz * (k_.Kx0 + k_.Kx1 * dfz) * std::exp(c_.PKX3 * dfz);
  p.B = p.D != 0.0 ? p.K / (p.C * p.D) : 0.0;
  p.SV = Fz * (k_.SVx0 + k_.SVx1 * dfz);
  p.F = mf(p.B, p.C, p.D, Ex, kx) + p.SV;
  return p;
}

double MagicFormula::pure_Fx(double kappa, double gamma, double Fz) const {
  return pure_longitudinal(kappa, gamma * c_.LGAX, Fz, (Fz - Fz0_) * k_.inv_Fz0).F;
}

double MagicFormula::pure_Fy(double alpha, double gamma, double Fz) const {
  return pure_lateral(alpha, gamma * c_.LGAY, Fz, (Fz - Fz0_) * k_.inv_Fz0).F;
}

TireForces MagicFormula::written_side_forces(double kappa, double alpha, double gamma, double Fz) const {
  TireForces out;
  if (Fz <= 0.0) return out;
  const double dfz = (Fz - Fz0_) * k_.inv_Fz0;

  // --- pure slip (4.E9-E30); MF 6.x uses the spin camber g* = sin(gamma) (4.E4) unscaled
  const double g_star = mf6_ ? numerics::sin(gamma) : 0.0;
  const PureSlip y = pure_lateral(alpha, mf6_ ? g_star : gamma * c_.LGAY, Fz, dfz);
  const PureSlip x = pure_longitudinal(kappa, mf6_ ? g_star : gamma * c_.LGAX, Fz, dfz);
  const double Fy0 = y.F, Fx0 = x.F;

  // --- combined slip (4.E50-E67), or a friction ellipse when the set has no R coefficients
  if (c_.has_combined_slip) {
    const double Bxa = c_.RBX1 * std::cos(numerics::atan(c_.RBX2 * kappa)) * c_.LXAL;
    const double Cxa = c_.RCX1;
    const double Exa = std::min(1.0, c_.REX1 + c_.REX2 * dfz);
    const double SHxa = c_.RHX1;
    const double Gxa = weight(Bxa, Cxa, Exa, alpha + SHxa) / weight(Bxa, Cxa, Exa, SHxa);
    const double Byk = c_.RBY1 * std::cos(numerics::atan(c_.RBY2 * (alpha - c_.RBY3))) * c_.LYKA;
    const double Cyk = c_.RCY1;
    const double Eyk = std::min(1.0, c_.REY1 + c_.REY2 * dfz);
    const double SHyk = c_.RHY1 + c_.RHY2 * dfz;
    const double Gyk = weight(Byk, Cyk, Eyk, kappa + SHyk) / weight(Byk, Cyk, Eyk, SHyk);
    const double DVyk = y.mu * Fz * (c_.RVY1 + c_.RVY2 * dfz + c_.RVY3 * gamma) * std::cos(numerics::atan(c_.RVY4 * alpha));
    const double SVyk = DVyk * std::sin(c_.RVY5 * numerics::atan(c_.RVY6 * kappa)) * c_.LVYKA;
    out.Fx = Gxa * Fx0;
    out.Fy = Gyk * Fy0 + SVyk;
  } else {
    const double ex = Fx0 / x.D;
    const double ey = Fy0 / y.D;
    const double e = std::sqrt(ex * ex + ey * ey);
    const double scale = e > 1.0 ? 1.0 / e : 1.0;
    out.Fx = Fx0 * scale;
    out.Fy = Fy0 * scale;
  }

  // --- aligning moment (4.E31-E49): pneumatic trail and residual torque
  const double gz = mf6_ ? g_star : gamma * c_.LGAZ;
  const double cos_a = numerics::cos(alpha);
  const double SHt = c_.QHZ1 + c_.QHZ2 * dfz + (c_.QHZ3 + c_.QHZ4 * dfz) * gz;
  const double at = alpha + SHt;
  // PAC2002: (1 + QBZ4 g + QBZ5 |g|) and (1 + QDZ3 g + QDZ4 g^2); MF 6.x: (1 + QBZ5 |g| + QBZ6 g^2)
  // (QBZ4 is zero for it) and (1 + QDZ3 |g| + QDZ4 g^2).
  const double Bt = (c_.QBZ1 + c_.QBZ2 * dfz + c_.QBZ3 * dfz * dfz) *
                    (1.0 + c_.QBZ4 * gz + c_.QBZ5 * std::abs(gz) + c_.QBZ6 * gz * gz) * k_.Bt_scale;
  const double Ct = c_.QCZ1;
  const double Dt = Fz * (k_.Dt0 + k_.Dt1 * dfz) * (1.0 + c_.QDZ3 * (mf6_ ? std::abs(gz) : gz) + c_.QDZ4 * gz * gz);
  const double Et = std::min(1.0, (c_.QEZ1 + c_.QEZ2 * dfz + c_.QEZ3 * dfz * dfz) *
                                      (1.0 + (c_.QEZ4 + c_.QEZ5 * gz) * (2.0 / std::numbers::pi) * numerics::atan(Bt * Ct * at)));
  const double trail = Dt * weight(Bt, Ct, Et, at) * cos_a;
  const double SHf = y.SH + y.SV / y.K;
  const double ar = alpha + SHf;
  const double Br = k_.Br0 + c_.QBZ10 * y.B * y.C;
  double camber_residual = k_.Dr2 + k_.Dr3 * dfz;
  if (mf6_) camber_residual = (camber_residual + (c_.QDZ10 + c_.QDZ11 * dfz) * std::abs(gz) * k_.Dr_scale) * c_.LKZC;
  const double Dr = Fz * ((k_.Dr0 + k_.Dr1 * dfz) + camber_residual * gz);
  const double Mzr = Dr / std::sqrt(1.0 + Br * Br * ar * ar) * cos_a;  // cos(atan(x)) = 1/sqrt(1+x^2)
  out.Mz = -trail * out.Fy + Mzr;
  return out;
}

TireForces MagicFormula::forces(double kappa, double alpha, double gamma, double Fz) const {
  const bool mirrored = (side_ != c_.written_for);
  if (!mirrored) return written_side_forces(kappa, alpha, gamma, Fz);
  TireForces f = written_side_forces(kappa, -alpha, -gamma, Fz);
  f.Fy = -f.Fy;
  f.Mz = -f.Mz;
  return f;
}

double MagicFormula::lateral_relaxation_length(double Fz) const {
  if (mf6_) {
    // sigma_alpha = Ky / C_Fy, C_Fy = LATERAL_STIFFNESS (1 + PCFY1 dfz + PCFY2 dfz^2) (1 + PCFY3 dpi).
    const double dfz = (Fz - Fz0_) * k_.inv_Fz0;
    return std::max(0.01, std::abs(lateral_stiffness(0.0, Fz)) * k_.inv_Cfy / (1.0 + c_.PCFY1 * dfz + c_.PCFY2 * dfz * dfz));
  }
  const double s = k_.sigma_alpha * sin_2atan(Fz * k_.inv_PTY2_Fz0);
  return std::max(0.01, s);
}

double MagicFormula::longitudinal_relaxation_length(double Fz) const {
  const double dfz = (Fz - Fz0_) * k_.inv_Fz0;
  if (mf6_)  // sigma_kappa = Kx / C_Fx, likewise
    return std::max(0.01, slip_stiffness(Fz) * k_.inv_Cfx / (1.0 + c_.PCFX1 * dfz + c_.PCFX2 * dfz * dfz));
  const double s = Fz * (k_.sigma_kappa0 + k_.sigma_kappa1 * dfz) * std::exp(-c_.PTX3 * dfz);
  return std::max(0.01, s);
}

double MagicFormula::effective_rolling_radius(double Fz) const {
  const double rho = std::max(0.0, Fz) * k_.inv_FNOMIN;
  return c_.UNLOADED_RADIUS - k_.Re_load * (c_.DREFF * numerics::atan(c_.BREFF * rho) + c_.FREFF * rho);
}

}  // namespace overtake::vehicle::tire
