// Quantities with units (units.hpp): every spelling the model files use, and
// the errors for a missing, unknown or wrong unit.
#include <gtest/gtest.h>

#include "traction/model/units.hpp"

using namespace traction;

namespace {
double si(const std::string& text, Dimension d) {
  const ParsedQuantity q = parse_quantity(text, d);
  EXPECT_TRUE(q.error.empty()) << text << ": " << q.error;
  return q.si;
}
std::string err(const std::string& text, Dimension d) { return parse_quantity(text, d).error; }
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}  // namespace

TEST(Units, LengthsAnglesMasses) {
  EXPECT_DOUBLE_EQ(si("4.0 mm", Dimension::length), 0.004);
  EXPECT_DOUBLE_EQ(si("1.5 cm", Dimension::length), 0.015);
  EXPECT_DOUBLE_EQ(si("-0.185 m", Dimension::length), -0.185);
  EXPECT_DOUBLE_EQ(si("+1.1 mm", Dimension::length), 0.0011);
  EXPECT_DOUBLE_EQ(si("5.5 deg", Dimension::angle), 5.5 * kDeg);
  EXPECT_DOUBLE_EQ(si("0.1 rad", Dimension::angle), 0.1);
  EXPECT_DOUBLE_EQ(si("4.69 kg", Dimension::mass), 4.69);
  EXPECT_DOUBLE_EQ(si("220 g", Dimension::mass), 0.22);
  EXPECT_DOUBLE_EQ(si("2 s", Dimension::time), 2.0);
  EXPECT_DOUBLE_EQ(si("148 N", Dimension::force), 148.0);
  EXPECT_DOUBLE_EQ(si("6 Nm", Dimension::moment), 6.0);
  EXPECT_DOUBLE_EQ(si("6 N.m", Dimension::moment), 6.0);
}

TEST(Units, InertiaSpellings) {
  for (const char* t : {"469 kg.cm2", "469 kg*cm^2",
                        "469 kg\xC2\xB7"
                        "cm\xC2\xB2",
                        "469 kgcm2"})
    EXPECT_NEAR(si(t, Dimension::inertia), 0.0469, 1e-15) << t;
  EXPECT_DOUBLE_EQ(si("1.2429 kg.m2", Dimension::inertia), 1.2429);
}

TEST(Units, StiffnessAndDamping) {
  EXPECT_DOUBLE_EQ(si("63.5 N/mm", Dimension::lin_stiffness), 63500.0);
  EXPECT_DOUBLE_EQ(si("20000 N/m", Dimension::lin_stiffness), 20000.0);
  EXPECT_DOUBLE_EQ(si("20 kN/m", Dimension::lin_stiffness), 20000.0);
  EXPECT_NEAR(si("1.5 Nm/deg", Dimension::rot_stiffness), 1.5 / kDeg, 1e-12);
  EXPECT_NEAR(si("1.5 N.m/deg", Dimension::rot_stiffness), 1.5 / kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(si("10 Nm/rad", Dimension::rot_stiffness), 10.0);
  EXPECT_DOUBLE_EQ(si("1.0 N.s/mm", Dimension::lin_damping), 1000.0);
  EXPECT_DOUBLE_EQ(si("500 N.s/m", Dimension::lin_damping), 500.0);
  EXPECT_DOUBLE_EQ(si("500 N*s/m", Dimension::lin_damping), 500.0);
  EXPECT_NEAR(si("0.026 Nm.s/deg", Dimension::rot_damping), 0.026 / kDeg, 1e-12);  // 1.49 Nm.s/rad
  EXPECT_NEAR(si("0.026 N.m.s/deg", Dimension::rot_damping), 1.4897, 1e-4);
  EXPECT_DOUBLE_EQ(si("5 Nm.s/rad", Dimension::rot_damping), 5.0);
}

TEST(Units, DimensionlessIsAPlainNumber) {
  EXPECT_DOUBLE_EQ(si("0.75", Dimension::dimensionless), 0.75);
  EXPECT_DOUBLE_EQ(si(" 10 ", Dimension::dimensionless), 10.0);
  EXPECT_NE(err("0.75 mm", Dimension::dimensionless), "");
}

TEST(Units, AValueWithoutAUnitIsAnError) {
  const std::string e = err("63.5", Dimension::lin_stiffness);
  EXPECT_NE(e.find("no unit"), std::string::npos) << e;
  EXPECT_NE(e.find("N/mm"), std::string::npos) << e;  // says what is expected
}

TEST(Units, UnknownAndWrongUnitsAreErrors) {
  EXPECT_NE(err("63.5 lb/in", Dimension::lin_stiffness).find("unknown unit 'lb/in'"), std::string::npos);
  const std::string e = err("5 deg", Dimension::length);
  EXPECT_NE(e.find("is an angle"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a length"), std::string::npos) << e;
  EXPECT_NE(err("", Dimension::mass), "");
  EXPECT_NE(err("mm", Dimension::length).find("does not start with a number"), std::string::npos);
  EXPECT_NE(err("1.5 mm extra", Dimension::length), "");
}

// No quantity of a model is infinite or undefined: "inf", "infinity" and
// "nan" (which from_chars reads) are refused with the text and what was
// expected, as are literals and unit conversions beyond a double's range.
TEST(Units, NonFiniteValuesAreRefused) {
  const std::string inf = err("inf kg", Dimension::mass);
  EXPECT_NE(inf.find("'inf kg' is not a finite number; expected a mass (e.g. kg)"), std::string::npos) << inf;
  for (const char* t : {"-inf kg", "infinity kg", "+inf kg", "INF kg"})
    EXPECT_NE(err(t, Dimension::mass).find("is not a finite number"), std::string::npos) << t;
  EXPECT_NE(err("nan N/mm", Dimension::lin_stiffness).find("'nan N/mm' is not a finite number"),
            std::string::npos);
  EXPECT_NE(err("inf", Dimension::dimensionless).find("is not a finite number"), std::string::npos);
  EXPECT_NE(err("1e400 kg", Dimension::mass).find("beyond the range of a double"), std::string::npos);
  const std::string over = err("1e308 N/mm", Dimension::lin_stiffness);  // 1e311 N/m
  EXPECT_NE(over.find("beyond the range of a double in SI units (N/m)"), std::string::npos) << over;
  EXPECT_DOUBLE_EQ(si("1e300 N/m", Dimension::lin_stiffness), 1e300);  // large but finite: plausibility's job
}

TEST(Units, FormatInDisplayUnits) {
  EXPECT_EQ(format_quantity(-637500, Dimension::lin_stiffness), "-637.5 N/mm");
  EXPECT_EQ(format_quantity(0.004, Dimension::length), "4 mm");
  EXPECT_EQ(format_quantity(5.5 * kDeg, Dimension::angle), "5.5 deg");
  EXPECT_EQ(format_quantity(1.5 / kDeg, Dimension::rot_stiffness), "1.5 Nm/deg");
  EXPECT_EQ(format_quantity(0.0469, Dimension::inertia), "469 kg.cm2");
  EXPECT_EQ(format_quantity(0.75, Dimension::dimensionless), "0.75");
}

TEST(Units, DimensionOfAUnit) {
  EXPECT_EQ(unit_dimension("N/mm"), Dimension::lin_stiffness);
  EXPECT_EQ(unit_dimension("Nm.s/deg"), Dimension::rot_damping);
  EXPECT_EQ(unit_dimension(""), Dimension::dimensionless);
  EXPECT_FALSE(unit_dimension("furlong").has_value());
  EXPECT_STREQ(si_unit(Dimension::rot_stiffness), "Nm/rad");
  EXPECT_STREQ(dimension_name(Dimension::lin_damping), "linear damping");
}
