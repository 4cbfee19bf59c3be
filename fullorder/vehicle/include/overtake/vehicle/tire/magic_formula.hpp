// Magic Formula tire model, PAC2002 / MF-Tyre 5.2 form.
//
// Sources: Pacejka, Tire and Vehicle Dynamics, 3rd ed. (2012), sections 4.3.2 (pure slip),
// 4.3.3 (combined slip) and 7.2 (relaxation length); MF-Tyre 5.2 equation manual (TNO, 2002),
// whose coefficient names (PCY1, PKY1, RBX1, ...) the .tir files use.
//
// Conventions (ISO / TYDEX W-axis, as the .tir file): slip ratio kappa = (Omega Re - Vx) / |Vx|,
// slip angle tan(alpha) = Vy / |Vx| with Vy the lateral velocity of the contact point, inclination
// gamma positive when the wheel top leans to the wheel's right. Forces on the tire at the contact
// point in the road plane: Fx along the wheel heading, Fy to its left; Mz aligning moment about
// the road normal. With this convention the cornering stiffness PKY1 is negative.
//
// Side: a coefficient set is written for the side in its TYRESIDE key. The tire on the other side
// is its mirror image: F_y(alpha, gamma) -> -F_y(-alpha, -gamma), M_z likewise, F_x(kappa, -alpha,
// -gamma), which is the same as changing the sign of every side-asymmetric term (PHY1/2, PVY1/2,
// QHZ1/2, QDZ6/7, RHY, RVY..., ply steer and conicity).
//
// MF 6.1 and 6.2 (Pacejka 2012, ch. 4.3.2, which is MF 6.1; Besselink, Schmeitz & Pacejka 2010,
// Vehicle System Dynamics 48 suppl., for the pressure terms): the pressure terms (PPX, PPY, PPZ,
// PFZ1) are folded into the constants at construction (the pressure is fixed for a run); Ky takes
// PKY4 and PKY5; camber shifts the lateral curve through the camber stiffness (PKY6, PKY7) instead
// of PHY3; the aligning moment's camber terms are QBZ5 |g| + QBZ6 g^2 (no QBZ4), QDZ3 |g| and
// QDZ10, QDZ11; the relaxation lengths come from the carcass stiffnesses ([STRUCTURAL]). Turn slip
// is not modelled (its factors zeta are 1: paths of radius R give turn slip of order R0 / R, below
// 0.3 % on the roads here); MF 6.2's loaded-radius and contact-patch models are not used (the
// effective rolling radius keeps the BREFF / DREFF / FREFF form the files share).
//
// Road friction: the set describes the tire on the surface it was measured on; a road with
// friction coefficient mu scales the peak factors (LMUX, LMUY) by mu / mu_measured, keeping the
// slip stiffnesses (B C D constant), as in Pacejka 2012 section 4.3.2 (lambda_mu).
#pragma once

#include <filesystem>
#include <string>

namespace overtake::vehicle::tire {

class TirFile;

enum class TireSide { left, right };

/// Which Magic Formula the file's coefficients are for ([MODEL] FITTYP and
/// PROPERTY_FILE_FORMAT): PAC2002 (MF-Tyre 5.2, FITTYP 6), MF 6.1 (FITTYP 61) or MF 6.2 (62).
enum class MagicFormulaVersion { pac2002, mf61, mf62 };

/// The coefficients of a PAC2002 set that this model uses (names as in the .tir file).
struct MagicFormulaCoefficients {
  std::string source;            ///< file it came from
  TireSide written_for = TireSide::left;  ///< TYRESIDE
  MagicFormulaVersion version = MagicFormulaVersion::pac2002;
  // [OPERATING_CONDITIONS] (MF 6.x): the pressure the car runs at and the one the fit is about;
  // dpi = (INFLPRES - NOMPRES) / NOMPRES scales the pressure terms below (0 when either is absent).
  double INFLPRES = 0.0, NOMPRES = 0.0;  ///< [Pa]
  // MF 6.x terms PAC2002 does not have, at their neutral values (PKY4 = 2 is PAC2002's fixed 2).
  double PPX1 = 0, PPX2 = 0, PPX3 = 0, PPX4 = 0;            ///< pressure: Kx, mu_x
  double PPY1 = 0, PPY2 = 0, PPY3 = 0, PPY4 = 0, PPY5 = 0;  ///< pressure: Ky, its load, mu_y, camber stiffness
  double PPZ1 = 0, PPZ2 = 0;                                ///< pressure: pneumatic trail, residual torque
  double PFZ1 = 0;                                          ///< pressure: vertical stiffness (MF 6.2)
  double PKY4 = 2, PKY5 = 0, PKY6 = 0, PKY7 = 0, PEY5 = 0;  ///< Ky shape and camber, camber stiffness, Ey camber
  double QBZ6 = 0, QDZ10 = 0, QDZ11 = 0;                    ///< aligning camber terms
  double LKYC = 1, LKZC = 1;                                ///< camber-stiffness scale factors
  // [STRUCTURAL] (MF 6.x): relaxation lengths from the carcass stiffnesses, sigma = K_slip / C.
  double LATERAL_STIFFNESS = 0, LONGITUDINAL_STIFFNESS = 0;  ///< [N/m]
  double PCFY1 = 0, PCFY2 = 0, PCFY3 = 0, PCFX1 = 0, PCFX2 = 0, PCFX3 = 0;
  // [MODEL]
  double VXLOW = 1.0;            ///< [m/s] speed below which slips are regularised
  // [DIMENSION]
  double UNLOADED_RADIUS = 0.3;  ///< [m]
  // [VERTICAL]
  double VERTICAL_STIFFNESS = 2.0e5;  ///< [N/m]
  double VERTICAL_DAMPING = 500.0;    ///< [N s/m]
  double BREFF = 8.4, DREFF = 0.27, FREFF = 0.07;  ///< effective rolling radius
  double FNOMIN = 4000.0;        ///< [N] nominal load
  // [SCALING_COEFFICIENTS]
  double LFZO = 1, LCX = 1, LMUX = 1, LEX = 1, LKX = 1, LHX = 1, LVX = 1, LGAX = 1;
  double LCY = 1, LMUY = 1, LEY = 1, LKY = 1, LHY = 1, LVY = 1, LGAY = 1;
  double LTR = 1, LRES = 1, LGAZ = 1, LXAL = 1, LYKA = 1, LVYKA = 1, LSGKP = 1, LSGAL = 1;
  // [LONGITUDINAL_COEFFICIENTS]
  double PCX1 = 0, PDX1 = 0, PDX2 = 0, PDX3 = 0, PEX1 = 0, PEX2 = 0, PEX3 = 0, PEX4 = 0;
  double PKX1 = 0, PKX2 = 0, PKX3 = 0, PHX1 = 0, PHX2 = 0, PVX1 = 0, PVX2 = 0;
  double PTX1 = 0, PTX2 = 0, PTX3 = 0;
  double RBX1 = 0, RBX2 = 0, RCX1 = 0, REX1 = 0, REX2 = 0, RHX1 = 0;
  // [LATERAL_COEFFICIENTS]
  double PCY1 = 0, PDY1 = 0, PDY2 = 0, PDY3 = 0, PEY1 = 0, PEY2 = 0, PEY3 = 0, PEY4 = 0;
  double PKY1 = 0, PKY2 = 0, PKY3 = 0, PHY1 = 0, PHY2 = 0, PHY3 = 0;
  double PVY1 = 0, PVY2 = 0, PVY3 = 0, PVY4 = 0, PTY1 = 0, PTY2 = 0;
  double RBY1 = 0, RBY2 = 0, RBY3 = 0, RCY1 = 0, REY1 = 0, REY2 = 0, RHY1 = 0, RHY2 = 0;
  double RVY1 = 0, RVY2 = 0, RVY3 = 0, RVY4 = 0, RVY5 = 0, RVY6 = 0;
  // [ALIGNING_COEFFICIENTS]
  double QBZ1 = 0, QBZ2 = 0, QBZ3 = 0, QBZ4 = 0, QBZ5 = 0, QBZ9 = 0, QBZ10 = 0, QCZ1 = 0;
  double QDZ1 = 0, QDZ2 = 0, QDZ3 = 0, QDZ4 = 0, QDZ6 = 0, QDZ7 = 0, QDZ8 = 0, QDZ9 = 0;
  double QEZ1 = 0, QEZ2 = 0, QEZ3 = 0, QEZ4 = 0, QEZ5 = 0, QHZ1 = 0, QHZ2 = 0, QHZ3 = 0, QHZ4 = 0;
  /// True when the set has the MF 5.2 combined-slip coefficients (RBX1, RBY1 non-zero). Without
  /// them, combined slip falls back to a friction ellipse on the pure-slip peaks.
  bool has_combined_slip = false;
};

/// Reads the coefficients from a parsed .tir file; checks the values the model divides by.
MagicFormulaCoefficients read_coefficients(const TirFile& file);
MagicFormulaCoefficients load_coefficients(const std::filesystem::path& tir_path);

/// Steady-state tire forces at the contact point, wheel axes (see the header comment).
struct TireForces {
  double Fx = 0.0;  ///< [N] longitudinal
  double Fy = 0.0;  ///< [N] lateral
  double Mz = 0.0;  ///< [N m] aligning moment
};

/// A Magic Formula tire mounted on one side of the car, on a road of given friction.
class MagicFormula {
 public:
  /// `road_friction` is the road's coefficient of friction, `measured_friction` that of the
  /// surface the set was measured on (1.0: a dry test surface).
  MagicFormula(MagicFormulaCoefficients c, TireSide mounted_on, double road_friction, double measured_friction = 1.0);

  /// Combined-slip forces for slip ratio kappa [-], slip angle alpha [rad], inclination gamma
  /// [rad] (wheel axes of the mounted side) and vertical load Fz [N] (>= 0).
  TireForces forces(double kappa, double alpha, double gamma, double Fz) const;

  /// Pure-slip pieces (the side the set was written for; tests and plots).
  double pure_Fx(double kappa, double gamma, double Fz) const;
  double pure_Fy(double alpha, double gamma, double Fz) const;
  /// Cornering stiffness dFy/dalpha at the curve's own origin [N/rad] (PKY1..3 form).
  double cornering_stiffness(double gamma, double Fz) const;
  /// Longitudinal slip stiffness dFx/dkappa [N] (PKX1..3 form).
  double slip_stiffness(double Fz) const;
  /// Peak factor Dy = mu_y Fz [N].
  double lateral_peak(double gamma, double Fz) const;

  /// Relaxation lengths [m] (PAC2002: PTY1/PTY2 lateral, PTX1..3 longitudinal), floored at 1 cm.
  double lateral_relaxation_length(double Fz) const;
  double longitudinal_relaxation_length(double Fz) const;
  /// Effective rolling radius [m] (BREFF/DREFF/FREFF form).
  double effective_rolling_radius(double Fz) const;

  const MagicFormulaCoefficients& coefficients() const { return c_; }
  TireSide side() const { return side_; }
  double road_friction() const { return road_friction_; }

 private:
  /// One pure-slip curve at a load: force F = D sin(...) + SV and the factors reused by the
  /// combined-slip and aligning-moment terms.
  struct PureSlip {
    double F = 0.0, B = 0.0, C = 0.0, D = 0.0, K = 0.0, mu = 0.0, SH = 0.0, SV = 0.0;
  };
  /// Load- and camber-independent products of coefficients, folded once at construction.
  struct Folded {
    double inv_Fz0 = 0.0;
    double SHy0 = 0.0, SHy1 = 0.0, Cy = 0.0, muy0 = 0.0, muy1 = 0.0, Ey0 = 0.0, Ey1 = 0.0;
    double Ky0 = 0.0, inv_PKY2_Fz0 = 0.0, SVy0 = 0.0, SVy1 = 0.0, SVy3 = 0.0, SVy4 = 0.0;
    double SHx0 = 0.0, SHx1 = 0.0, Cx = 0.0, mux0 = 0.0, mux1 = 0.0, Ex0 = 0.0, Ex1 = 0.0, Ex2 = 0.0;
    double Kx0 = 0.0, Kx1 = 0.0, SVx0 = 0.0, SVx1 = 0.0;
    double Bt_scale = 0.0, Dt0 = 0.0, Dt1 = 0.0, Br0 = 0.0, Dr0 = 0.0, Dr1 = 0.0, Dr2 = 0.0, Dr3 = 0.0;
    double sigma_alpha = 0.0, inv_PTY2_Fz0 = 0.0, sigma_kappa0 = 0.0, sigma_kappa1 = 0.0;
    double Re_load = 0.0, inv_FNOMIN = 0.0;
    double Dr_scale = 0.0;                         ///< R0 LMUY mu (the residual torque's scale)
    double Kyg0 = 0.0, Kyg1 = 0.0;                 ///< MF 6.x camber stiffness Fz (PKY6 + PKY7 dfz), pressure and LKYC folded
    double inv_Cfy = 0.0, inv_Cfx = 0.0;           ///< MF 6.x: 1 / carcass stiffness at the nominal load, pressure folded
  };
  /// Ky at camber g (g* for MF 6.x, LGAY g for PAC2002) and load Fz [N/rad].
  double lateral_stiffness(double gy, double Fz) const;
  PureSlip pure_lateral(double alpha, double gy, double Fz, double dfz) const;
  PureSlip pure_longitudinal(double kappa, double gx, double Fz, double dfz) const;
  TireForces written_side_forces(double kappa, double alpha, double gamma, double Fz) const;
  MagicFormulaCoefficients c_;
  TireSide side_;
  double road_friction_;
  bool mf6_ = false;  ///< MF 6.1 / 6.2 equations where they differ from PAC2002
  double mu_scale_;   ///< road / measured friction
  double Fz0_;        ///< scaled nominal load FNOMIN * LFZO [N]
  Folded k_;
};

}  // namespace overtake::vehicle::tire
